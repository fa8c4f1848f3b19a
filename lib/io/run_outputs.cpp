#include "io/run_outputs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>

#include "operators/diagnostics.hpp"
#include "operators/differential.hpp"
#include "turbulence/spectrum.hpp"

namespace wingbeat::io {

namespace {

std::unique_ptr<TimeSeriesFile> open_series(const std::string& path, std::vector<std::string> columns,
                                            bool restarted, double t_restart, int rank) {
  if (rank != 0) return nullptr;  // rank 0 writes the .t files
  if (restarted) return std::make_unique<TimeSeriesFile>(path, std::move(columns), t_restart);
  return std::make_unique<TimeSeriesFile>(path, std::move(columns));
}

/// FLUSI's forces.t (drag.f90): 15 columns for an insect, whose powers are the last two; 13
/// for any other solid, which has none.
std::vector<std::string> load_columns(bool with_powers) {
  std::vector<std::string> columns{"time", "Fx", "Fy", "Fz", "Fx_unst", "Fy_unst", "Fz_unst", "Mx", "My",
                                   "Mz", "Mx_unst", "My_unst", "Mz_unst"};
  if (with_powers) columns.insert(columns.end(), {"Aero_Power", "Inert_power"});
  return columns;
}

std::vector<double> load_row(double t, const penal::PartLoads& l, bool with_powers = true) {
  std::vector<double> row{t, l.force[0], l.force[1], l.force[2], l.force_unst[0], l.force_unst[1], l.force_unst[2],
                          l.moment[0], l.moment[1], l.moment[2], l.moment_unst[0], l.moment_unst[1], l.moment_unst[2]};
  if (with_powers) row.insert(row.end(), {l.aero_power, l.inertial_power});
  return row;
}

}  // namespace

RunOutputs::RunOutputs(const RunConfig& c, const std::string& effective_params, const grid::Grid& g,
                       const fft::Transform& fft, bool restarted, double t_restart,
                       const penal::MaskStore* mask, const penal::Penalization* penalization)
    : c_(c), params_(effective_params), g_(g), fft_(fft), mask_(mask), penalization_(penalization) {
  const int r = g.rank();
  ekin_ = open_series("ekin.t", {"time", "E_kin"}, restarted, t_restart, r);
  energy_ = open_series("energy.t",
                        {"time", "E_fluid", "E_fluid_x", "E_fluid_y", "E_fluid_z", "diss_fluid", "diss_fluid_x",
                         "diss_fluid_y", "diss_fluid_z", "E_total", "E_total_x", "E_total_y", "E_total_z",
                         "diss_total", "diss_total_x", "diss_total_y", "diss_total_z", "penal_power",
                         "penal_power_x", "penal_power_y", "penal_power_z"},
                        restarted, t_restart, r);
  meanflow_ = open_series("meanflow.t", {"time", "mean_ux", "mean_uy", "mean_uz"}, restarted, t_restart, r);
  dt_ = open_series("dt.t", {"time", "dt", "CFL", "dt*nu/dx^2", "dt/C_eta"}, restarted, t_restart, r);
  divu_ = open_series("divu.t", {"time", "max_div", "max_div_fluid"}, restarted, t_restart, r);
  steps_ = open_series("timesteps_info.t", {"time", "sec_per_step", "step", "dt", "ncpu"}, restarted, t_restart, r);
  if (r == 0) std::ofstream(parameters_used_name()) << params_;
  if (c.turbulence.statistics)
    turbulence_ = open_series("turbulence.t", turbulence::statistics_columns(), restarted, t_restart, r);
  if (penalization_ && c.physics.forces) {
    const std::vector<std::string> columns = load_columns(c.physics.insect);
    forces_ = open_series("forces.t", columns, restarted, t_restart, r);
    // One part file per solid colour present (1 body, 2 and 3 wings, ...); several insects
    // have theirs per insect (set_insects).
    int colours = 0;
    for (const auto& region : mask_->regions())
      for (std::size_t k = 0; k < region.size(); ++k) colours = std::max(colours, region.colour(k));
    MPI_Allreduce(MPI_IN_PLACE, &colours, 1, MPI_INT, MPI_MAX, g.comm());
    // FLUSI writes forces_part1..3.t for its insect whatever it has (a wingless coin's 2 and 3
    // are zero); several insects keep theirs per insect.
    if (c.physics.insect && c.physics.insects.size() == 1) colours = std::max(colours, 3);
    for (int part = 1; part <= colours && penalization_->colours() <= penal::kColours; ++part)
      parts_.push_back(open_series("forces_part" + std::to_string(part) + ".t", columns, restarted, t_restart, r));
  }
  if (penalization_) {
    std::vector<std::string> residual_columns{"time"};
    for (int col = 0; col < penalization_->colours(); ++col) residual_columns.push_back("colour" + std::to_string(col));
    residual_ = open_series("u_residual.t", residual_columns, restarted, t_restart, r);
    volume_ = open_series("mask_volume.t", {"time", "volume", "int_mask_usx", "int_mask_usy", "int_mask_usz"},
                          restarted, t_restart, r);
  }
  schedule_.next_snapshot = c.saving.tsave_first;
  schedule_.next_series = 0.0;
}

double RunOutputs::max_divergence(solver::NavierStokes& ns) {
  solver::NavierStokes::WorkLoan work(ns);
  return ops::max_divergence(g_, fft_, ns.velocity_hat(), work.field(), true);  // û is dealiased
}

void RunOutputs::write_series(solver::NavierStokes& ns, const solver::StepInfo& last,
                              double seconds_per_step) {
  // FLUSI's energy.t and ekin.t hold integrals over the box, not means: ½∫|u|² dV, ν∫|ω|² dV.
  const auto& uhat = ns.velocity_hat();
  const double volume = g_.length(grid::X) * g_.length(grid::Y) * g_.length(grid::Z);
  auto e = ops::kinetic_energy_components(g_, uhat);
  auto d = ops::vorticity_dissipation_components(g_, uhat, ns.parameters().nu);
  const auto mean = ops::mean_velocity(g_, uhat);
  for (int c = 0; c < 3; ++c) e[c] *= volume, d[c] *= volume;
  const double div = max_divergence(ns);
  const double t = ns.time(), et = e[0] + e[1] + e[2], dtot = d[0] + d[1] + d[2];
  turbulence::HitStatistics hit;
  // ε is the dissipation just summed, ν⟨|ω|²⟩ (= 2ν Σ|k|²½|û|² for the solenoidal û): not again.
  if (c_.turbulence.statistics)
    hit = turbulence::hit_statistics(g_, turbulence::shell_spectrum(g_, uhat), dtot / volume, ns.parameters().nu);
  // FLUSI writes the scalars' rows only while they are computed (compute_scalar).
  if (scalars_ && scalars_->active())
    for (int j = 0; j < scalars_->count(); ++j) {
      const auto row = scalars_->series_row(j, t);  // collective
      if (g_.rank() == 0) scalar_series_[static_cast<std::size_t>(j)]->append(row);
    }
  if (g_.rank() != 0) return;
  if (turbulence_) turbulence_->append(turbulence::statistics_row(t, hit));
  const double dx = g_.min_spacing();
  meanflow_->append({t, mean[0], mean[1], mean[2]});
  // Totals over the box (solids included) from the spectral sums; the fluid columns weight u
  // and ω by (1 − χ) as FLUSI does, from the masked integrals of the right-hand side at t.
  penal::MaskedIntegrals hidden;
  if (penalization_) hidden = penalization_->masked();
  const double nu = ns.parameters().nu;
  std::array<double, 3> ef, df;
  for (int c = 0; c < 3; ++c) ef[c] = e[c] - hidden.u2[c], df[c] = d[c] - nu * hidden.omega2[c];
  const auto& pp = hidden.penal_power;
  energy_->append({t, ef[0] + ef[1] + ef[2], ef[0], ef[1], ef[2], df[0] + df[1] + df[2], df[0], df[1], df[2], et,
                   e[0], e[1], e[2], dtot, d[0], d[1], d[2], pp[0] + pp[1] + pp[2], pp[0], pp[1], pp[2]});
  const double c_eta = penalization_ ? penalization_->c_eta() : 0.0;
  dt_->append({t, last.dt, last.cfl, last.dt * ns.parameters().nu / (dx * dx), c_eta > 0 ? last.dt / c_eta : 0.0});
  divu_->append({t, div, div});
  int ranks = 1;
  MPI_Comm_size(g_.comm(), &ranks);
  steps_->append({t, seconds_per_step, static_cast<double>(ns.step_count()), last.dt, static_cast<double>(ranks)});
}

void RunOutputs::set_insects(const std::vector<const insect::InsectTerm*>& insects, bool restarted, double t_restart,
                             bool dry_run) {
  const int r = g_.rank();
  // The imposed free stream: the fixed components of the mean flow, all three behind an inlet
  // (which penalizes to ux uy uz); [MeanFlow] ux uy uz default to FLUSI's 1 even where nothing
  // imposes them.
  const auto& ph = c_.physics;
  const bool inlet = ph.laminar_inlet || ph.inlet.turbulent;
  std::array<double, 3> imposed{};
  for (int i = 0; i < 3; ++i) imposed[i] = inlet || ph.mean_flow_modes[i] == "fixed" ? c_.mean_flow[i] : 0.0;
  u_inf_ = std::hypot(imposed[0], imposed[1], imposed[2]);
  const bool several = insects.size() > 1;
  for (std::size_t k = 0; k < insects.size(); ++k) {
    const insect::InsectTerm* term = insects[k];
    InsectFiles f;
    f.term = term;
    f.frequency_hz = c_.physics.insects.at(k).frequency_hz;
    // "" for a single insect (FLUSI's names), "_insectK" for insect K of several.
    const std::string tag = several ? "_insect" + std::to_string(k + 1) : "";
    // FLUSI's dry run names its series kinematics.dry-run.t (dry_run.f90), beside a run's kinematics.t.
    f.kinematics = open_series("kinematics" + tag + (dry_run ? ".dry-run" : "") + ".t",
                               insect::InsectTerm::kinematics_columns(), restarted, t_restart, r);
    if (several && forces_) {
      f.forces = open_series("forces" + tag + ".t", load_columns(true), restarted, t_restart, r);
      const auto& ip = term->insect().parameters();
      const int parts = ip.right_wing ? 3 : ip.left_wing ? 2 : 1;
      for (int part = 1; part <= parts; ++part)
        f.parts.push_back(open_series("forces" + tag + "_part" + std::to_string(part) + ".t", load_columns(true), restarted,
                                      t_restart, r));
    }
    if (term->body()) {
      // FLUSI's rows carry the state after the step they are labelled with (write_loads): on a
      // restart at t the row labelled t belongs to the step after it, so only rows labelled
      // before t are kept (any dt exceeds the 1e-9 margin).
      const double before = t_restart - 1e-9 * std::max(1.0, std::abs(t_restart));
      f.rigid_solid = open_series("rigidsolidsolver" + tag + ".t", rigidbody::RigidBody::columns(), restarted, before, r);
      f.insect_state = open_series("insect_state" + tag + ".t", insect::InsectTerm::insect_state_columns(), restarted,
                                   before, r);
      f.body = open_series("body" + tag + ".t", insect::InsectTerm::body_columns(u_inf_ > 0.0), restarted, t_restart, r);
    }
    insects_.push_back(std::move(f));
  }
}

void RunOutputs::set_scalars(scalar::PassiveScalars* scalars, bool restarted, double t_restart) {
  scalars_ = scalars;
  if (g_.rank() != 0 || !scalars) return;
  for (int j = 0; j < scalars->count(); ++j) {
    const std::string path = scalar::PassiveScalars::field_name(j) + ".t";
    const std::vector<std::string> columns{"time", "concentration", "max"};
    scalar_series_.push_back(restarted ? std::make_unique<TimeSeriesFile>(path, columns, t_restart, false)
                                       : std::make_unique<TimeSeriesFile>(path, columns, false));
  }
}

void RunOutputs::write_solid_snapshot(double t, long number) {
  XdmfSnapshot snapshot{t, {}};
  const FieldAttributes attributes{t, c_.fluid.nu, c_.physics.c_eta, params_};
  auto save = [&](fft::Field& f, const std::string& name) {  // f: the work field, packed in place
    const std::string file = field_file_name(name, number);
    write_field_in_place(g_, f, file, name, attributes, c_.saving.precision, c_.saving.striding);
    snapshot.fields.push_back({name, file, name});
  };
  fft::Field work(g_);  // a dry run has no solver to borrow from, and takes no step
  mask_->fill_mask(work);
  save(work, "mask");
  const char* names[3] = {"usx", "usy", "usz"};
  for (int c = 0; c < 3; ++c) mask_->fill_solid_velocity(c, work), save(work, names[c]);
  for (auto& f : insects_)
    if (f.kinematics) f.kinematics->append(f.term->kinematics_row(t));
  record_snapshot(snapshot, number);
}

void RunOutputs::before_step(double t) {
  step_start_ = kinematics_at_ = t;
  stepped_ = true;
  // A tethered insect's row is a function of t alone, written from kinematics_at_ when due; only a
  // free body's state must be kept, and its files are written every step anyway.
  if (g_.rank() != 0) return;
  for (auto& f : insects_)
    if (f.kinematics && f.term->body()) f.step_start_kinematics = f.term->kinematics_row(t);
}

void RunOutputs::write_kinetic_energy(const solver::NavierStokes& ns) {
  const double volume = g_.length(grid::X) * g_.length(grid::Y) * g_.length(grid::Z);
  const double e = ops::kinetic_energy(g_, ns.velocity_hat()) * volume;
  if (g_.rank() == 0) ekin_->append({ns.time(), e});
}

void RunOutputs::write_loads(bool series_row) {
  if (g_.rank() != 0 || penalization_ == nullptr) return;
  const double t = penalization_->time();
  for (auto& f : insects_) {
    if (f.kinematics && series_row) {
      std::vector<double> row = !stepped_ ? f.term->kinematics_row(t)
                                : f.term->body() ? f.step_start_kinematics
                                                 : f.term->kinematics_row(kinematics_at_);
      row[0] = t;
      f.kinematics->append(row);
    }
    if (f.rigid_solid) {
      if (stepped_) {
        std::vector<double> state = f.term->body()->row(), full = f.term->insect_state_row();
        state[0] = full[0] = step_start_;
        f.rigid_solid->append(state);
        f.insect_state->append(full);
      }
      f.body->append(f.term->body_row(u_inf_, f.frequency_hz));
    }
    if (f.forces) f.forces->append(load_row(t, f.term->loads()));
    for (std::size_t k = 0; k < f.parts.size(); ++k)
      f.parts[k]->append(load_row(t, penalization_->part(f.term->insect().body_colour() + static_cast<int>(k))));
  }
  const bool powers = c_.physics.insect;
  if (forces_) forces_->append(load_row(t, penalization_->total(), powers));
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const int colour = static_cast<int>(k) + 1;
    parts_[k]->append(
        load_row(t, colour < penalization_->colours() ? penalization_->part(colour) : penal::PartLoads{}, powers));
  }
  std::vector<double> residual{t}, volume{t, 0.0, 0.0, 0.0, 0.0};
  for (int col = 0; col < penalization_->colours(); ++col) {
    const auto& l = penalization_->part(col);
    residual.push_back(std::isfinite(l.residual) ? l.residual : 0.0);  // 0: no point of that colour
    volume[1] += l.volume;
    for (int c = 0; c < 3; ++c) volume[2 + c] += l.chi_us[c];
  }
  residual_->append(residual);
  volume_->append(volume);
}

void RunOutputs::write_snapshot(solver::NavierStokes& ns) {
  const double t = ns.time();
  const long number = c_.saving.naming_by_time ? std::lround(1000.0 * t) : ns.step_count();
  const FieldAttributes attributes{t, ns.parameters().nu, penalization_ ? penalization_->c_eta() : 0.0, params_};
  XdmfSnapshot snapshot{t, {}};
  auto save = [&](fft::Field& f, const std::string& name) {  // f: the work field, packed in place
    const std::string file = field_file_name(name, number);
    write_field_in_place(g_, f, file, name, attributes, c_.saving.precision, c_.saving.striding);
    snapshot.fields.push_back({name, file, name});
  };
  // One component at a time in the solver's buffer lent as the work field, and |ω| computed in
  // the solver's own buffers: a snapshot adds no field to the peak memory.
  solver::NavierStokes::WorkLoan loan(ns);
  fft::Field& work = loan.field();
  if (c_.saving.velocity) {
    const char* names[3] = {"ux", "uy", "uz"};
    for (int c = 0; c < 3; ++c) ns.velocity_now(c, work), save(work, names[c]);
  }
  if (c_.saving.vorticity) {
    const char* names[3] = {"vorx", "vory", "vorz"};
    for (int c = 0; c < 3; ++c) {
      ops::curl_component(g_, ns.velocity_hat(), c, work);
      fft_.backward(work);
      save(work, names[c]);
    }
  }
  if (c_.saving.vorticity_magnitude) {
    ns.vorticity_magnitude(work);
    save(work, "vorabs");
  }
  if (c_.saving.pressure) {
    ns.pressure(work);
    save(work, "p");
  }
  if (mask_ && c_.saving.mask) {
    mask_->fill_mask(work);
    save(work, "mask");
  }
  if (mask_ && c_.saving.solid_velocity) {
    const char* names[3] = {"usx", "usy", "usz"};
    for (int c = 0; c < 3; ++c) mask_->fill_solid_velocity(c, work), save(work, names[c]);
  }
  if (scalars_)  // FLUSI saves its scalars at every snapshot, with no iSave switch
    for (int j = 0; j < scalars_->count(); ++j) {
      work.copy_from(scalars_->field(j));
      save(work, scalar::PassiveScalars::field_name(j));
    }
  if (c_.turbulence.statistics) write_spectrum(ns, number);
  record_snapshot(snapshot, number);
}

void RunOutputs::write_spectrum(const solver::NavierStokes& ns, long number) {
  const auto e = turbulence::shell_spectrum(g_, ns.velocity_hat());  // collective
  if (g_.rank() != 0) return;
  const double dk = turbulence::shell_width(g_);
  TimeSeriesFile out(field_file_name("spectrum", number, ".t"), {"k", "E(k)", "shell"});
  // E(k) as a density (E_s / dk), so that its integral over k is the energy in any box.
  for (std::size_t k = 0; k < e.size(); ++k) out.append({k * dk, e[k] / dk, static_cast<double>(k)});
  out.flush();
}

void RunOutputs::record_snapshot(const XdmfSnapshot& snapshot, long number) {
  ++schedule_.snapshots;
  schedule_.snapshot_times.push_back(snapshot.time);
  schedule_.snapshot_numbers.push_back(static_cast<double>(number));
  if (!c_.saving.xmf || snapshot.fields.empty()) return;
  const int bytes = c_.saving.precision == Precision::single ? 4 : 8;
  const grid::Box files = strided_box(g_.box(), c_.saving.striding);  // the grid the field files hold
  write_snapshot_xmf(field_file_name("fields", number, ".xmf"), files, snapshot, bytes, g_.rank());
  // The series: every snapshot so far, with this snapshot's set of fields.
  std::vector<XdmfSnapshot> series;
  for (std::size_t k = 0; k < schedule_.snapshot_times.size(); ++k) {
    XdmfSnapshot s{schedule_.snapshot_times[k], {}};
    for (const auto& f : snapshot.fields)
      s.fields.push_back({f.name, field_file_name(f.name, std::lround(schedule_.snapshot_numbers[k])), f.dataset});
    series.push_back(std::move(s));
  }
  write_series_xmf("fields.xmf", files, series, bytes, g_.rank());
}

void RunOutputs::flush() {
  for (auto* f : {ekin_.get(), meanflow_.get(), energy_.get(), dt_.get(), divu_.get(), steps_.get(), forces_.get(),
                 residual_.get(), volume_.get(), turbulence_.get()})
    if (f) f->flush();
  for (auto& f : scalar_series_) f->flush();
  for (auto& f : parts_)
    if (f) f->flush();
  for (auto& insect : insects_) {
    for (auto* f : {insect.forces.get(), insect.kinematics.get(), insect.rigid_solid.get(), insect.insect_state.get(),
                    insect.body.get()})
      if (f) f->flush();
    for (auto& f : insect.parts)
      if (f) f->flush();
  }
}

void RunOutputs::continue_after_checkpoint(const std::string& file) {
  const auto names = checkpoint_names();
  const auto slash = file.find_last_of('/');
  const std::string base = slash == std::string::npos ? file : file.substr(slash + 1);
  next_checkpoint_ = base == names[0] ? 1 : 0;
}

std::string RunOutputs::write_checkpoint(solver::NavierStokes& ns) {
  flush();
  const std::string path = checkpoint_names()[next_checkpoint_];
  next_checkpoint_ = 1 - next_checkpoint_;
  CheckpointContent content{schedule_, params_, ns.term_states()};
  solver::NavierStokes::WorkLoan work(ns);
  io::write_checkpoint(path, ns, content, work.field(),
                       scalars_ ? scalars_->checkpoint_fields() : std::vector<CheckpointField>{});
  return path;
}

}  // namespace wingbeat::io

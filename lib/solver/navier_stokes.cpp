#include "solver/navier_stokes.hpp"

#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "operators/differential.hpp"
#include "operators/spectral_loop.hpp"

namespace wingbeat::solver {

namespace {
constexpr fft::Complex I{0.0, 1.0};
}  // namespace

NavierStokes::NavierStokes(const grid::Grid& g, const fft::Transform& fft, const FluidParameters& p)
    : g_(g),
      fft_(fft),
      p_(p),
      dealias_(g, p.dealias),
      box_rows_(ops::box_rows(g, fft.pruned() && fft.pruned()->prunes() ? &fft.pruned()->box() : nullptr)),
      factor_now_(g, dealias_, p.nu),
      factor_prev_(g, dealias_, p.nu),
      uhat_(fft::make_vector_field(g)),
      scheme_(fluid_scheme(p.scheme).make()),
      u_(fft::make_vector_field(g)),
      rhs_(fft::make_vector_field(g)) {
  // The truncated transforms may drop modes only where the 2/3 rule drops them.
  if (fft.pruned() && (!p.dealias || !(fft.pruned()->box() == *dealias_.box())))
    throw std::invalid_argument("the FFT's truncation box is not this solver's dealiasing box "
                                "(wire the transform with ops::dealias_box)");
  for (auto& h : history_) h.assign(box_rows_.modes(), fft::Complex{0.0, 0.0});
}

void NavierStokes::set_velocity(fft::VectorField&& u_physical, double t) {
  for (int c = 0; c < 3; ++c) {
    uhat_[c].swap(u_physical[c]);
    // Dealiased below: the box's modes are all that is kept, so the pruned transform serves
    // (a run then never executes the full FFTW-MPI plans, whose buffers stay unused: 6 MB).
    fft_.forward_truncated(uhat_[c]);
    std::fill(history_[c].begin(), history_[c].end(), fft::Complex{0.0, 0.0});
  }
  ops::project_divergence_free(g_, uhat_);
  dealias_.apply(uhat_);
  clock_ = time::Ab2Clock(t, 0, 0.0);
  rhs_fresh_ = false;
}

std::vector<std::string> NavierStokes::term_names() const {
  std::vector<std::string> names{"nonlinear u x omega (rotational form); time: " + scheme_->description()};
  for (const auto& t : terms_) names.push_back(t->name());
  return names;
}

void NavierStokes::velocity_now(fft::VectorField& out) const {
  for (int c = 0; c < 3; ++c) {
    out[c].copy_from(uhat_[c]);
    fft_.backward_truncated(out[c]);  // û has no modes beyond the 2/3 rule
  }
}

void NavierStokes::velocity_now(int c, fft::Field& out) const {
  out.copy_from(uhat_[c]);
  fft_.backward_truncated(out);
}

void NavierStokes::vorticity_magnitude(fft::Field& out) {
  ops::curl(g_, uhat_, u_);  // a snapshot's pass, not the step's: all rows, no box loop needed
  fft_.backward_truncated(u_);
  const double *wx = u_[0].real(), *wy = u_[1].real(), *wz = u_[2].real();
  double* o = out.real();  // may be wx itself (a loan): each point is read before it is written
  ops::for_each_point(g_, [&](std::size_t p, int, int, int) {
    o[p] = std::sqrt(wx[p] * wx[p] + wy[p] * wy[p] + wz[p] * wz[p]);
  });
  // The buffer holds u(t) again, bit for bit as evaluate_rhs leaves it (the same copy of the
  // box's rows and the same transforms), so a prepared right-hand side stays consistent. A lent
  // component is refilled when the loan ends.
  for (int c = 0; c < 3; ++c)
    if (&u_[c] != &out) velocity_now(c, u_[c]);
}

NavierStokes::WorkLoan::WorkLoan(NavierStokes& ns) : ns_(ns) {
  if (ns_.lent_) throw std::logic_error("NavierStokes::WorkLoan: the work buffer is lent already");
  ns_.lent_ = true;
}

NavierStokes::WorkLoan::~WorkLoan() {
  ns_.lent_ = false;
  if (std::uncaught_exceptions() > exceptions_) {
    ns_.rhs_fresh_ = false;  // the next step evaluates the right-hand side anew, u_ with it
    return;
  }
  ns_.velocity_now(0, ns_.u_[0]);
}

void NavierStokes::rhs_history(int c, fft::Field& out) const {
  out.fill_zero();
  const fft::Complex* h = history_[c].data();
  fft::Complex* o = out.spectral();
  const int nk = box_rows_.nk;
  ops::for_each_row(g_, box_rows_, [&](const ops::SpectralRow& r) {
    std::copy(h + r.box * nk, h + (r.box + 1) * nk, o + r.offset);
  });
}

void NavierStokes::set_rhs_history(int c, const fft::Field& in) {
  const fft::Complex* f = in.spectral();
  fft::Complex* h = history_[c].data();
  const int nk = box_rows_.nk;
  ops::for_each_row(g_, box_rows_, [&](const ops::SpectralRow& r) {
    std::copy(f + r.offset, f + r.offset + nk, h + r.box * nk);
  });
}

double NavierStokes::backward_vorticity() {
  std::vector<std::size_t> observers;
  for (std::size_t k = 0; k < terms_.size(); ++k)
    if (terms_[k]->observes_vorticity_planes()) observers.push_back(k);
  if (observers.empty()) {
    fft_.backward_truncated(rhs_);
    return 0.0;
  }
  // The observers' time inside the transform, per thread, counted as theirs (threads run
  // side by side: the sum over threads is divided by their number).
  const std::size_t n_obs = observers.size(), stride = std::max<std::size_t>(n_obs, 8);  // a cache line each
  const int threads = omp_get_max_threads();
  std::vector<double> busy(static_cast<std::size_t>(threads) * stride, 0.0);
  fft_.backward_truncated(rhs_, [&](int c, int z, const double* plane) {
    double* mine = busy.data() + static_cast<std::size_t>(omp_get_thread_num()) * stride;
    for (std::size_t j = 0; j < n_obs; ++j) {
      const double t0 = omp_get_wtime();
      terms_[observers[j]]->observe_vorticity_plane(c, z, plane);
      mine[j] += omp_get_wtime() - t0;
    }
  });
  term_seconds_.resize(terms_.size(), 0.0);
  double total = 0.0;
  for (std::size_t j = 0; j < n_obs; ++j) {
    double spent = 0.0;
    for (int th = 0; th < threads; ++th) spent += busy[static_cast<std::size_t>(th) * stride + j];
    spent /= threads;
    term_seconds_[observers[j]] += spent;
    total += spent;
  }
  return total;
}

void NavierStokes::evaluate_rhs(double t, StepTimings& timings, bool diagnostic, bool every_mode) {
  double t0 = MPI_Wtime();
  for_each_term([&](Term& term) { term.before_rhs(t); });
  timings.terms += MPI_Wtime() - t0;
  t0 = MPI_Wtime();
  // One spectral pass: a copy of û for its backward transform (c2r destroys its input) and
  // ω̂ = i k × û, then the six backward transforms.
  {
    // With pruned transforms only the box's modes are read by them: the rest is not written.
    const auto& kx = g_.k(2);
    const int nk = box_rows_.nk;
    const fft::Complex *ux = uhat_[0].spectral(), *uy = uhat_[1].spectral(), *uz = uhat_[2].spectral();
    fft::Complex *cx = u_[0].spectral(), *cy = u_[1].spectral(), *cz = u_[2].spectral();
    fft::Complex *wx = rhs_[0].spectral(), *wy = rhs_[1].spectral(), *wz = rhs_[2].spectral();
    ops::for_each_row(g_, box_rows_, [&](const ops::SpectralRow& r) {
      for (int i = 0; i < nk; ++i) {
        const std::size_t j = r.offset + i;
        cx[j] = ux[j], cy[j] = uy[j], cz[j] = uz[j];
        wx[j] = I * (r.ky * uz[j] - r.kz * uy[j]);
        wy[j] = I * (r.kz * ux[j] - kx[i] * uz[j]);
        wz[j] = I * (kx[i] * uy[j] - r.ky * ux[j]);
      }
    });
  }
  double t1 = MPI_Wtime();
  timings.nonlinear += t1 - t0;
  fft_.backward_truncated(u_);  // û and ω̂ are dealiased: only the kept box is transformed
  const double seconds_in_planes = backward_vorticity();
  t0 = MPI_Wtime();
  timings.fft += t0 - t1 - seconds_in_planes;
  timings.terms += seconds_in_planes;
  for_each_term([&](Term& term) { term.observe_vorticity(u_, rhs_, t); });
  t1 = MPI_Wtime();
  timings.terms += t1 - t0;

  // One physical pass: N = (u × ω)/N_points written over ω, and max|u|² for the CFL rule.
  const double scale = 1.0 / static_cast<double>(g_.points());
  {
    const double *ux = u_[0].real(), *uy = u_[1].real(), *uz = u_[2].real();
    double *nx = rhs_[0].real(), *ny = rhs_[1].real(), *nz = rhs_[2].real();
    const double umax2 = ops::reduce_points<ops::Reduce::max>(g_, [&](std::size_t p) {
      const double wx = nx[p], wy = ny[p], wz = nz[p];
      nx[p] = scale * (uy[p] * wz - uz[p] * wy);
      ny[p] = scale * (uz[p] * wx - ux[p] * wz);
      nz[p] = scale * (ux[p] * wy - uy[p] * wx);
      return ux[p] * ux[p] + uy[p] * uy[p] + uz[p] * uz[p];
    });
    double global = umax2;
    MPI_Allreduce(MPI_IN_PLACE, &global, 1, MPI_DOUBLE, MPI_MAX, g_.comm());
    umax_ = std::sqrt(global);
  }
  t0 = MPI_Wtime();
  timings.nonlinear += t0 - t1;
  PhysicalRhs physical{u_, rhs_, scale, t, diagnostic};
  for_each_term([&](Term& term) { term.add_physical(physical); });
  t1 = MPI_Wtime();
  timings.terms += t1 - t0;

  // Normalized already through `scale`; the update discards what the 2/3 rule removes, so
  // the modes outside the kept box need not be computed (the pressure's FLUSI definition reads
  // them all; the box's modes are the same bits either way).
  if (every_mode) {
    for (auto& f : rhs_) fft_.forward_unnormalized(f);
  } else {
    fft_.forward_truncated(rhs_, false);
  }
  t0 = MPI_Wtime();
  timings.fft += t0 - t1;
  for_each_term([&](Term& term) { term.add_spectral(uhat_, rhs_, t); });
  timings.terms += MPI_Wtime() - t0;
}

void NavierStokes::prepare_rhs() {
  if (rhs_fresh_) return;
  fresh_timings_ = {};
  evaluate_rhs(clock_.time(), fresh_timings_);
  rhs_fresh_ = true;
}

void NavierStokes::pressure(fft::Field& out) {
  // FLUSI's p (save_fields.f90): Π from the right-hand side before projection and before the
  // 2/3 rule, every mode FLUSI holds (see below). So the right-hand side is evaluated once more, in diagnostic
  // mode (the terms' bookkeeping stays at the last step's) with every mode transformed. Its box
  // modes are bit for bit those a step uses, so a prepared right-hand side stays prepared.
  StepTimings ignored;
  evaluate_rhs(clock_.time(), ignored, true, true);
  // |u|²/2 first, into u_[2], so that `out` may be the lent u_[0] (each point is read before
  // it is written); u_[2] is refilled at the end.
  {
    const double *ux = u_[0].real(), *uy = u_[1].real();
    double* uz = u_[2].real();
    ops::for_each_point(g_, [&](std::size_t q, int, int, int) {
      uz[q] = 0.5 * (ux[q] * ux[q] + uy[q] * uy[q] + uz[q] * uz[q]);
    });
  }
  const auto& kx = g_.k(2);
  const int nk = g_.nkx();
  const fft::Complex *nx = rhs_[0].spectral(), *ny = rhs_[1].spectral(), *nz = rhs_[2].spectral();
  fft::Complex* p = out.spectral();
  // FLUSI's wavenumbers (cof_p3dfft.f90): the Nyquist modes keep theirs, +n/2 along x and
  // −n/2 along y and z, where the derivatives elsewhere take 0; only they see N̂'s Nyquist modes.
  const auto& kx2 = g_.k2(2);
  const auto flusi = [](double k, double k2, double sign) { return k == 0.0 && k2 > 0.0 ? sign * std::sqrt(k2) : k; };
  // FLUSI's transforms are pruned along x when it dealiases (cof_p3dfft.f90: P3DFFT set up with
  // nx_cut = ⌈3 nx/4⌉, unless that is below 2): its spectral arrays hold the x modes
  // 0..nx_cut/2 only, so its N̂, and Π̂ with it, has none beyond (for nx = 32: kx ≤ 12 of 16).
  // The 2/3 rule keeps fewer, so the step is the same; only the pressure sees the difference.
  const int n_x = g_.n(grid::X), cut = (3 * n_x + 3) / 4;
  const int kept_x = p_.dealias ? std::min(nk, (cut < 2 ? n_x : cut) / 2 + 1) : nk;
  ops::for_each_row(g_, [&](const ops::SpectralRow& r) {
    const double ky = flusi(r.ky, r.ky2, -1.0), kz = flusi(r.kz, r.kz2, -1.0);
    for (int i = 0; i < nk; ++i) {
      const std::size_t j = r.offset + i;
      const double kxi = flusi(kx[i], kx2[i], 1.0), kk = kx2[i] + r.ky2 + r.kz2;
      p[j] = kk > 0.0 && i < kept_x ? -I * (kxi * nx[j] + ky * ny[j] + kz * nz[j]) / kk : fft::Complex{0.0, 0.0};
    }
  });
  fft_.backward(out);  // every mode: FLUSI's p keeps the ones beyond the 2/3 rule
  const double* half_u2 = u_[2].real();
  double* pr = out.real();
  ops::for_each_point(g_, [&](std::size_t q, int, int, int) { pr[q] -= half_u2[q]; });
  velocity_now(2, u_[2]);  // u_z(t) again, as after vorticity_magnitude (x and y were only read)
}

StepInfo NavierStokes::step(const time::DtRule& rule, double max_cfl) {
  if (lent_) throw std::logic_error("NavierStokes::step while its work buffer is lent (WorkLoan)");
  StepInfo info;
  const double t = clock_.time();
  if (rhs_fresh_) {
    info.timings = fresh_timings_;  // evaluated by prepare_rhs() for the outputs at t
  } else {
    evaluate_rhs(t, info.timings);
  }
  rhs_fresh_ = false;
  last_stage_time_ = t;

  double dt = rule.choose(umax_, g_.min_spacing());
  for (const auto& term : terms_)
    if (term->dt_limit() > 0.0) dt = std::min(dt, term->dt_limit());
  if (const double limit = scheme_->dt_limit(g_, p_.nu); limit > 0.0) dt = std::min(dt, limit);
  dt = rule.land(t, dt);
  info.dt = dt, info.umax = umax_, info.cfl = dt * umax_ / g_.min_spacing();
  if (!std::isfinite(umax_)) {
    info.status = StepStatus::non_finite;
    return info;
  }
  if (info.cfl > max_cfl) {
    info.status = StepStatus::cfl_exceeded;
    return info;
  }

  const double t0 = MPI_Wtime();
  double stages = 0.0;  // seconds of the later stages' right-hand sides, counted in their phases
  SchemeStep work{g_, box_rows_, p_.nu, t, dt, clock_.last_dt(), uhat_, rhs_, history_, factor_now_, factor_prev_,
                  [&](double t_stage) {
                    const double s0 = MPI_Wtime();
                    evaluate_rhs(t_stage, info.timings, true);
                    last_stage_time_ = t_stage;
                    stages += MPI_Wtime() - s0;
                  },
                  [&] {
                    // u_ still holds u(t) of this step's start: rebuild û from it.
                    for (int c = 0; c < 3; ++c) {
                      uhat_[c].copy_from(u_[c]);
                      fft_.forward_truncated(uhat_[c]);  // dealiased below, as in set_velocity
                    }
                    dealias_.apply(uhat_);
                  }};
  const bool finite = scheme_->advance(work);
  info.timings.update += MPI_Wtime() - t0 - stages;
  if (!finite) {
    info.status = StepStatus::non_finite;
    return info;
  }
  clock_.advance(dt);
  for (auto& term : terms_) term->after_step(uhat_, clock_.time());
  return info;
}

std::map<std::string, std::vector<double>> NavierStokes::term_states() const {
  std::map<std::string, std::vector<double>> states;
  for (const auto& term : terms_)
    if (!term->state_name().empty()) states[term->state_name()] = term->save_state();
  return states;
}

void NavierStokes::restore_term_states(const std::map<std::string, std::vector<double>>& states) {
  for (auto& term : terms_) {
    const std::string name = term->state_name();
    if (name.empty()) continue;
    const auto found = states.find(name);
    if (found == states.end())
      throw std::invalid_argument("no layers/" + name + " (the term '" + term->name().substr(0, 40) +
                                  "...' keeps its state there: a checkpoint of another case?)");
    try {
      term->restore_state(found->second);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("layers/" + name + ": " + e.what());
    }
  }
}

void NavierStokes::restore(const time::Ab2Clock& clock) {
  dealias_.apply(uhat_);  // a checkpoint's û is dealiased already; the pruned passes rely on it
  clock_ = clock;
  rhs_fresh_ = false;
  if (clock.last_dt() > 0.0) factor_prev_.set_dt(clock.last_dt());
}

}  // namespace wingbeat::solver

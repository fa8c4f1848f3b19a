// The turbulence chain's post commands: they parse options, call lib/turbulence and lib/inflow,
// and print. Every rank runs them; only rank 0 prints and writes text files.
#include "post_turbulence.hpp"

#include "command_line.hpp"
#include "commands.hpp"
#include "post_files.hpp"

#include <mpi.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <stdexcept>

#include "fft/transform.hpp"
#include "inflow/resample.hpp"
#include "io/field_file.hpp"
#include "io/ini_file.hpp"
#include "turbulence/precursor_plan.hpp"

namespace wingbeat::app {

namespace {

void print_row(const char* label, const turbulence::HitStatistics& s, double u_inf) {
  std::printf("%-26s", label);
  if (u_inf > 0) std::printf(" %7.3f", s.u_rms / u_inf);
  else std::printf(" %7s", "");
  std::printf(" %8.4g %8.4g %8.4g %8.4g %8.4g %7.3f   (E %.4g, eps %.4g, u_rms %.4g)\n", s.integral, s.taylor,
              s.kolmogorov, s.turnover, s.re_lambda, s.kmax_eta, s.energy, s.dissipation, s.u_rms);
}

void print_header(bool with_i) {
  std::printf("%-26s%s %8s %8s %8s %8s %8s %7s\n", "", with_i ? "       I" : "", "Lambda", "lambda", "eta", "T0",
              "Re_lambda", "kmax*eta");
}

}  // namespace

int post_hit_plan(const std::vector<std::string>& args) {
  const Options o = parse(args, post_command_named(args[0]).options);
  if (!o.positional.empty()) throw std::invalid_argument("unexpected argument '" + o.positional.front() + "'");
  turbulence::InflowTarget t;
  t.intensity = o.real("--I");
  t.integral = o.real("--Lambda");
  t.u_inf = o.real("--u-inf");
  t.nu = o.real("--nu");
  t.n = static_cast<int>(o.real("--n"));
  t.box = o.real("--L");
  const int saves = static_cast<int>(o.real("--saves", 3));
  if (saves < 1) throw std::invalid_argument("--saves must be >= 1");
  const std::string out = o.has("--out") ? o.values.at("--out").front() : "hit_precursor.ini";
  refuse_to_replace({out}, o);
  const turbulence::PrecursorPlan p = turbulence::plan_precursor(t);
  if (!root()) return 0;
  std::printf("precursor: %d^3 in a 2pi box, u_rms = 1 (omega1 = %g), kaneda forcing at kf = %.4g, nu = %.6g\n", t.n,
              p.energy, p.kf, p.nu);
  std::printf("into insect units: lengths x %.6g (box %g R), velocities x %.6g ([TurbulentInlet] rescale)\n",
              p.length_scale, t.box, p.rescale);
  if (p.integral_capped)
    std::printf("note: Lambda = %g R is larger than kf >= 1 allows in a %g R box; the plan uses kf = 1 (Lambda %.3g R)\n",
                t.integral, t.box, p.insect.integral);
  std::printf("expected (model: Lambda kf = 1.38, C_eps(Re_lambda) of Donzis et al. 2005, here %.3f):\n", p.c_epsilon);
  print_header(true);
  print_row("precursor units", p.precursor, 0);
  print_row("insect units (Table I)", p.insect, t.u_inf);
  if (p.precursor.kmax_eta < 1.0)
    std::printf("note: kmax*eta = %.2f < 1: the precursor under-resolves the dissipation range at n = %d\n",
                p.precursor.kmax_eta, t.n);
  std::ofstream f(out);
  f << turbulence::precursor_parameter_file(t, p, saves, 10.0);
  if (!f) throw std::runtime_error("cannot write " + out);
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

int post_turbulence_stats(const std::vector<std::string>& args) {
  const Options o = parse(args, post_command_named(args[0]).options);
  if (o.positional.empty()) throw std::invalid_argument("no ux field file given");
  const bool insect = o.has("--u-inf") || o.has("--nu");
  if (insect && !(o.has("--u-inf") && o.has("--nu"))) throw std::invalid_argument("insect units need both --u-inf and --nu");
  const double u_inf = o.real("--u-inf", 0.0), nu_t = o.real("--nu", 0.0), S = o.real("--rescale", 1.0);
  if (root()) {
    std::printf("Table-I statistics of %zu field(s)%s\n", o.positional.size(),
                insect ? " (insect units: the field's lateral box -> L, velocities x rescale, the tunnel's nu)" : "");
    print_header(insect);
  }
  std::vector<turbulence::HitStatistics> field_rows, insect_rows;
  for (const std::string& ux : o.positional) {
    const io::FieldShape shape = io::field_shape(ux, "", MPI_COMM_WORLD);
    const grid::Box box = box_of_file(shape, ux);
    const double nu = o.real("--nu-field", shape.viscosity);
    if (!(nu > 0)) throw io::InputError(ux + ": no viscosity attribute (or 0): give the field's viscosity as --nu-field");
    const grid::Grid g(box, MPI_COMM_WORLD);
    const fft::Transform fft(g);
    fft::VectorField uhat = fft::make_vector_field(g);
    read_velocity_hat(g, fft, ux, uhat);
    field_rows.push_back(turbulence::hit_statistics(g, uhat, nu));
    if (root()) print_row(("t = " + std::to_string(shape.time).substr(0, 8) + " field").c_str(), field_rows.back(), 0);
    if (!insect) continue;
    const double l = o.real("--L", box.length[1]) / box.length[1];  // lateral size -> L
    insect_rows.push_back(turbulence::rescaled_statistics(g, uhat, l, S, nu_t));
    if (root()) print_row("  insect units", insect_rows.back(), u_inf);
  }
  if (o.positional.size() > 1 && root()) {
    print_row("mean, field units", turbulence::mean_statistics(field_rows), 0);
    if (insect) print_row("mean, insect units", turbulence::mean_statistics(insect_rows), u_inf);
  }
  return 0;
}

int post_upsample(const std::vector<std::string>& args) {
  const Options o = parse(args, post_command_named(args[0]).options);
  if (o.positional.size() != 2) throw std::invalid_argument("needs the input and the output ux file");
  if (!o.has("--n")) throw std::invalid_argument("missing option --n NX NY NZ");
  const std::string& in = o.positional[0];
  const std::string& out = o.positional[1];
  const double S = o.real("--rescale", 1.0);
  const io::FieldShape shape = io::field_shape(in, "", MPI_COMM_WORLD);
  grid::Box target = box_of_file(shape, in);
  for (int a = 0; a < 3; ++a) target.n[a] = static_cast<int>(number("--n", o.values.at("--n")[a]));
  const grid::Grid from(box_of_file(shape, in), MPI_COMM_WORLD), to(target, MPI_COMM_WORLD);
  const fft::Transform fft_from(from), fft_to(to);
  // Every name and every input first: a bad output name (without 'ux') or a missing uz must
  // not leave a half-written set of files behind.
  std::array<std::string, 3> sources, targets;
  std::array<io::FieldShape, 3> shapes;
  for (int c = 0; c < 3; ++c) {
    sources[c] = component_file(in, c), targets[c] = component_file(out, c);
    shapes[c] = io::field_shape(sources[c], "", MPI_COMM_WORLD);
  }
  refuse_to_replace({targets.begin(), targets.end()}, o);
  fft::Field f(from), t(to);
  double energy_in = 0, energy_out = 0, nyquist = 0;
  for (int c = 0; c < 3; ++c) {
    const std::string &src = sources[c], &dst = targets[c];
    const io::FieldShape& s = shapes[c];
    io::read_field(from, src, "", f);
    fft_from.forward(f);
    nyquist += inflow::resample_spectrum(from, f, to, t);
    energy_in += inflow::spectral_energy(from, f);
    energy_out += inflow::spectral_energy(to, t);
    fft_to.backward(t);
    for (std::size_t p = 0; p < 2 * t.capacity(); ++p) t.real()[p] *= S;
    io::FieldAttributes a;
    a.time = s.time;
    a.viscosity = s.viscosity;
    a.params = "; upsampled by wingbeat post upsample from " + src;
    io::write_field(to, t, dst, s.dataset, a, io::Precision::double_);
    if (root()) std::printf("%s (%d x %d x %d) -> %s (%d x %d x %d)\n", src.c_str(), s.n[0], s.n[1], s.n[2], dst.c_str(),
                            target.n[0], target.n[1], target.n[2]);
  }
  if (root()) {
    std::printf("energy 1/2<|u|^2>: in %.10g, out %.10g before the factor %g (relative change %.2e)\n", energy_in,
                energy_out, S, (energy_out - energy_in) / energy_in);
    if (nyquist > 0) std::printf("note: left out the input's Nyquist modes, energy %.3e\n", nyquist);
    const double dx = target.length[0] / target.n[0], dy = target.length[1] / target.n[1];
    if (std::abs(dx - dy) > 1e-12 * dy)
      std::printf("note: dx = %.6g differs from dy = %.6g: a turbulent inlet reads a field with the spacing of y\n"
                  "      (FLUSI's rule), so it would stretch this one in x by %.6g\n", dx, dy, dy / dx);
  }
  return 0;
}

}  // namespace wingbeat::app

// Forced homogeneous isotropic turbulence (docs/guide/hit_precursor.md): FLUSI's two forcings on a
// Rogallo field (E = 0.5, k_p = 2) in a 2π box, ν = 0.01, forced band 0.5 <= |k| <= 2.5 (k_f = 1).
//   kaneda    the energy is held: after a spin-up of 5 time units, max |E(t) − E(t_s)| / E(t_s)
//             over the next 10 turnover times T0 (T0 = Λ/u_rms measured at t_s)
//   machiels  ε = eps_forcing injected: the energy drifts until the dissipation matches, so the
//             spin-up is longer (30 time units, about 12 T0); then over 10 T0 the mean
//             dissipation against eps_forcing, and the energy balance ⟨ε⟩ + ΔE/T − eps_forcing
//             (the part of the mismatch that the window's energy change does not explain)
// Both print the Table-I quantities at the window's end (docs/guide/hit_precursor.md).
// Usage: hit [--case kaneda|machiels|all] [--n 64] [--eps 0.1] [--json FILE]
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "../common/root_print.hpp"
#include "../common/summary.hpp"
#include "fft/runtime.hpp"
#include "fft/transform.hpp"
#include "operators/dealias.hpp"
#include "operators/diagnostics.hpp"
#include "solver/navier_stokes.hpp"
#include "turbulence/forcing.hpp"
#include "turbulence/rogallo.hpp"
#include "turbulence/spectrum.hpp"

using namespace wingbeat;
using verification::Summary;
using verification::say;
using verification::world_rank;

namespace {

constexpr double kTau = 6.283185307179586, kNu = 0.01, kWindowT0 = 10.0;

struct Window {
  double e_start = 0, e_end = 0, max_drift = 0, mean_eps = 0, length = 0, t0 = 0;
  turbulence::HitStatistics end;
};

Window run(int n, turbulence::ForcingType type, double eps_forcing, double spin_up) {
  grid::Grid g({{n, n, n}, {kTau, kTau, kTau}}, MPI_COMM_WORLD);
  fft::Transform t(g, fft::Planner::estimate, "", ops::dealias_box(g));  // the production path: pruned
  solver::NavierStokes ns(g, t, {kNu, true});
  turbulence::ForcingParameters fp;
  fp.type = type, fp.kf = 1.0, fp.upper = 1.5, fp.eps = eps_forcing, fp.nu = kNu;
  ns.add_term(std::make_unique<turbulence::HitForcing>(g, fp));
  auto u = fft::make_vector_field(g);
  turbulence::RogalloParameters rp;
  rp.seed = 2019, rp.energy = 0.5;
  turbulence::rogallo_field(g, t, rp, u);
  ns.set_velocity(std::move(u));
  const auto rule = time::DtRule::cfl(0.2);
  while (ns.time() < spin_up - 1e-12) ns.step(rule);
  Window w;
  const auto start = turbulence::hit_statistics(g, ns.velocity_hat(), kNu);
  w.e_start = start.energy, w.t0 = start.turnover;
  const double t_start = ns.time(), t_end = t_start + kWindowT0 * w.t0;
  double eps_prev = start.dissipation, t_prev = t_start, integral = 0.0;
  while (ns.time() < t_end - 1e-12) {
    ns.step(rule);
    const double e = ops::kinetic_energy(g, ns.velocity_hat()), eps = ops::dissipation(g, ns.velocity_hat(), kNu);
    w.max_drift = std::max(w.max_drift, std::abs(e - w.e_start) / w.e_start);
    integral += 0.5 * (eps + eps_prev) * (ns.time() - t_prev);  // trapezoidal in time
    eps_prev = eps, t_prev = ns.time();
  }
  w.length = ns.time() - t_start;
  w.mean_eps = integral / w.length;
  w.end = turbulence::hit_statistics(g, ns.velocity_hat(), kNu);
  w.e_end = w.end.energy;
  say("  %s %d^3: window %.3f .. %.3f (10 T0, T0 = %.3f), %ld steps; E %.6f -> %.6f, mean eps %.6f\n",
      type == turbulence::ForcingType::kaneda ? "kaneda" : "machiels", n, t_start, ns.time(), w.t0,
      ns.step_count(), w.e_start, w.e_end, w.mean_eps);
  const auto& s = w.end;
  say("    at the end: E %.5f eps %.5f u_rms %.5f Lambda %.4f lambda %.4f eta %.5f T0 %.4f Re_lambda %.2f kmax_eta %.3f\n",
      s.energy, s.dissipation, s.u_rms, s.integral, s.taylor, s.kolmogorov, s.turnover, s.re_lambda, s.kmax_eta);
  return w;
}

}  // namespace

int main(int argc, char** argv) {
  fft::Runtime runtime(&argc, &argv);
  std::string which = "all", json;
  int n = 64;
  double eps = 0.1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument("option " + a + " needs a value");
      return argv[++i];
    };
    if (a == "--case") which = value();
    else if (a == "--json") json = value();
    else if (a == "--n") n = std::stoi(value());
    else if (a == "--eps") eps = std::stod(value());
    else {
      say("unknown option '%s'\nusage: hit [--case kaneda|machiels|all] [--n 64] [--eps 0.1] [--json FILE]\n", a.c_str());
      return 2;
    }
  }
  Summary summary("hit");
  if (which == "all" || which == "kaneda") {
    const Window w = run(n, turbulence::ForcingType::kaneda, 0.0, 5.0);
    summary.add("kaneda_energy_drift", w.max_drift, "max |E - E(t_s)|/E(t_s) over 10 T0");
    summary.add("kaneda_T0", w.t0);
    summary.add("kaneda_re_lambda", w.end.re_lambda);
    summary.add("kaneda_kmax_eta", w.end.kmax_eta);
  }
  if (which == "all" || which == "machiels") {
    const Window w = run(n, turbulence::ForcingType::machiels, eps, 30.0);
    summary.add("machiels_dissipation_error", std::abs(w.mean_eps - eps) / eps, "|<eps> - eps_forcing|/eps_forcing");
    summary.add("machiels_balance_error", std::abs(w.mean_eps + (w.e_end - w.e_start) / w.length - eps) / eps,
                "|<eps> + dE/T - eps_forcing|/eps_forcing");
    summary.add("machiels_energy_change", (w.e_end - w.e_start) / w.e_start);
    summary.add("machiels_re_lambda", w.end.re_lambda);
  }
  if (world_rank() == 0) {
    summary.print();
    if (!json.empty()) summary.write_json(json);
  }
  return 0;
}

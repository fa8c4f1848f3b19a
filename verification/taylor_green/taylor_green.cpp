// Taylor–Green verification of the spectral Navier–Stokes core (REFERENCES.md §A1):
//   tg2d     2-D Taylor–Green in the y–z plane, exact decay, at 1 and at all ranks
//   schemes  3-D TGV Re = 100, fixed dt, dt/2, dt/4, dt/8 against RK4 at 0.1/64: the order of
//            every registered time scheme (AB2, AB2_ETD, RK2, RK4)
//   tgv1600  3-D TGV Re = 1600 at the requested sizes: ε(t) against the 512³ reference
//   ranks    20 steps at 32³ on 1 rank and on all ranks: the difference
// Usage: taylor_green --case NAME [--n 64,128] [--cfl 0.25] [--reference CSV] [--json FILE]
// (--reference defaults to the project's verification/reference/taylor_green_re1600.csv)
#include <mpi.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../common/root_print.hpp"
#include "../common/summary.hpp"
#include "fft/runtime.hpp"
#include "fft/transform.hpp"
#include "io/time_series.hpp"
#include "operators/dealias.hpp"
#include "operators/diagnostics.hpp"
#include "solver/initial_conditions.hpp"
#include "solver/fluid_scheme.hpp"
#include "solver/navier_stokes.hpp"

using namespace wingbeat;
using verification::Summary;
using verification::say;
using verification::world_rank;

namespace {

constexpr double kTau = 6.283185307179586;

grid::Box cube(int n) { return {{n, n, n}, {kTau, kTau, kTau}}; }

// ---- tg2d -------------------------------------------------------------------------------------
double tg2d_error(MPI_Comm comm) {
  const double nu = 0.1;
  grid::Grid g(cube(32), comm);
  fft::Transform t(g, fft::Planner::estimate, "", ops::dealias_box(g));  // the production path: pruned
  solver::NavierStokes ns(g, t, {nu, true});
  auto u = fft::make_vector_field(g), exact = fft::make_vector_field(g);
  solver::taylor_green_2d(g, nu, 0.0, u);
  ns.set_velocity(std::move(u));
  u = fft::make_vector_field(g);
  const auto rule = time::DtRule::cfl(0.5);
  double worst = 0.0;
  while (ns.time() < 1.0 - 1e-12) {
    ns.step(rule);
    ns.velocity_now(u);
    solver::taylor_green_2d(g, nu, ns.time(), exact);
    worst = std::max(worst, solver::max_relative_difference(g, u, exact));
  }
  return worst;
}

void run_tg2d(Summary& s) {
  const double e1 = tg2d_error(MPI_COMM_SELF);  // every rank alone: the 1-rank run
  const double en = tg2d_error(MPI_COMM_WORLD);
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  s.add("tg2d_max_rel_error_np1", e1, "32^3, nu=0.1, t=0..1, max over steps");
  s.add("tg2d_max_rel_error_np" + std::to_string(ranks), en);
  s.add("tg2d_max_rel_error", std::max(e1, en), "target <= 1e-12");
}

// ---- the order of every registered time scheme ----------------------------------------------
void tgv_velocity_at(const grid::Grid& g, const std::string& scheme, double nu, double dt, double tmax,
                     fft::VectorField& out) {
  fft::Transform t(g, fft::Planner::estimate, "", ops::dealias_box(g));  // the production path: pruned
  solver::NavierStokes ns(g, t, {nu, true, scheme});
  auto u = fft::make_vector_field(g);
  solver::taylor_green_3d(g, u);
  ns.set_velocity(std::move(u));
  const auto rule = time::DtRule::fixed(dt);
  const long steps = std::lround(tmax / dt);
  for (long k = 0; k < steps; ++k) ns.step(rule);
  ns.velocity_now(out);
}

/// A key of the summary from a scheme's name: AB2_ETD -> ab2_etd.
std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

void run_schemes(Summary& s) {
  const int n = 32;
  const double nu = 0.01, tmax = 1.0;
  grid::Grid g(cube(n), MPI_COMM_WORLD);
  // One reference for all: RK4 at dt = 0.1/64 (its error, ~C dt⁴, is far below every other
  // scheme's smallest). The spatial discretization is the same, so each scheme converges to it.
  auto reference = fft::make_vector_field(g), u = fft::make_vector_field(g);
  tgv_velocity_at(g, "RK4", nu, 0.1 / 64, tmax, reference);
  for (const auto& scheme : solver::fluid_schemes()) {
    // Steps whose errors lie well above round-off and inside the asymptotic range.
    const double dt0 = scheme.order >= 4 ? 0.1 : 0.02;
    std::vector<double> dts, errors;
    const std::string key = lower(scheme.key);
    for (int level = 0; level < 4; ++level) {
      const double dt = dt0 / (1 << level);
      tgv_velocity_at(g, scheme.key, nu, dt, tmax, u);
      const double e = solver::max_relative_difference(g, u, reference);
      say("  %-8s dt = %-10.6g max rel error vs RK4 at dt = 0.1/64: %.6e\n", scheme.key.c_str(), dt, e);
      dts.push_back(dt), errors.push_back(e);
      s.add(key + "_error_dt" + std::to_string(level), e);
    }
    s.add(key + "_order", verification::fitted_order(dts, errors),
          "3-D TGV Re=100, 32^3, t=1; target " + std::to_string(scheme.order) + " (" + scheme.summary + ")");
  }
}

// ---- TGV Re = 1600 ----------------------------------------------------------------------------
struct ReferenceRow {
  double t, E, eps, Z;
};

/// The reference rows (verification/reference/taylor_green_re1600.csv: "t,E,eps,Z" after '#'
/// comments). A missing, unreadable or short file is an error, never a comparison skipped.
std::vector<ReferenceRow> read_reference(const std::string& file) {
  std::vector<ReferenceRow> rows;
  std::ifstream in(file);
  if (!in) throw std::runtime_error("tgv1600: cannot read the reference file '" + file + "'");
  std::string line;
  int number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    if (!header) {  // the column names, checked so that a reordered file cannot be misread
      if (line != "t,E,eps,Z")
        throw std::runtime_error(file + ":" + std::to_string(number) + ": expected the header 't,E,eps,Z', found '" +
                                 line + "'");
      header = true;
      continue;
    }
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ss(line);
    ReferenceRow r{};
    if (!(ss >> r.t >> r.E >> r.eps >> r.Z) || !std::isfinite(r.t) || !std::isfinite(r.eps) || r.eps <= 0)
      throw std::runtime_error(file + ":" + std::to_string(number) + ": expected four finite numbers t,E,eps,Z "
                               "with eps > 0");
    rows.push_back(r);
  }
  if (rows.size() < 2) throw std::runtime_error(file + ": fewer than two reference rows");
  return rows;
}

double interpolate(const std::vector<double>& t, const std::vector<double>& y, double at) {
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i] >= at) {
      const double w = (at - t[i - 1]) / (t[i] - t[i - 1]);
      return (1 - w) * y[i - 1] + w * y[i];
    }
  return NAN;
}

/// Peak of a sampled curve, refined by the parabola through the largest sample and its
/// neighbours (non-uniform spacing allowed). Returns {time, value}.
std::pair<double, double> peak(const std::vector<double>& t, const std::vector<double>& y) {
  const auto i = static_cast<std::size_t>(std::max_element(y.begin(), y.end()) - y.begin());
  if (i == 0 || i + 1 >= y.size()) return {t[i], y[i]};
  const double x0 = t[i - 1], x1 = t[i], x2 = t[i + 1], y0 = y[i - 1], y1 = y[i], y2 = y[i + 1];
  const double d0 = (y1 - y0) / (x1 - x0), d1 = (y2 - y1) / (x2 - x1), a = (d1 - d0) / (x2 - x0);
  if (a >= 0) return {x1, y1};
  const double b = d0 - a * (x0 + x1);  // y = a x² + b x + c
  const double tp = -b / (2 * a);
  return {tp, y1 + a * (tp - x1) * (tp - x1) + (b + 2 * a * x1) * (tp - x1)};
}

void run_tgv1600(Summary& s, const std::vector<int>& sizes, const std::vector<ReferenceRow>& reference,
                 double cfl) {
  const double nu = 1.0 / 1600.0, tmax = 10.0;
  // Peak time of the reference: its row of largest ε (8.97 in the 512³ file).
  const double t_ref_peak = std::max_element(reference.begin(), reference.end(), [](auto& a, auto& b) {
                              return a.eps < b.eps;
                            })->t;
  std::vector<double> peak_time_errors;
  for (int n : sizes) {
    grid::Grid g(cube(n), MPI_COMM_WORLD);
    fft::Transform t(g, fft::Planner::measure, "", ops::dealias_box(g));
    solver::NavierStokes ns(g, t, {nu, true});
    auto u = fft::make_vector_field(g);
    solver::taylor_green_3d(g, u);
    ns.set_velocity(std::move(u));
    std::vector<double> times{0.0}, energy{ops::kinetic_energy(g, ns.velocity_hat())},
        eps_z{2 * nu * ops::enstrophy(g, ns.velocity_hat())};
    const auto rule = time::DtRule::cfl(cfl);
    const double wall0 = MPI_Wtime();
    while (ns.time() < tmax - 1e-12) {
      ns.step(rule);
      times.push_back(ns.time());
      energy.push_back(ops::kinetic_energy(g, ns.velocity_hat()));
      eps_z.push_back(2 * nu * ops::enstrophy(g, ns.velocity_hat()));
      if (ns.step_count() % 200 == 0)
        say("  tgv1600 %d^3: step %ld t = %.3f E = %.6f 2nuZ = %.6f\n", n, ns.step_count(),
            ns.time(), energy.back(), eps_z.back());
    }
    const double wall = MPI_Wtime() - wall0;
    // ε = −dE/dt by central differences on the (possibly non-uniform) step times.
    std::vector<double> eps(times.size(), NAN);
    for (std::size_t i = 1; i + 1 < times.size(); ++i) {
      const double h0 = times[i] - times[i - 1], h1 = times[i + 1] - times[i];
      eps[i] = -(energy[i + 1] * h0 * h0 - energy[i - 1] * h1 * h1 - energy[i] * (h0 * h0 - h1 * h1)) /
               (h0 * h1 * (h0 + h1));
    }
    const std::size_t last = times.size() - 1;  // one-sided differences at the two ends
    eps.front() = -(energy[1] - energy[0]) / (times[1] - times[0]);
    eps[last] = -(energy[last] - energy[last - 1]) / (times[last] - times[last - 1]);
    if (world_rank() == 0) {
      io::TimeSeriesFile out("tgv1600_" + std::to_string(n) + ".t", {"time", "E", "eps=-dE/dt", "2nuZ"});
      for (std::size_t i = 0; i < times.size(); ++i) out.append({times[i], energy[i], eps[i], eps_z[i]});
    }
    const std::string p = "tgv1600_" + std::to_string(n);
    const auto [tp, ep] = peak(times, eps);
    const auto [tz, ez] = peak(times, eps_z);
    s.add(p + "_peak_eps", ep, "-dE/dt; reference 0.012858");
    s.add(p + "_peak_t", tp, "reference 8.97");
    peak_time_errors.push_back(std::abs(tp - t_ref_peak));
    s.add(p + "_peak_2nuZ", ez);
    s.add(p + "_peak_2nuZ_t", tz);
    s.add(p + "_steps", static_cast<double>(ns.step_count()));
    s.add(p + "_wall_s", wall);
    for (const auto& r : reference) {
      if (r.t < 4.99 || r.t > 10.01) continue;
      char key[64];
      std::snprintf(key, sizeof key, "%s_eps_relerr_t%g", p.c_str(), r.t);
      std::string k = key;
      std::replace(k.begin(), k.end(), '.', 'p');
      s.add(k, std::abs(interpolate(times, eps, r.t) - r.eps) / r.eps, "|eps - eps_ref|/eps_ref");
    }
  }
  // Does the peak time converge towards the reference as the grid is refined?
  if (peak_time_errors.size() >= 2)
    s.add("tgv1600_peak_t_error_ratio", peak_time_errors.back() / peak_time_errors.front(),
          "|t_peak - t_ref| finest / coarsest grid; < 1 when converging");
}

// ---- rank invariance --------------------------------------------------------------------------
void run_ranks(Summary& s) {
  const int n = 32, steps = 20;
  const double nu = 1.0 / 1600.0;
  auto advance = [&](const grid::Grid& g, fft::VectorField& out) {
    fft::Transform t(g, fft::Planner::estimate, "", ops::dealias_box(g));  // the production path: pruned
    solver::NavierStokes ns(g, t, {nu, true});
    auto u = fft::make_vector_field(g);
    solver::taylor_green_3d(g, u);
    ns.set_velocity(std::move(u));
    const auto rule = time::DtRule::cfl(0.3);
    for (int k = 0; k < steps; ++k) ns.step(rule);
    ns.velocity_now(out);
  };
  grid::Grid all(cube(n), MPI_COMM_WORLD), one(cube(n), MPI_COMM_SELF);
  auto u_all = fft::make_vector_field(all), u_one = fft::make_vector_field(one);
  advance(all, u_all);
  advance(one, u_one);
  // Compare this rank's slab of the distributed run with the same planes of its own 1-rank run.
  double diff = 0.0, scale = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int z = 0; z < all.z_count(); ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          const double a = u_all[c].real()[all.physical_index(z, y, x)];
          const double b = u_one[c].real()[one.physical_index(all.z_begin() + z, y, x)];
          diff = std::max(diff, std::abs(a - b));
          scale = std::max(scale, std::abs(b));
        }
  MPI_Allreduce(MPI_IN_PLACE, &diff, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &scale, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  s.add("rank_invariance", diff / scale,
        "max |u_np1 - u_np" + std::to_string(ranks) + "| / max|u|, 20 steps 32^3; target <= 1e-12");
}

std::vector<int> parse_sizes(const std::string& text) {
  std::vector<int> sizes;
  for (double n : verification::parse_list(text)) sizes.push_back(static_cast<int>(n));
  return sizes;
}

}  // namespace

int main(int argc, char** argv) {
  fft::Runtime runtime(&argc, &argv);
  std::string which = "all", json, reference = WINGBEAT_TGV_REFERENCE;
  std::vector<int> sizes{64, 128};
  double cfl = 0.25;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument("option " + a + " needs a value");
      return argv[++i];
    };
    if (a == "--case") which = value();
    else if (a == "--json") json = value();
    else if (a == "--n") sizes = parse_sizes(value());
    else if (a == "--reference") reference = value();
    else if (a == "--cfl") cfl = std::stod(value());
    else {
      say("unknown option '%s'\nusage: taylor_green --case all|tg2d|schemes|tgv1600|ranks "
          "[--n 64,128] [--cfl 0.25] [--reference CSV] [--json FILE]\n", a.c_str());
      return 2;
    }
  }
  if (which != "all" && which != "tg2d" && which != "schemes" && which != "tgv1600" && which != "ranks") {
    say("unknown case '%s' (allowed: all, tg2d, schemes, tgv1600, ranks)\n", which.c_str());
    return 2;
  }
  Summary summary("taylor_green");
  const bool all = which == "all";
  if (all || which == "tg2d") run_tg2d(summary);
  if (all || which == "schemes") run_schemes(summary);
  if (all || which == "tgv1600") {
    std::vector<ReferenceRow> rows;
    try {  // before any run: a bad reference must not cost minutes of solver time first
      rows = read_reference(reference);
    } catch (const std::runtime_error& e) {
      say("%s\n", e.what());
      return 2;
    }
    run_tgv1600(summary, sizes, rows, cfl);
  }
  if (all || which == "ranks") run_ranks(summary);
  if (world_rank() == 0) {
    summary.print();
    if (!json.empty()) summary.write_json(json);
  }
  return 0;
}

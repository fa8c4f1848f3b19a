// Thin-wing force convergence (the seed paper's appendix, Engels et al. 2019): one bumblebee wing
// without body, flapping with the bumblebee kinematics in a periodic 2R x 2R x 2R box of fluid
// at rest, wing thickness h = 4 dx, C_eta = (K_eta dx)^2 / nu with K_eta = 0.074, nu = 5.9204e-4.
// The error of each force component is
//     eps_i = | int (F_i - F_ref,i) dt | / | int F_ref,i dt |
// over a time window, against the finest grid of the list, and its order is the least-squares
// slope of log eps against log dx over the other grids. The paper ran 192^3 ... 1024^3 over two
// wing beats; this program is sized for 2 cores: a window of the first downstroke and grids
// from 32^3 (the defaults; see docs/results/verification.md for what CI runs).
//
// The hinge is at the box centre, the stroke plane horizontal (body attitude and eta0 zero), so
// the wing's lift is +z; F = F_penal + F_unst of the wing (colour 2), as forces.t sums them.
// Usage: thin_wing --kinematics FILE [--n 32,48,64,96] [--t-end 0.4] [--window 0.1,0.4]
//                  [--cfl 0.1] [--json FILE] [--data PREFIX]
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "../common/summary.hpp"
#include "fft/runtime.hpp"
#include "fft/transform.hpp"
#include "insect/body_shapes.hpp"
#include "insect/insect.hpp"
#include "insect/insect_term.hpp"
#include "io/kinematics_file.hpp"
#include "io/time_series.hpp"
#include "operators/dealias.hpp"
#include "penalization/mask_store.hpp"
#include "penalization/mean_flow.hpp"
#include "penalization/penalty_term.hpp"
#include "post/cycle_average.hpp"
#include "solver/navier_stokes.hpp"

using namespace wingbeat;
using verification::Summary;

namespace {

constexpr double kNu = 5.9204e-4, kKEta = 0.074, kBox = 2.0;

struct Options {
  std::string kinematics, json, data;
  std::vector<int> grids{32, 48, 64, 96};
  double t_end = 0.4, window_begin = 0.1, window_end = 0.4, cfl = 0.1;
};

struct GridRun {
  int n = 0;
  double dx = 0, c_eta = 0, seconds = 0;
  long steps = 0;
  std::array<double, 3> mean{};  // window means of F + F_unst
  post::TimeSeries forces;       // time, Fx, Fy, Fz
};

GridRun run_grid(int n, const insect::FourierKinematics& kinematics, const Options& o) {
  GridRun r;
  r.n = n;
  grid::Grid g({{n, n, n}, {kBox, kBox, kBox}}, MPI_COMM_WORLD);
  fft::Transform fft(g, fft::Planner::estimate, "", ops::dealias_box(g));  // the production path: pruned
  solver::NavierStokes ns(g, fft, {kNu, true, "AB2"});
  r.dx = g.spacing(grid::X);
  r.c_eta = std::pow(kKEta * r.dx, 2) / kNu;

  insect::InsectParameters ip;
  ip.centre = {0.5 * kBox, 0.5 * kBox, 0.5 * kBox};
  ip.body = insect::make_no_body(), ip.right_wing = false, ip.periodic = true;
  ip.wing_thickness = 4.0 * r.dx;
  ip.smooth = r.dx;  // FLUSI: one grid spacing
  ip.left = ip.right = insect::fourier_motion(kinematics);
  insect::Insect bee(ip, {kBox, kBox, kBox});

  penal::MaskStore store(g);
  auto& region = store.add_region("wing", {0, 0, 0}, {n, n, n});  // the wing sweeps the box
  auto penalization = std::make_unique<penal::Penalization>(store, r.c_eta, 0.99,
                                                            penal::Vec{ip.centre[0], ip.centre[1], ip.centre[2]}, true);
  penal::Penalization& loads = *penalization;
  ns.add_term(std::move(penalization));
  ns.add_term(std::make_unique<insect::InsectTerm>(bee, region, loads, insect::WingInertia{}));
  // Fluid at rest, its mean pinned at 0: the box's momentum does not drift with the wing's push.
  ns.add_term(std::make_unique<penal::MeanFlow>(
      g, std::array<penal::MeanFlowMode, 3>{penal::MeanFlowMode::fixed, penal::MeanFlowMode::fixed, penal::MeanFlowMode::fixed},
      std::array<double, 3>{0, 0, 0}, 1.0, nullptr));
  ns.set_velocity(fft::make_vector_field(g));

  auto rule = time::DtRule::cfl(o.cfl);
  rule.end_at(o.t_end);
  r.forces.columns = {"time", "Fx", "Fy", "Fz"};
  auto record = [&] {
    const auto& w = loads.part(2);
    r.forces.rows.push_back({loads.time(), w.force[0] + w.force_unst[0], w.force[1] + w.force_unst[1],
                             w.force[2] + w.force_unst[2]});
  };
  const double t0 = MPI_Wtime();
  while (ns.time() < o.t_end - 1e-12) {
    const auto info = ns.step(rule);
    if (info.status != solver::StepStatus::ok) throw std::runtime_error("thin wing: step failed at n = " + std::to_string(n));
    record();  // the loads of the step's right-hand side, at its start
    ++r.steps;
  }
  ns.prepare_rhs();  // the loads at t_end
  record();
  r.seconds = MPI_Wtime() - t0;
  const auto window = post::cycle_means(r.forces, o.window_end - o.window_begin, o.window_begin);
  for (int c = 0; c < 3; ++c) r.mean[c] = window.front().means[c];
  return r;
}

/// The order p of F(h) = F* + C h^p through three grids h1 > h2 > h3 (any ratios), from the
/// ratio of successive differences (F2 − F1)/(F3 − F2) = (h1^p − h2^p)/(h2^p − h3^p), by
/// bisection on p in [0.05, 8]; NaN when the differences change sign (not in the asymptotic
/// range) or no p fits.
double observed_order(double h1, double h2, double h3, double f1, double f2, double f3) {
  const double q = (f2 - f1) / (f3 - f2);
  if (!(q > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  auto g = [&](double p) { return (std::pow(h1, p) - std::pow(h2, p)) / (std::pow(h2, p) - std::pow(h3, p)) - q; };
  double a = 0.05, b = 8.0;
  if (g(a) * g(b) > 0.0) return std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 100; ++i) {
    const double m = 0.5 * (a + b);
    (g(a) * g(m) <= 0.0 ? b : a) = m;
  }
  return 0.5 * (a + b);
}

}  // namespace

int main(int argc, char** argv) {
  fft::Runtime runtime(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--kinematics") o.kinematics = v;
    else if (a == "--json") o.json = v;
    else if (a == "--data") o.data = v;
    else if (a == "--t-end") o.t_end = std::stod(v);
    else if (a == "--cfl") o.cfl = std::stod(v);
    else if (a == "--n") {
      o.grids.clear();
      for (double x : verification::parse_list(v)) o.grids.push_back(static_cast<int>(x));
    } else if (a == "--window") {
      const auto w = verification::parse_list(v);
      if (w.size() != 2) throw std::invalid_argument("--window needs BEGIN,END");
      o.window_begin = w[0], o.window_end = w[1];
    } else {
      if (rank == 0) std::fprintf(stderr, "thin_wing: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (o.kinematics.empty() || o.grids.size() < 3 || o.window_end > o.t_end || o.window_begin >= o.window_end) {
    if (rank == 0)
      std::fprintf(stderr, "usage: thin_wing --kinematics FILE [--n 32,48,64,96 (3 or more, finest last)] "
                           "[--t-end T] [--window A,B (B <= T)] [--cfl C] [--json FILE] [--data PREFIX]\n");
    return 2;
  }
  const auto kinematics = io::read_kinematics_file(o.kinematics);

  std::vector<GridRun> runs;
  for (int n : o.grids) {
    runs.push_back(run_grid(n, kinematics, o));
    const auto& r = runs.back();
    if (rank == 0) {
      std::printf("n = %4d  dx = %.5f  C_eta = %.3e  steps %5ld  %7.1f s  mean F = (%+.6f, %+.6f, %+.6f)\n", r.n,
                  r.dx, r.c_eta, r.steps, r.seconds, r.mean[0], r.mean[1], r.mean[2]);
      std::fflush(stdout);
      if (!o.data.empty()) {
        io::TimeSeriesFile f(o.data + "_n" + std::to_string(r.n) + ".t", r.forces.columns);
        for (const auto& row : r.forces.rows) f.append(row);
      }
    }
  }

  const GridRun& ref = runs.back();
  Summary s("thin_wing");
  s.add("reference_n", ref.n, "finest grid, the reference");
  s.add("window_begin", o.window_begin);
  s.add("window_end", o.window_end);
  const char* axis = "xyz";
  std::vector<double> h;
  std::vector<std::array<double, 3>> errors;
  for (std::size_t k = 0; k + 1 < runs.size(); ++k) {
    h.push_back(runs[k].dx);
    std::array<double, 3> e{};
    for (int c = 0; c < 3; ++c) {
      e[c] = std::abs(runs[k].mean[c] - ref.mean[c]) / std::abs(ref.mean[c]);
      s.add("error_" + std::string(1, axis[c]) + "_n" + std::to_string(runs[k].n), e[c]);
    }
    errors.push_back(e);
  }
  for (int c = 0; c < 3; ++c) {
    std::vector<double> e;
    for (const auto& x : errors) e.push_back(x[c]);
    s.add(std::string("force_order_") + axis[c], verification::fitted_order(h, e), "least-squares slope, paper ~1.5");
  }
  // Without the reference: the order seen by the three finest grids, and how much each error
  // shrinks from one grid to the next (the smallest ratio over components and grid pairs).
  const std::size_t m = runs.size();
  for (int c = 0; c < 3; ++c)
    s.add(std::string("observed_order_") + axis[c],
          observed_order(runs[m - 3].dx, runs[m - 2].dx, runs[m - 1].dx, runs[m - 3].mean[c], runs[m - 2].mean[c],
                         runs[m - 1].mean[c]),
          "three finest grids, no reference (NaN: not monotone)");
  double shrink = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < errors.size(); ++k)
    for (int c = 0; c < 3; ++c) shrink = std::min(shrink, errors[k][c] / errors[k + 1][c]);
  s.add("error_shrink_min", shrink, "min over components of error(n_k) / error(n_k+1); > 1: errors fall");
  for (const auto& r : runs) {
    const std::string n = std::to_string(r.n);
    for (int c = 0; c < 3; ++c) s.add("mean_F" + std::string(1, axis[c]) + "_n" + n, r.mean[c]);
    s.add("seconds_n" + n, r.seconds);
  }
  if (rank == 0) {
    s.print();
    if (!o.json.empty()) s.write_json(o.json);
    if (!o.data.empty()) {
      io::TimeSeriesFile f(o.data + "_errors.t", {"dx", "n", "error_x", "error_y", "error_z"});
      for (std::size_t k = 0; k < errors.size(); ++k)
        f.append({h[k], static_cast<double>(runs[k].n), errors[k][0], errors[k][1], errors[k][2]});
    }
  }
  return 0;
}

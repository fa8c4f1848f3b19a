// Poiseuille flow between penalized walls (REFERENCES.md §A2.3): the convergence of volume
// penalization. Plane channel in y, driven by a uniform body force G along x, sharp walls
// (h = 0) with both interfaces midway between grid points, mean flow free (not pinned), run
// from the exact penalized profile to the discrete steady state. Errors against the exact
// solution of the penalized problem and against the no-slip profile u = G (a² − y²)/(2ν).
//   --study penalized   fixed C_eta, ny = 32 … 512: error vs exact penalized solution
//   --study dx          C_eta = (K_eta dy)²/nu, K_eta = 1 and 0.074: error vs no-slip, in dy
//   --study ceta        ny = 512, C_eta over two decades: error vs no-slip, in C_eta
// Usage: poiseuille --study NAME [--json FILE] [--data FILE]
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../common/summary.hpp"
#include "fft/runtime.hpp"
#include "fft/transform.hpp"
#include "io/time_series.hpp"
#include "penalization/mask_store.hpp"
#include "penalization/penalty_term.hpp"
#include "penalization/shapes.hpp"
#include "penalization/smooth_step.hpp"
#include "solver/navier_stokes.hpp"
#include "solver/uniform_force.hpp"

using namespace wingbeat;
using verification::Summary;

namespace {

constexpr double kNu = 1.0, kG = 1.0, kA = 0.25, kB = 0.25;  // L = 2(a + b) = 1

/// Exact steady solution of ν u'' + G − (χ/C_η) u = 0 with sharp walls (REFERENCES.md §A2.3);
/// s = distance from the channel centre line in [−L/2, L/2).
double exact_penalized(double s, double c_eta) {
  const double delta = std::sqrt(kNu * c_eta);
  if (std::abs(s) < kA) {
    const double c0 = kG * kA * kA / (2 * kNu) + kG * c_eta + kG * kA * delta / kNu / std::tanh(kB / delta);
    return c0 - kG * s * s / (2 * kNu);
  }
  const double sw = std::abs(s) - (kA + kB);  // offset from the wall centre, in [−b, b]
  return kG * c_eta + kG * kA * delta / (kNu * std::sinh(kB / delta)) * std::cosh(sw / delta);
}

double exact_noslip(double s) { return kG * (kA * kA - s * s) / (2 * kNu); }

struct Errors {
  double penalized, noslip;
  long steps;
};

/// Runs the channel at ny points and C_eta to a steady state; returns the max errors. The
/// exponential AB2 is used because its steady states are exact: with the integrating factor
/// the steady state carries an O(ν|k|² dt) error, and dt ~ C_eta puts it at O(1) on the
/// scale δ = sqrt(ν C_eta) of the penalization layer (reported by --study penalized).
Errors run_channel(int ny, double c_eta, const std::string& scheme = "AB2_ETD") {
  const grid::Box box{{4, ny, 4}, {1.0, 1.0, 1.0}};
  grid::Grid g(box, MPI_COMM_SELF);
  fft::Transform t(g);
  solver::NavierStokes ns(g, t, {kNu, true, scheme});
  const double dy = g.spacing(grid::Y), yc = 0.5 * dy;  // interfaces yc ± a are midway between points
  penal::MaskStore store(g);
  penal::add_channel_wall(store, grid::Y, yc + 0.5, 2 * kB, 0.0);
  ns.add_term(std::make_unique<penal::Penalization>(store, c_eta, 0.99, penal::Vec{0, 0, 0}, false));
  ns.add_term(std::make_unique<solver::UniformForce>(g, std::array<double, 3>{kG, 0.0, 0.0}));
  // Started from the exact penalized profile, not from rest: the steady state is unique (the
  // run stops at the same residual), and the discrete one lies within the discretization
  // error of it, so the transient to decay is ~1e-3 instead of 1 (a third fewer steps).
  {
    fft::VectorField& u0 = ns.initial_velocity_buffer();
    for (int z = 0; z < g.z_count(); ++z)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < g.n(grid::X); ++i)
          u0[0].real()[g.physical_index(z, j, i)] = exact_penalized(penal::periodic_offset(j * dy, yc, 1.0), c_eta);
    ns.set_velocity(std::move(u0));
  }

  const double dt = 0.5 * c_eta;  // explicit penalization: stable for dt < C_eta
  const auto rule = time::DtRule::fixed(dt);
  auto u = fft::make_vector_field(g), previous = fft::make_vector_field(g);
  const long check_every = 200;
  double residual = 1.0;
  while (residual > 1e-10) {
    ns.velocity_now(previous);
    for (long k = 0; k < check_every; ++k) ns.step(rule);
    ns.velocity_now(u);
    double change = 0.0, scale = 0.0;
    for (int j = 0; j < ny; ++j) {
      const std::size_t p = g.physical_index(0, j, 0);
      change = std::max(change, std::abs(u[0].real()[p] - previous[0].real()[p]));
      scale = std::max(scale, std::abs(u[0].real()[p]));
    }
    residual = change / (check_every * dt * scale);  // relative rate of change per unit time
  }
  Errors e{0.0, 0.0, ns.step_count()};
  double pen_scale = 0.0;
  for (int j = 0; j < ny; ++j) {
    const double s = penal::periodic_offset(j * dy, yc, 1.0);
    const double v = u[0].real()[g.physical_index(0, j, 0)];
    e.penalized = std::max(e.penalized, std::abs(v - exact_penalized(s, c_eta)));
    pen_scale = std::max(pen_scale, std::abs(exact_penalized(s, c_eta)));
    if (std::abs(s) < kA) e.noslip = std::max(e.noslip, std::abs(v - exact_noslip(s)));
  }
  e.penalized /= pen_scale;
  e.noslip /= exact_noslip(0.0);
  return e;
}

}  // namespace

int main(int argc, char** argv) {
  fft::Runtime runtime(&argc, &argv, 1);
  std::string study, json, data = "poiseuille.dat";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--study") study = argv[i + 1];
    else if (a == "--json") json = argv[i + 1];
    else if (a == "--data") data = argv[i + 1];
  }
  if (study != "penalized" && study != "dx" && study != "ceta") {
    std::fprintf(stderr, "usage: poiseuille --study penalized|dx|ceta [--json FILE] [--data FILE]\n");
    return 2;
  }
  Summary s("poiseuille_" + study);
  io::TimeSeriesFile out(data, {"study", "ny", "C_eta", "K_eta", "err_penalized", "err_noslip", "steps"});
  auto record = [&](double id, int ny, double c, double k, const Errors& e) {
    out.append({id, double(ny), c, k, e.penalized, e.noslip, double(e.steps)});
    std::printf("  ny = %5d  C_eta = %.4e  K_eta = %-6g  err_pen = %.4e  err_noslip = %.4e  (%ld steps)\n", ny, c,
                k, e.penalized, e.noslip, e.steps);
    std::fflush(stdout);
  };
  if (study == "penalized") {
    const double c_eta = 1e-2;
    std::vector<double> h, err;
    for (int ny : {32, 64, 128, 256, 512}) {
      const Errors e = run_channel(ny, c_eta);
      record(0, ny, c_eta, std::sqrt(kNu * c_eta) * ny, e);
      h.push_back(1.0 / ny), err.push_back(e.penalized);
    }
    s.add("penalized_order", verification::fitted_order(h, err), "C_eta = 1e-2, ny = 32..512; target >= 1.8");
    s.add("penalized_error_512", err.back());
    const Errors flusi = run_channel(128, c_eta, "AB2");
    s.add("penalized_error_128_integrating_factor", flusi.penalized,
          "FLUSI's AB2-IF steady state at ny = 128, dt = C_eta/2 (biased by dt)");
  }
  if (study == "dx") {
    for (double K : {1.0, 0.074}) {
      std::vector<double> h, err;
      const std::vector<int> sizes = K == 1.0 ? std::vector<int>{32, 64, 128, 256} : std::vector<int>{16, 24, 32};
      for (int ny : sizes) {
        const double dy = 1.0 / ny, c_eta = (K * dy) * (K * dy) / kNu;
        const Errors e = run_channel(ny, c_eta);
        record(1, ny, c_eta, K, e);
        h.push_back(dy), err.push_back(e.noslip);
      }
      const std::string key = K == 1.0 ? "noslip_order_dx" : "noslip_order_dx_keta0074";
      s.add(key, verification::fitted_order(h, err),
            K == 1.0 ? "K_eta = 1, ny = 32..256; target 1.0 +- 0.15" : "K_eta = 0.074 (seed paper), ny = 16..32");
    }
  }
  if (study == "ceta") {
    const int ny = 512;
    std::vector<double> c, err;
    for (double c_eta : {1e-3, 3.16227766e-4, 1e-4, 3.16227766e-5, 1e-5}) {  // delta >= 1.6 dy
      const Errors e = run_channel(ny, c_eta);
      record(2, ny, c_eta, std::sqrt(kNu * c_eta) * ny, e);
      c.push_back(c_eta), err.push_back(e.noslip);
    }
    s.add("noslip_order_ceta", verification::fitted_order(c, err), "ny = 512, C_eta = 1e-5..1e-3; target 0.5 +- 0.1");
  }
  s.print();
  if (!json.empty()) s.write_json(json);
  return 0;
}

#include "io/run_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace wingbeat::io {

namespace {

// The project's coarsest bee case (app/cases/bumblebee_tethered_demo.ini): dx = R/16, its wing 4 dx.
constexpr double kCoarsestDx = 1.0 / 16, kCoarsestWing = 4.0 / 16;

double smallest_spacing(const grid::Box& b) {
  double dx = 1e300;
  for (int a = 0; a < 3; ++a) dx = std::min(dx, b.length[a] / b.n[a]);
  return dx;
}

}  // namespace

RunEstimate estimate_run(const RunConfig& c, int ranks) {
  RunEstimate e;
  e.ranks = ranks;
  const auto& n = c.box.n;
  e.points = static_cast<long>(n[0]) * n[1] * n[2];
  e.largest_slab_planes = (n[2] + ranks - 1) / ranks;
  e.bytes_per_rank =
      bytes_per_slab_point(ranks) * static_cast<double>(e.largest_slab_planes) * n[1] * n[0] + kBaseBytesPerRank;
  if (c.dt_fixed > 0) {
    e.dt = c.dt_fixed, e.dt_bound = "dt_fixed";
  } else {
    if (!c.physics.insects.empty()) {
      e.u_max = kBeeMaxVelocity;
    } else {
      for (double u : c.mean_flow) e.u_max = std::max(e.u_max, std::abs(u));
    }
    if (e.u_max > 0) e.dt = c.cfl * smallest_spacing(c.box) / e.u_max, e.dt_bound = "CFL";
    // FLUSI's penalization bound: the explicit -chi/C_eta term is stable for dt <= CFL_eta C_eta.
    const double eta_bound = c.physics.penalization ? c.physics.cfl_eta * c.physics.c_eta : 0.0;
    if (eta_bound > 0 && (e.dt == 0 || eta_bound < e.dt)) e.dt = eta_bound, e.dt_bound = "CFL_eta C_eta";
    if (c.dt_max > 0 && (e.dt == 0 || c.dt_max < e.dt)) e.dt = c.dt_max, e.dt_bound = "dt_max";
  }
  if (e.dt > 0 && c.tmax > 0) e.steps = std::ceil(c.tmax / e.dt);
  if (c.nt > 0 && (e.steps == 0 || c.nt < e.steps)) e.steps = static_cast<double>(c.nt);
  return e;
}

std::vector<std::string> resolution_warnings(const RunConfig& c) {
  std::vector<std::string> out;
  if (c.physics.insects.empty()) return out;
  const double dx = c.box.length[1] / c.box.n[1];
  char b[400];
  for (std::size_t k = 0; k < c.physics.insects.size(); ++k) {
    const InsectConfig& ic = c.physics.insects[k];
    const double thickness = ic.wing_thickness_in_dx ? ic.wing_thickness_value * dx : ic.wing_thickness_value;
    if (thickness > kCoarsestWing * (1 + 1e-9)) {
      std::snprintf(b, sizeof b,
                    "insect %zu: its wing is %.3g R thick (WingThickness at dy = R/%.3g), thicker than the 0.25 R of "
                    "the project's coarsest bee case (R/16; the paper's: 0.021 R): its loads mean little",
                    k + 1, thickness, 1.0 / dx);
      out.emplace_back(b);
    }
  }
  if (smallest_spacing(c.box) > kCoarsestDx * (1 + 1e-9)) {
    std::snprintf(b, sizeof b,
                  "dx = R/%.3g is coarser than the project's coarsest bee case (R/16), whose loads are already "
                  "tens of per cent from the next grid's (docs/results/reproduction.md)",
                  1.0 / smallest_spacing(c.box));
    out.emplace_back(b);
  }
  return out;
}

}  // namespace wingbeat::io

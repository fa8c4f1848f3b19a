#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>

#include "fft/transform.hpp"
#include "operators/dealias.hpp"
#include "operators/diagnostics.hpp"
#include "operators/differential.hpp"
#include "penalization/mask_store.hpp"
#include "penalization/mean_flow.hpp"
#include "penalization/penalty_term.hpp"
#include "penalization/shapes.hpp"
#include "penalization/smooth_step.hpp"
#include "solver/initial_conditions.hpp"
#include "solver/navier_stokes.hpp"
#include "sponge/vorticity_sponge.hpp"
#include "test_fields.hpp"

using namespace wingbeat;
using wingbeat::test_fields::tau;

TEST(SmoothStep, IsOneInsideZeroOutsideHalfOnTheSurfaceAndContinuous) {
  EXPECT_DOUBLE_EQ(penal::smooth_step(0.5, 1.0, 0.2), 1.0);
  EXPECT_DOUBLE_EQ(penal::smooth_step(0.8, 1.0, 0.2), 1.0);
  EXPECT_DOUBLE_EQ(penal::smooth_step(1.0, 1.0, 0.2), 0.5);
  EXPECT_DOUBLE_EQ(penal::smooth_step(1.2, 1.0, 0.2), 0.0);
  EXPECT_NEAR(penal::smooth_step(0.8 + 1e-9, 1.0, 0.2), 1.0, 1e-12);
  EXPECT_NEAR(penal::smooth_step(1.1, 1.0, 0.2), 0.5 * (1 + std::cos(0.3 * M_PI / 0.4)), 1e-15);
  EXPECT_DOUBLE_EQ(penal::smooth_step(0.99, 1.0, 0.0), 1.0);  // sharp
  EXPECT_DOUBLE_EQ(penal::smooth_step(1.01, 1.0, 0.0), 0.0);
  EXPECT_NEAR(penal::periodic_offset(0.1, 3.9, 4.0), 0.2, 1e-15);
}

TEST(InletLayer, CoversExactlyTheFirstColumns) {
  grid::Grid g({{16, 8, 8}, {4, 2, 2}}, MPI_COMM_WORLD);
  penal::MaskStore store(g);
  penal::add_inlet_layer(store, 3, {1.246, 0, 0});
  const auto& r = store.regions().at(0);
  EXPECT_EQ(r.size(), static_cast<std::size_t>(3 * 8 * g.z_count()));
  for (std::size_t k = 0; k < r.size(); ++k) {
    EXPECT_LT(r.grid_index(k)[0], 3);
    EXPECT_EQ(r.chi(k), 1.0);
    EXPECT_EQ(r.us(0, k), 1.246);
    EXPECT_EQ(r.colour(k), 0);
  }
  EXPECT_EQ(store.chi_at(2, 5, g.z_begin()), 1.0);
  EXPECT_EQ(store.chi_at(3, 5, g.z_begin()), 0.0);
}

TEST(FlusiShapes, TheChannelWallIsSolidFromPosWallMinusThickWallToPosWall) {
  // FLUSI's add_channel.f90, iChannel=xz: mask = 1 where pos_wall − thick_wall <= y <= pos_wall.
  // dy = 0.125: y = 0.25, 0.375, 0.5 inside [0.25, 0.5] (both edges are grid points); 0.125 and
  // 0.625 outside. Along x and z every point.
  grid::Grid g({{8, 16, 8}, {1, 2, 1}}, MPI_COMM_WORLD);
  penal::MaskStore store(g);
  penal::add_flusi_channel_wall(store, grid::Y, 0.5, 0.25);
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 8; ++i) {
      const double expected = j >= 2 && j <= 4 ? 1.0 : 0.0;
      EXPECT_EQ(store.chi_at(i, j, g.z_begin()), expected) << i << " " << j;
    }
}

TEST(FlusiShapes, TheCylinderHasItsAxisAlongXThroughY0Z0) {
  // FLUSI's draw_cylinder_x: R = sqrt((y − y0)² + (z − z0)²), the same at every x. With h = 0 a
  // point is solid where R < Size/2: about y0 = z0 = 1 with Size = 0.5, dy = dz = 0.125, the
  // offsets (m, n) with m² + n² < 4, i.e. 9 points in each x plane (R = 0.25 gives 0.5).
  grid::Grid g({{8, 16, 16}, {1, 2, 2}}, MPI_COMM_WORLD);
  penal::MaskStore store(g);
  penal::add_cylinder(store, 1.0, 1.0, 0.5, 0.0);
  double local = 0.0;
  for (int z = g.z_begin(); z < g.z_begin() + g.z_count(); ++z)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 8; ++i) local += store.chi_at(i, j, z);
  double total = local;
  MPI_Allreduce(MPI_IN_PLACE, &total, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_DOUBLE_EQ(total, 8 * (9 + 4 * 0.5));  // 9 inside, 4 on the circle (R = 0.25 exactly), per plane
  if (g.z_begin() <= 8 && 8 < g.z_begin() + g.z_count()) {
    for (int i = 0; i < 8; ++i) EXPECT_EQ(store.chi_at(i, 8, 8), 1.0) << i;  // on the axis at every x
  }
}

TEST(MaskRegion, WingsThatTieShareThePointAndAWingTakesOverTheBody) {
  grid::Grid g({{8, 8, 8}, {1, 1, 1}}, MPI_COMM_WORLD);
  penal::MaskStore store(g);
  auto& r = store.add_region("insect", {0, 0, 0}, {8, 8, 8});
  auto solid = [](double chi, double uy, int colour) {
    return [=](double, double, double) { return penal::SolidPoint{chi, {0.0, uy, 0.0}, colour}; };
  };
  r.draw(solid(0.5, 0.0, 1));                 // body
  r.draw(solid(0.5, 2.0, 3), true);           // right wing, equal chi: takes the body's points
  for (std::size_t k = 0; k < r.size(); ++k) ASSERT_EQ(r.colour(k), 3);
  r.draw(solid(0.5 * (1 + 1e-14), -2.0, 2), true);  // left wing, mirrored, equal to round-off
  for (std::size_t k = 0; k < r.size(); ++k) {
    EXPECT_EQ(r.us(1, k), 0.0);               // shared: the mean of +2 and -2
    EXPECT_EQ(r.colour(k), 2);
  }
  for (std::size_t k = 0; k < r.size(); ++k) EXPECT_EQ(r.partner(k), 3);  // the loads go half to each
  r.draw(solid(0.6, -2.0, 3), true);          // clearly larger: the max rule, whole
  for (std::size_t k = 0; k < r.size(); ++k) {
    EXPECT_EQ(r.us(1, k), -2.0);
    EXPECT_EQ(r.partner(k), 0);
  }
}

namespace {
// The point loop gives every local point of the region once, in order, with the indices the
// random-access getters give.
void expect_loop_matches_getters(const grid::Grid& g, const penal::MaskRegion& r) {
  std::size_t next = 0;
  r.for_each_point([&](std::size_t k, std::size_t p, int i, int j, int kz) {
    ASSERT_EQ(k, next++);
    EXPECT_TRUE(r.covers(i, j, kz));
    EXPECT_EQ(p, g.physical_index(kz - g.z_begin(), j, i));
    EXPECT_EQ(r.physical_index(k), p);
    EXPECT_EQ(r.grid_index(k), (std::array<int, 3>{i, j, kz}));
    EXPECT_EQ(r.local_point(i, j, kz), static_cast<long>(k));
  });
  EXPECT_EQ(next, r.size());
}
}  // namespace

TEST(MaskRegion, IndicesFollowFromTheBoxAlsoWhereItWrapsAround) {
  // A box that wraps in x, y and z (start negative in x and y, beyond the end in z): every local
  // point the box covers appears once, in order, with the indices the random-access getters
  // give, and the points with χ > 0 are exactly those the solid loop visits.
  grid::Grid g({{12, 10, 8}, {3, 2.5, 2}}, MPI_COMM_WORLD);
  penal::MaskStore store(g);
  auto& r = store.add_region("wrapping", {-3, -2, 6}, {7, 5, 4});
  std::size_t expected = 0;
  for (int z = g.z_begin(); z < g.z_begin() + g.z_count(); ++z)
    if (r.covers(0, 8, z)) expected += 7 * 5;
  ASSERT_EQ(r.size(), expected);
  expect_loop_matches_getters(g, r);
  // A solid where x < 0.3 (χ = 0.5): of the box's columns i = 9, 10, 11, 0, 1, 2, 3 (dx = 0.25)
  // only i = 0 and 1 are solid.
  r.draw([](double x, double, double) { return penal::SolidPoint{x < 0.3 ? 0.5 : 0.0, {x, 0.0, 0.0}, 1}; });
  std::size_t solid = 0, visited = 0;
  for (std::size_t k = 0; k < r.size(); ++k) solid += r.chi(k) > 0.0;
  r.for_each_solid_point([&](std::size_t k, std::size_t p, int i, int j, int kz) {
    ++visited;
    EXPECT_GT(r.chi(k), 0.0);
    EXPECT_TRUE(i == 0 || i == 1) << i;
    EXPECT_EQ(p, r.physical_index(k));
    EXPECT_EQ(r.grid_index(k), (std::array<int, 3>{i, j, kz}));
    EXPECT_EQ(r.us(0, k), i * g.spacing(grid::X));  // the drawer got the point's own coordinates
  });
  EXPECT_EQ(visited, solid);
  EXPECT_EQ(solid, expected / 7 * 2);
}

TEST(MaskRegion, ABallRegionKeepsExactlyThePointsItsBallCanReachAndIndexesThemLikeABox) {
  // A ball of radius 1 about a centre near a corner (the box wraps in x and y), spacing 0.25 in
  // x and y and 0.2 in z, placed like Insect::index_box: the region keeps every point within the
  // radius of any centre in the box's cell [ρ, ρ + 1), and no point farther than the radius
  // plus the cell's half diagonal from the cell's middle.
  grid::Grid g({{20, 16, 12}, {5, 4, 2.4}}, MPI_COMM_WORLD);
  const std::array<double, 3> h{g.spacing(grid::X), g.spacing(grid::Y), g.spacing(grid::Z)};
  const std::array<double, 3> c{0.1, 3.9, 1.3};
  const double radius = 1.0;
  std::array<int, 3> start{}, extent{};
  penal::RegionBall ball;
  for (int a = 0; a < 3; ++a) {
    start[a] = static_cast<int>(std::floor((c[a] - radius) / h[a]));
    extent[a] = static_cast<int>(std::ceil(2.0 * radius / h[a])) + 2;
    ball.radius[a] = ball.centre_lo[a] = radius / h[a];
  }
  penal::MaskStore cut_store(g), box_store(g);
  auto& r = cut_store.add_region("ball", start, extent, &ball);
  auto& box = box_store.add_region("box", start, extent);
  ASSERT_TRUE(r.cut_to_ball());
  ASSERT_FALSE(box.cut_to_ball());
  // Box-relative offset -> distance (in units of the radius) to the nearest centre of the cell
  // and to the cell's middle, both computed without the region's spans.
  const double half_diagonal = 0.5 * std::hypot(h[0], h[1], h[2]);
  std::size_t inside = 0;
  box.for_each_point([&](std::size_t, std::size_t, int i, int j, int kz) {
    const int ijk[3] = {i, j, kz};
    double near2 = 0.0, middle2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      const int n = g.n(grid::Axis(a));
      const int d = ((ijk[a] - start[a]) % n + n) % n;
      const double lo = (start[a] + ball.centre_lo[a]) * h[a], x = (start[a] + d) * h[a];
      const double nearest = std::clamp(x, lo, lo + h[a]);
      near2 += (x - nearest) * (x - nearest);
      middle2 += (x - lo - 0.5 * h[a]) * (x - lo - 0.5 * h[a]);
    }
    const bool covered = r.covers(i, j, kz);
    if (std::sqrt(near2) <= radius) {
      EXPECT_TRUE(covered) << i << " " << j << " " << kz;  // a point the ball reaches is kept
      ++inside;
    }
    if (covered) {
      EXPECT_LE(std::sqrt(middle2), radius + half_diagonal + 1e-12) << i << " " << j << " " << kz;
    }
    EXPECT_EQ(r.local_point(i, j, kz) >= 0, covered);
  });
  EXPECT_GE(r.size(), inside);
  // The ball keeps about half of the box (π/6 of the cube, a little more for the centre cell).
  unsigned long sizes[2] = {r.size(), box.size()};
  MPI_Allreduce(MPI_IN_PLACE, sizes, 2, MPI_UNSIGNED_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_GT(sizes[0], 0.45 * sizes[1]);
  EXPECT_LT(sizes[0], 0.75 * sizes[1]);
  // The loops give every kept point once, in order, with the indices the getters give.
  expect_loop_matches_getters(g, r);
  // Drawn whole and within a sub-box, the kept points get what the full box's points get.
  auto drawer = [](double x, double y, double z) {
    const double chi = x < 0.5 || x > 4.8 ? 0.25 + 0.1 * y + z : 0.0;
    return penal::SolidPoint{chi, {x, y, z}, 1};
  };
  auto same_as_box = [&] {
    std::size_t solid = 0, visited = 0;
    r.for_each_point([&](std::size_t k, std::size_t, int i, int j, int kz) {
      const long b = box.local_point(i, j, kz);
      ASSERT_GE(b, 0);
      EXPECT_EQ(r.chi(k), box.chi(static_cast<std::size_t>(b)));
      for (int c = 0; c < 3; ++c) EXPECT_EQ(r.us(c, k), box.us(c, static_cast<std::size_t>(b)));
      solid += r.chi(k) > 0.0;
    });
    r.for_each_solid_point([&](std::size_t k, std::size_t p, int, int, int) {
      ++visited;
      EXPECT_GT(r.chi(k), 0.0);
      EXPECT_EQ(p, r.physical_index(k));
    });
    EXPECT_EQ(visited, solid);
    return solid;
  };
  r.draw(drawer);
  box.draw(drawer);
  EXPECT_GT(same_as_box(), 0u);
  r.clear(), box.clear();
  const std::array<double, 3> lo{-0.3, 3.2, 0.9}, hi{0.4, 4.3, 1.7};  // wraps in y
  r.draw(drawer, false, lo, hi);
  box.draw(drawer, false, lo, hi);
  EXPECT_GT(same_as_box(), 0u);
  // Moved, the region keeps its cut (the same number of points overall) and its indices.
  r.move_to({start[0] + 7, start[1] - 5, start[2] + 3});
  unsigned long moved = r.size();
  MPI_Allreduce(MPI_IN_PLACE, &moved, 1, MPI_UNSIGNED_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(moved, sizes[0]);
  expect_loop_matches_getters(g, r);
}

TEST(PenaltyTerm, ASharedPointGivesHalfItsLoadToEachWing) {
  grid::Grid g({{8, 8, 8}, {1, 1, 1}}, MPI_COMM_WORLD);
  penal::MaskStore store(g);
  auto& r = store.add_region("insect", {0, 0, 0}, {8, 8, 8});
  // One point at (2, 2, 2) dx, drawn by wing 2 then tied by wing 3 (a mirrored partner).
  auto point = [&](int colour) {
    return [=, &g](double x, double y, double z) {
      const double d = g.spacing(grid::X);
      const bool here = std::abs(x - 2 * d) < 1e-12 && std::abs(y - 2 * d) < 1e-12 && std::abs(z - 2 * d) < 1e-12;
      return penal::SolidPoint{here ? 1.0 : 0.0, {0.0, 0.0, 0.0}, colour};
    };
  };
  r.draw(point(2), true);
  r.draw(point(3), true);
  penal::Penalization term(store, 1e-2, 0.99, {0, 0, 0}, false);
  term.set_part_centre(2, {0.0, 0.0, 0.0});
  term.set_part_centre(3, {0.25, 0.0, 0.0});
  auto u = fft::make_vector_field(g), n = fft::make_vector_field(g);
  for (std::size_t p = 0; p < 2 * u[1].capacity(); ++p) u[1].real()[p] = 1.0;  // u = (0, 1, 0)
  solver::PhysicalRhs rhs{u, n, 1.0, 0.0};
  term.add_physical(rhs);
  const double dv = g.cell_volume(), f = dv / 1e-2;  // χ u / C_η dV
  for (int w : {2, 3}) {
    EXPECT_NEAR(term.part(w).force[1], 0.5 * f, 1e-12 * f);
    EXPECT_NEAR(term.part(w).volume, 0.5 * dv, 1e-15);
  }
  // Moments about each wing's own centre: r × F with r = (0.25, 0.25, 0.25) and (0, 0.25, 0.25).
  EXPECT_NEAR(term.part(2).moment[2], 0.25 * 0.5 * f, 1e-12 * f);
  EXPECT_NEAR(term.part(3).moment[2], 0.0, 1e-12 * f);
  EXPECT_NEAR(term.total().force[1], f, 1e-12 * f);
}

TEST(MaskStore, ColoursComeInBlocksOfFivePerInsect) {
  static_assert(penal::colour_count(1) == 6 && penal::colour_count(4) == 21);
  static_assert(penal::body_colour(0) == 1 && penal::body_colour(3) == 16);
  static_assert(!penal::is_wing_colour(0) && !penal::is_wing_colour(1) && penal::is_wing_colour(2) &&
                penal::is_wing_colour(5) && !penal::is_wing_colour(6) && penal::is_wing_colour(8));
}

TEST(PenaltyTerm, UniformFlowInAKnownVolumeGivesVuOverCeta) {
  grid::Grid g({{16, 8, 8}, {4, 2, 2}}, MPI_COMM_WORLD);
  penal::MaskStore store(g);
  penal::add_inlet_layer(store, 4, {0, 0, 0});  // χ = 1 on 4 columns, u_s = 0
  const double c_eta = 1e-3;
  penal::Penalization term(store, c_eta, 0.99, {0, 0, 0}, false);
  auto u = fft::make_vector_field(g), n = fft::make_vector_field(g);
  const double uu[3] = {1.0, 2.0, -3.0};
  for (int c = 0; c < 3; ++c)
    for (std::size_t p = 0; p < 2 * u[c].capacity(); ++p) u[c].real()[p] = uu[c];
  solver::PhysicalRhs rhs{u, n, 0.5, 0.0};
  term.add_physical(rhs);
  const double volume = 4 * g.spacing(grid::X) * 2.0 * 2.0;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(term.part(0).force[c], volume * uu[c] / c_eta, 1e-9);
  EXPECT_NEAR(term.part(0).volume, volume, 1e-12);
  EXPECT_NEAR(term.part(0).residual, std::sqrt(14.0), 1e-12);
  EXPECT_EQ(term.total().force[0], 0.0);  // colour 0 is not a solid part
  EXPECT_DOUBLE_EQ(n[0].real()[g.physical_index(0, 0, 1)], -0.5 * uu[0] / c_eta);
  EXPECT_DOUBLE_EQ(n[0].real()[g.physical_index(0, 0, 5)], 0.0);
  EXPECT_DOUBLE_EQ(term.dt_limit(), 0.99 * c_eta);
}

TEST(PenaltyTerm, MaskedIntegralsAndHistoryRoundTrip) {
  // Half-solid columns (χ = 0.5 everywhere in the layer): the hidden energy is ½(2χ − χ²)u²V.
  grid::Grid g({{16, 8, 8}, {4, 2, 2}}, MPI_COMM_WORLD);
  penal::MaskStore store(g);
  auto& layer = store.add_region("layer", {0, 0, 0}, {4, 8, 8});
  double chi = 0.5;
  auto draw = [&] {
    layer.clear();
    layer.draw([&](double, double, double) { return penal::SolidPoint{chi, {0.5, 0, 0}, 1}; });
  };
  draw();
  penal::Penalization term(store, 0.1, 0.99, {0, 0, 0}, true);
  auto u = fft::make_vector_field(g), n = fft::make_vector_field(g), omega = fft::make_vector_field(g);
  for (int c = 0; c < 3; ++c)
    for (std::size_t p = 0; p < 2 * u[c].capacity(); ++p) u[c].real()[p] = c + 1.0, omega[c].real()[p] = 2.0;
  term.observe_vorticity(u, omega, 0.0);
  solver::PhysicalRhs rhs{u, n, 1.0, 0.0};
  term.add_physical(rhs);
  const double volume = 4 * g.spacing(grid::X) * 2.0 * 2.0, w = 2 * 0.5 - 0.25;
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(term.masked().u2[c], 0.5 * w * (c + 1.0) * (c + 1.0) * volume, 1e-12);
    EXPECT_NEAR(term.masked().omega2[c], w * 4.0 * volume, 1e-12);
  }
  // u_s = (0.5, 0, 0): power_x = Σ u_s (−χ/C_η)(u − u_s) dV = 0.5 · (−5)(0.5) V.
  EXPECT_NEAR(term.masked().penal_power[0], -0.5 * 5.0 * 0.5 * volume, 1e-12);
  EXPECT_NEAR(term.masked().penal_power[1], 0.0, 1e-14);
  // A copy restored from the history continues the backward differences identically.
  penal::Penalization copy(store, 0.1, 0.99, {0, 0, 0}, true);
  copy.restore_state(term.save_state());
  chi = 0.75;  // the solid grows
  draw();
  solver::PhysicalRhs later{u, n, 1.0, 0.5};
  term.add_physical(later);
  copy.add_physical(later);
  EXPECT_NEAR(term.part(1).force_unst[0], (0.75 - 0.5) * 0.5 * volume / 0.5, 1e-12);
  EXPECT_EQ(copy.part(1).force_unst[0], term.part(1).force_unst[0]);
  // The same time again (a restart) keeps the corrections.
  copy.add_physical(later);
  EXPECT_EQ(copy.part(1).force_unst[0], term.part(1).force_unst[0]);
  EXPECT_THROW(copy.restore_state({1.0, 2.0}), std::invalid_argument);
}

TEST(PenaltyTerm, MomentLeverIsPeriodized) {
  // A sphere centred on the x = 0 boundary, moments about its own centre: a uniform flow gives
  // a symmetric force distribution, hence no moment, only if the lever wraps with the sphere.
  grid::Grid g({{32, 32, 32}, {4, 4, 4}}, MPI_COMM_WORLD);
  penal::MaskStore store(g);
  const std::array<double, 3> c{0.0, 2.0, 2.0};
  penal::add_sphere(store, c, 1.0, 1.5 * g.spacing(grid::X));
  penal::Penalization term(store, 1e-2, 0.99, c, false);
  auto u = fft::make_vector_field(g), n = fft::make_vector_field(g);
  for (std::size_t p = 0; p < 2 * u[1].capacity(); ++p) u[1].real()[p] = 1.0;
  solver::PhysicalRhs rhs{u, n, 1.0, 0.0};
  term.add_physical(rhs);
  const auto& l = term.part(1);
  EXPECT_GT(l.force[1], 1.0);
  for (int a = 0; a < 3; ++a) EXPECT_LT(std::abs(l.moment[a]), 1e-10 * l.force[1]) << a;
  // Moments about a point shifted by (1, 0, 0): M_z = Δx F_y … with the sign of r × F.
  penal::Penalization shifted(store, 1e-2, 0.99, {c[0] - 1.0, c[1], c[2]}, false);
  shifted.add_physical(rhs);
  EXPECT_NEAR(shifted.part(1).moment[2], 1.0 * shifted.part(1).force[1], 1e-9 * l.force[1]);
}

TEST(VorticitySponge, EverywhereItRelaxesTheVelocityItself) {
  // With χ_sp = 1 everywhere, ∇ × S = −ω/C_sp gives S = −u/C_sp for a zero-mean solenoidal u.
  grid::Grid g({{16, 16, 16}, {tau, tau, tau}}, MPI_COMM_WORLD);
  fft::Transform t(g);
  const double c_sp = 0.25;
  sponge::VorticitySponge sp(g, t, nullptr, sponge::SpongeType::xmin_xmax, 8, c_sp);
  EXPECT_EQ(sp.points(), static_cast<std::size_t>(16 * 16 * g.z_count()));
  auto u = fft::make_vector_field(g), w = fft::make_vector_field(g), n = fft::make_vector_field(g);
  solver::taylor_green_3d(g, u);
  t.forward(u);
  ops::curl(g, u, w);
  t.backward(w);
  sp.observe_vorticity(u, w, 0.0);
  sp.add_spectral(u, n, 0.0);
  t.backward(n);
  t.backward(u);
  for (int c = 0; c < 3; ++c)
    for (std::size_t p = 0; p < static_cast<std::size_t>(g.z_count()) * 16 * g.padded_nx(); p += 7) {
      if (p % g.padded_nx() >= 16) continue;
      ASSERT_NEAR(n[c].real()[p], -u[c].real()[p] / c_sp, 1e-12);
    }
}

TEST(VorticitySponge, BandSumsEqualTheFullTransformOfTheLayerWhereTheRuleKeeps) {
  // The reference is the sponge as FLUSI computes it: w = −χ_sp ω/C_sp on the whole grid, one
  // full forward transform, Ŝ = i k × ŵ/|k|². Layers at both ends, the inlet's solid exempt.
  // Also nz = 10: an odd number of planes per rank on 2 ranks.
  for (int nz : {12, 10}) {
    grid::Grid g({{24, 16, nz}, {tau, 2.0, 3.0}}, MPI_COMM_WORLD);
    const auto box = ops::dealias_box(g);
    fft::Transform t(g, fft::Planner::estimate, "", box);
    penal::MaskStore store(g);
    penal::add_inlet_layer(store, 2, {0, 0, 0});
    const int thickness = 5;
    const double c_sp = 0.3;
    sponge::VorticitySponge sp(g, t, &store, sponge::SpongeType::xmin_xmax, thickness, c_sp);
    EXPECT_EQ(sp.points(), static_cast<std::size_t>((2 * thickness - 2) * 16 * g.z_count()));
    auto u = fft::make_vector_field(g), w = fft::make_vector_field(g), n = fft::make_vector_field(g),
         ref = fft::make_vector_field(g);
    for (int c = 0; c < 3; ++c)
      test_fields::fill(g, w[c], [c](double x, double y, double z) {
        return std::sin(x + c) * std::cos(2 * y - z) + 0.3 * std::cos(3 * x * (c + 1) + z);
      });
    for (int c = 0; c < 3; ++c) ref[c].copy_from(w[c]);
    // The same sponge fed plane by plane (as the solver's backward transform shows them)
    // must give the same N̂ bit for bit; a partial set of planes is refused.
    sponge::VorticitySponge by_planes(g, t, &store, sponge::SpongeType::xmin_xmax, thickness, c_sp);
    auto n_planes = fft::make_vector_field(g);
    const std::size_t plane = static_cast<std::size_t>(16) * g.padded_nx();
    for (int c = 0; c < 3; ++c)
      for (int zl = 0; zl < g.z_count(); ++zl) by_planes.observe_vorticity_plane(c, zl, w[c].real() + zl * plane);
    by_planes.observe_vorticity(u, w, 0.0);
    by_planes.add_spectral(u, n_planes, 0.0);
    by_planes.observe_vorticity_plane(1, 0, w[1].real());
    EXPECT_THROW(by_planes.observe_vorticity(u, w, 0.0), std::logic_error);
    sp.observe_vorticity(u, w, 0.0);
    sp.add_spectral(u, n, 0.0);
    for (int c = 0; c < 3; ++c)
      for (std::size_t j = 0; j < g.spectral_size(); ++j)
        ASSERT_EQ(n[c].spectral()[j], n_planes[c].spectral()[j]) << "component " << c << ", mode " << j;
    for (int c = 0; c < 3; ++c)
      for (int zl = 0; zl < g.z_count(); ++zl)
        for (int y = 0; y < 16; ++y)
          for (int x = 0; x < 24; ++x) {
            const bool layer = (x >= 24 - thickness || x < thickness) && store.chi_at(x, y, g.z_begin() + zl) < 1e-12;
            double& v = ref[c].real()[g.physical_index(zl, y, x)];
            v = layer ? -v / c_sp : 0.0;
          }
    t.forward(ref);
    const ops::DealiasMask mask(g);
    double worst = 0.0, largest = 0.0;
    const fft::Complex I{0.0, 1.0};
    for (int a = 0; a < g.s0_count(); ++a)
      for (int b = 0; b < g.s1_count(); ++b) {
        const auto r = ops::spectral_row(g, a, b);
        if (std::abs(r.my) > box->my_max || std::abs(r.mz) > box->mz_max) continue;
        for (int i = 0; i < box->kx_count; ++i) {
          const std::size_t j = r.offset + i;
          const double kk = g.k2(2)[i] + r.ky2 + r.kz2;
          // Only the modes the 2/3 rule keeps are computed (the update discards the others).
          if (kk == 0.0 || !ops::DealiasMask::keeps(mask.q(0, a) + mask.q(1, b) + mask.q(2, i))) continue;
          const fft::Complex px = ref[0].spectral()[j] / kk, py = ref[1].spectral()[j] / kk, pz = ref[2].spectral()[j] / kk;
          const fft::Complex s[3] = {I * (r.ky * pz - r.kz * py), I * (r.kz * px - g.k(2)[i] * pz),
                                     I * (g.k(2)[i] * py - r.ky * px)};
          for (int c = 0; c < 3; ++c) {
            worst = std::max(worst, std::abs(n[c].spectral()[j] - s[c]));
            largest = std::max(largest, std::abs(s[c]));
          }
        }
      }
    MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, &largest, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    EXPECT_GT(largest, 1e-3);
    EXPECT_LT(worst, 1e-14 * largest) << "nz = " << nz << ": " << worst;  // the same sums in another order: round-off
  }
}

TEST(MeanFlow, FixedPinsTheMeanModeAndDynamicFollowsTheForce) {
  grid::Grid g({{8, 8, 8}, {tau, tau, tau}}, MPI_COMM_WORLD);
  penal::MaskStore store(g);
  penal::add_inlet_layer(store, 2, {0, 0, 0});
  penal::Penalization pen(store, 1e-2, 0.99, {0, 0, 0}, false);
  auto u = fft::make_vector_field(g), n = fft::make_vector_field(g);
  for (std::size_t p = 0; p < 2 * u[0].capacity(); ++p) u[0].real()[p] = 1.0;
  solver::PhysicalRhs rhs{u, n, 1.0, 0.0};
  pen.add_physical(rhs);
  using M = penal::MeanFlowMode;
  penal::MeanFlow mean(g, {M::dynamic, M::fixed, M::free}, {0.0, 1.5, 7.0}, 4.0, &pen);
  auto uhat = fft::make_vector_field(g), nhat = fft::make_vector_field(g);
  for (auto& f : nhat) f.spectral()[0] = 9.0;
  mean.add_spectral(uhat, nhat, 0.0);
  mean.after_step(uhat, 0.0);
  if (g.s0_begin() == 0) {
    EXPECT_NEAR(nhat[0].spectral()[0].real(), -pen.total_force_all_colours()[0] / 4.0, 1e-12);
    EXPECT_EQ(nhat[1].spectral()[0].real(), 9.0);
    EXPECT_EQ(uhat[1].spectral()[0].real(), 1.5);
    EXPECT_EQ(uhat[2].spectral()[0].real(), 0.0);  // free: untouched
  }
  EXPECT_THROW(penal::MeanFlow(g, {M::dynamic, M::free, M::free}, {}, 1.0, nullptr), std::invalid_argument);
}

TEST(Pressure, OfTheTaylorGreenVortexIsExact) {
  // 2-D TG (y–z): p = (cos 2y + cos 2z)/4 up to a constant (REFERENCES.md §A1.1).
  grid::Grid g({{8, 16, 16}, {tau, tau, tau}}, MPI_COMM_WORLD);
  fft::Transform t(g);
  solver::NavierStokes ns(g, t, {0.1, true});
  auto u = fft::make_vector_field(g);
  solver::taylor_green_2d(g, 0.1, 0.0, u);
  ns.set_velocity(std::move(u));
  fft::Field p(g);
  ns.pressure(p);
  const double mean_p = -0.25;  // Π has zero mean; p = Π − |u|²/2 and ⟨|u|²⟩/2 = E = 1/4
  EXPECT_LT(test_fields::max_error(g, p, [&](double, double y, double z) {
              return 0.25 * (std::cos(2 * y) + std::cos(2 * z)) + mean_p;
            }), 1e-13);
}

TEST(Pressure, KeepsTheXModesOfFlusisPrunedTransforms) {
  // The shear flow u = (0, 0, sin ax) has N = u × ω = ∇(sin²(ax)/2), so Π = sin²(ax)/2 − 1/4
  // (modes kx = 0 and 2a) and p = Π − |u|²/2 = −1/4. FLUSI's transforms, pruned along x when
  // it dealiases, hold the x modes up to ⌈3·32/4⌉/2 = 12 for nx = 32: a = 5 keeps its Π
  // (kx = 10), a = 7 loses it (kx = 14), so p = −sin²(7x)/2 there. Without the 2/3 rule
  // FLUSI prunes nothing. Both a are inside the 2/3 rule (|kx| < 10).
  grid::Grid g({{32, 8, 8}, {tau, tau, tau}}, MPI_COMM_WORLD);
  fft::Transform t(g);
  const auto error = [&](int a, bool dealias, const std::function<double(double)>& expected) {
    solver::NavierStokes ns(g, t, {0.1, dealias});
    auto u = fft::make_vector_field(g);
    test_fields::fill(g, u[2], [&](double x, double, double) { return std::sin(a * x); });
    ns.set_velocity(std::move(u));
    fft::Field p(g);
    ns.pressure(p);
    return test_fields::max_error(g, p, [&](double x, double, double) { return expected(x); });
  };
  const auto constant = [](double) { return -0.25; };
  EXPECT_LT(error(5, true, constant), 1e-13);
  EXPECT_LT(error(7, true, [](double x) { return -0.5 * std::sin(7 * x) * std::sin(7 * x); }), 1e-13);
  EXPECT_LT(error(7, false, constant), 1e-13);
}

namespace {
// f = G sin(y) e_x (Kolmogorov forcing): the steady state is u_x = G sin(y) / ν.
class Kolmogorov : public solver::Term {
 public:
  explicit Kolmogorov(const grid::Grid& g) : g_(g) {}
  std::string name() const override { return "Kolmogorov forcing"; }
  void add_physical(solver::PhysicalRhs& rhs) override {
    for (int z = 0; z < g_.z_count(); ++z)
      for (int y = 0; y < g_.n(grid::Y); ++y)
        for (int x = 0; x < g_.n(grid::X); ++x)
          rhs.n[0].real()[g_.physical_index(z, y, x)] += rhs.scale * std::sin(y * g_.spacing(grid::Y));
  }

 private:
  const grid::Grid& g_;
};

double steady_error(const std::string& scheme) {
  grid::Grid g({{4, 16, 4}, {tau, tau, tau}}, MPI_COMM_WORLD);
  fft::Transform t(g);
  const double nu = 1.0;
  solver::NavierStokes ns(g, t, {nu, true, scheme});
  ns.add_term(std::make_unique<Kolmogorov>(g));
  ns.set_velocity(fft::make_vector_field(g));
  for (int k = 0; k < 400; ++k) ns.step(time::DtRule::fixed(0.1));  // ν|k|² dt = 0.1
  auto u = fft::make_vector_field(g);
  ns.velocity_now(u);
  return test_fields::max_error(g, u[0], [&](double, double y, double) { return std::sin(y) / nu; });
}
}  // namespace

TEST(TimeSchemes, ExponentialAb2HasExactSteadyStatesTheIntegratingFactorDoesNot) {
  EXPECT_LT(steady_error("AB2_ETD"), 1e-12);
  EXPECT_GT(steady_error("AB2"), 1e-3);  // O(ν|k|² dt) bias
}

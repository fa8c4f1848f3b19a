// Mask regions that overlap (issue 29, item 5): FLUSI draws every object into one mask with the
// max rule, so the store may hold regions whose boxes meet. (a) Where boxes overlap but the
// objects' χ > 0 points do not, every object gives what it gives drawn alone, bit for bit: mask,
// u_s and its loads. (b) Where χ > 0 points meet, the larger χ decides, with its u_s and colour,
// FLUSI's drawing order breaking a tie.
#include <gtest/gtest.h>
#include <mpi.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "penalization/mask_store.hpp"
#include "penalization/penalty_term.hpp"
#include "penalization/shapes.hpp"
#include "penalization/smooth_step.hpp"

using namespace wingbeat;

namespace {

using Vec = std::array<double, 3>;

/// A smoothed ball: radius R, smoothing h, moving at us, of one colour; periodic.
struct Ball {
  Vec centre;
  double radius, h;
  Vec us;
  int colour;
  penal::SolidPoint at(const grid::Grid& g, double x, double y, double z) const {
    const double dx = penal::periodic_offset(x, centre[0], g.length(grid::X)),
                 dy = penal::periodic_offset(y, centre[1], g.length(grid::Y)),
                 dz = penal::periodic_offset(z, centre[2], g.length(grid::Z));
    return {penal::smooth_step(std::sqrt(dx * dx + dy * dy + dz * dz), radius, h), us, colour};
  }
};

/// Draws the ball into a region of its own: the box of its reach plus one cell each side.
penal::MaskRegion& add_ball(penal::MaskStore& store, const std::string& name, const Ball& b) {
  const grid::Grid& g = store.grid();
  std::array<int, 3> start{}, extent{};
  for (int a = 0; a < 3; ++a) {
    const double d = g.spacing(grid::Axis(a)), reach = b.radius + b.h;
    start[a] = static_cast<int>(std::floor((b.centre[a] - reach) / d)) - 1;
    extent[a] = static_cast<int>(std::ceil((b.centre[a] + reach) / d)) + 2 - start[a];
  }
  auto& r = store.add_region(name, start, extent);
  r.draw([&](double x, double y, double z) { return b.at(g, x, y, z); });
  return r;
}

/// A velocity field that differs at every point, so that every load depends on every point.
void fill_velocity(const grid::Grid& g, fft::VectorField& u) {
  for (int zl = 0; zl < g.z_count(); ++zl)
    for (int j = 0; j < g.n(grid::Y); ++j)
      for (int i = 0; i < g.n(grid::X); ++i) {
        const double x = i * g.spacing(grid::X), y = j * g.spacing(grid::Y), z = (g.z_begin() + zl) * g.spacing(grid::Z);
        const std::size_t p = g.physical_index(zl, j, i);
        u[0].real()[p] = 1.0 + 0.3 * std::sin(x + 2 * y) * std::cos(z);
        u[1].real()[p] = 0.2 * std::cos(3 * x - y + z);
        u[2].real()[p] = -0.1 + 0.4 * std::sin(x * y + z);
      }
}

/// The penalization's loads of `store` for the field above, and its right-hand side.
struct Evaluated {
  std::vector<penal::PartLoads> parts;
  fft::VectorField n;
};
Evaluated evaluate(const grid::Grid& g, const penal::MaskStore& store, int colours) {
  penal::Penalization term(store, 1e-2, 0.99, {1.0, 1.0, 1.0}, false, colours);
  auto u = fft::make_vector_field(g);
  Evaluated e{{}, fft::make_vector_field(g)};
  for (auto& c : e.n) c.fill_zero();
  fill_velocity(g, u);
  solver::PhysicalRhs rhs{u, e.n, 1.0, 0.0};
  term.add_physical(rhs);
  for (int c = 0; c < colours; ++c) e.parts.push_back(term.part(c));
  return e;
}

void expect_same_loads(const penal::PartLoads& a, const penal::PartLoads& b, const std::string& what) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(a.force[c], b.force[c]) << what << " force " << c;
    EXPECT_EQ(a.moment[c], b.moment[c]) << what << " moment " << c;
    EXPECT_EQ(a.chi_us[c], b.chi_us[c]) << what << " chi u_s " << c;
  }
  EXPECT_EQ(a.volume, b.volume) << what;
  EXPECT_EQ(a.penal_power, b.penal_power) << what;
  EXPECT_EQ(a.residual, b.residual) << what;
}

long global_sum(long v) {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  return v;
}

}  // namespace

TEST(MaskOverlap, BoxesThatOverlapWhileTheSolidsDoNotGiveEachObjectAsDrawnAlone) {
  // 32 x 16 x 16 in 4 x 2 x 2 (dx = 0.125). The inlet's 4 columns (x <= 0.375); a ball whose
  // box starts at column 2 but whose χ > 0 starts at column 4; a second ball whose box overlaps
  // the first's while the two smoothing layers stay apart (centres 1.1 apart, reaches 0.525).
  grid::Grid g({{32, 16, 16}, {4, 2, 2}}, MPI_COMM_WORLD);
  const Ball a{{1.0, 1.0, 1.0}, 0.4, 0.125, {0.5, -0.25, 0.125}, 1};
  const Ball b{{2.1, 1.0, 1.0}, 0.4, 0.125, {-0.5, 0.75, 0.0}, 6};
  const Vec inflow{1.246, 0.1, -0.2};
  penal::MaskStore together(g), inlet_alone(g), a_alone(g), b_alone(g);
  penal::add_inlet_layer(together, 4, inflow);
  add_ball(together, "a", a);
  add_ball(together, "b", b);
  penal::add_inlet_layer(inlet_alone, 4, inflow);
  add_ball(a_alone, "a", a);
  add_ball(b_alone, "b", b);
  // The boxes do overlap (the test is about shared points that no object fills).
  long shared = 0;
  for (const auto& r : together.regions()) shared += static_cast<long>(r.shared_points());
  EXPECT_GT(global_sum(shared), 0);

  // Mask and u_s: each point is what the one object that reaches it draws alone.
  fft::Field chi(g), chi_i(g), chi_a(g), chi_b(g);
  together.fill_mask(chi), inlet_alone.fill_mask(chi_i), a_alone.fill_mask(chi_a), b_alone.fill_mask(chi_b);
  auto us = fft::make_vector_field(g), us_i = fft::make_vector_field(g), us_a = fft::make_vector_field(g),
       us_b = fft::make_vector_field(g);
  together.fill_solid_velocity(us), inlet_alone.fill_solid_velocity(us_i), a_alone.fill_solid_velocity(us_a),
      b_alone.fill_solid_velocity(us_b);
  long solid[3] = {0, 0, 0};
  for (int zl = 0; zl < g.z_count(); ++zl)
    for (int j = 0; j < g.n(grid::Y); ++j)
      for (int i = 0; i < g.n(grid::X); ++i) {
        const std::size_t p = g.physical_index(zl, j, i);
        const double ci = chi_i.real()[p], ca = chi_a.real()[p], cb = chi_b.real()[p];
        ASSERT_LE((ci > 0) + (ca > 0) + (cb > 0), 1) << "the objects were meant not to meet";
        const auto& alone = ci > 0 ? us_i : ca > 0 ? us_a : us_b;
        EXPECT_EQ(chi.real()[p], ci + ca + cb) << i << " " << j << " " << g.z_begin() + zl;
        for (int c = 0; c < 3; ++c) EXPECT_EQ(us[c].real()[p], alone[c].real()[p]);
        EXPECT_EQ(together.chi_at(i, j, g.z_begin() + zl), ci + ca + cb);
        solid[0] += ci > 0, solid[1] += ca > 0, solid[2] += cb > 0;
      }
  for (long& s : solid) EXPECT_GT(global_sum(s), 0);

  // Loads per object (colour 0 the inlet, 1 ball a, 6 ball b) and the right-hand side.
  const int colours = penal::colour_count(2);
  const Evaluated all = evaluate(g, together, colours), ei = evaluate(g, inlet_alone, colours),
                  ea = evaluate(g, a_alone, colours), eb = evaluate(g, b_alone, colours);
  expect_same_loads(all.parts[0], ei.parts[0], "inlet");
  expect_same_loads(all.parts[1], ea.parts[1], "ball a");
  expect_same_loads(all.parts[6], eb.parts[6], "ball b");
  EXPECT_GT(std::abs(all.parts[1].force[0]), 0.0);
  for (int c = 0; c < 3; ++c)
    for (std::size_t p = 0; p < 2 * all.n[c].capacity(); ++p)
      ASSERT_EQ(all.n[c].real()[p], ei.n[c].real()[p] + ea.n[c].real()[p] + eb.n[c].real()[p]);
}

TEST(MaskOverlap, WhereSolidsMeetTheLargerChiDecidesAndFlusisDrawingOrderBreaksATie) {
  // Two balls whose smoothing layers and cores meet (centres 0.5 apart, radii 0.4, h 0.125, all
  // exact in binary: the mid-plane x = 0.75 holds equal χ, 1 on the axis), and an inlet layer
  // the first ball reaches into (χ = 1 in the layer's columns 2 and 3, x = 0.25 and 0.375).
  grid::Grid g({{32, 16, 16}, {4, 2, 2}}, MPI_COMM_WORLD);
  const double d = g.spacing(grid::X);
  const Ball a{{0.5, 1.0, 1.0}, 0.4, 0.125, {0.5, -0.25, 0.125}, 1};
  const Ball b{{1.0, 1.0, 1.0}, 0.4, 0.125, {-0.5, 0.75, 0.0}, 6};
  const Vec inflow{1.246, 0.1, -0.2};
  penal::MaskStore store(g);
  penal::add_inlet_layer(store, 4, inflow);  // placed first, but drawn after the objects (FLUSI)
  add_ball(store, "a", a);
  add_ball(store, "b", b);
  const int colours = penal::colour_count(2);
  const Evaluated e = evaluate(g, store, colours);
  fft::Field chi(g);
  store.fill_mask(chi);
  auto us = fft::make_vector_field(g), u = fft::make_vector_field(g);
  store.fill_solid_velocity(us);
  fill_velocity(g, u);

  // Every point against the rule written out: the largest χ, the later of FLUSI's order on a
  // tie (inlet over objects, b over a); its u_s, and its colour takes the load.
  const double inv = 1.0 / 1e-2, dv = g.cell_volume();
  std::vector<double> expected(static_cast<std::size_t>(3 * colours), 0.0), volume(static_cast<std::size_t>(colours), 0.0);
  long met[4] = {0, 0, 0, 0};  // points where a and b meet: a wins, b wins, tie (b); a in the layer
  for (int zl = 0; zl < g.z_count(); ++zl)
    for (int j = 0; j < g.n(grid::Y); ++j)
      for (int i = 0; i < g.n(grid::X); ++i) {
        const int kz = g.z_begin() + zl;
        const double x = i * d, y = j * g.spacing(grid::Y), z = kz * g.spacing(grid::Z);
        const penal::SolidPoint pa = a.at(g, x, y, z), pb = b.at(g, x, y, z);
        penal::SolidPoint w{0.0, {0, 0, 0}, 0};
        if (pa.chi > w.chi) w = pa;
        if (pb.chi > 0.0 && pb.chi >= w.chi) w = pb;
        if (i < 4) w = {1.0, inflow, 0};  // the inlet's χ = 1 wins every tie
        if (pa.chi > 0 && pb.chi > 0) ++met[pa.chi > pb.chi ? 0 : pb.chi > pa.chi ? 1 : 2];
        if (pa.chi > 0 && i < 4) ++met[3];
        const std::size_t p = g.physical_index(zl, j, i);
        ASSERT_EQ(chi.real()[p], w.chi) << i << " " << j << " " << kz;
        ASSERT_EQ(store.chi_at(i, j, kz), w.chi);
        for (int c = 0; c < 3; ++c) {
          ASSERT_EQ(us[c].real()[p], w.chi > 0 ? w.us[c] : 0.0) << i << " " << j << " " << kz;
          const double f = w.chi * inv * (u[c].real()[p] - w.us[c]);
          ASSERT_EQ(e.n[c].real()[p], w.chi > 0 ? -f : 0.0);  // penalized once, by the winner
          expected[static_cast<std::size_t>(3 * w.colour + c)] += f * dv;
        }
        volume[static_cast<std::size_t>(w.colour)] += w.chi * dv;
      }
  for (long& m : met) m = global_sum(m);
  EXPECT_GT(met[0], 0);
  EXPECT_GT(met[1], 0);
  EXPECT_GT(met[2], 0);  // the mid-plane between equal balls: equal χ
  EXPECT_GT(met[3], 0);
  MPI_Allreduce(MPI_IN_PLACE, expected.data(), static_cast<int>(expected.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, volume.data(), colours, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  for (int col : {0, 1, 6}) {
    for (int c = 0; c < 3; ++c) {
      const double want = expected[static_cast<std::size_t>(3 * col + c)];
      EXPECT_NEAR(e.parts[static_cast<std::size_t>(col)].force[c], want, 1e-12 * (1.0 + std::abs(want))) << col;
    }
    EXPECT_NEAR(e.parts[static_cast<std::size_t>(col)].volume, volume[static_cast<std::size_t>(col)], 1e-14) << col;
  }

  // Point values where both balls are > 0, written out: on the axis at x = 0.75 both χ are 1
  // (the later ball b takes the point); at x = 0.625, a's 1 beats b's 0.65.
  const int jm = 8, km = 8;
  if (km >= g.z_begin() && km < g.z_begin() + g.z_count()) {
    const std::size_t p6 = g.physical_index(km - g.z_begin(), jm, 6), p5 = g.physical_index(km - g.z_begin(), jm, 5);
    const double ca6 = a.at(g, 6 * d, 1.0, 1.0).chi, cb6 = b.at(g, 6 * d, 1.0, 1.0).chi;
    ASSERT_GT(ca6, 0.0);
    ASSERT_EQ(ca6, cb6);
    EXPECT_EQ(chi.real()[p6], cb6);
    EXPECT_EQ(us[1].real()[p6], b.us[1]);
    const double ca5 = a.at(g, 5 * d, 1.0, 1.0).chi, cb5 = b.at(g, 5 * d, 1.0, 1.0).chi;
    ASSERT_GT(cb5, 0.0);
    ASSERT_GT(ca5, cb5);
    EXPECT_EQ(chi.real()[p5], ca5);
    EXPECT_EQ(us[1].real()[p5], a.us[1]);
  }
}

TEST(MaskOverlap, ARegionThatMovesListsItsSharedPointsAnew) {
  // Boxes of 6^3 on 16^3: apart, then b moved onto a (2 x 4 x 4 = 32 shared points), then one that
  // wraps around the box onto a (1 x 4 x 4), then b moved away again.
  grid::Grid g({{16, 16, 16}, {1, 1, 1}}, MPI_COMM_WORLD);
  penal::MaskStore store(g);
  auto& a = store.add_region("insect1", {0, 0, 0}, {6, 6, 6});
  auto& b = store.add_region("insect2", {8, 0, 0}, {6, 6, 6});
  EXPECT_EQ(global_sum(static_cast<long>(a.shared_points())), 0);
  b.move_to({4, 2, 2});
  EXPECT_EQ(global_sum(static_cast<long>(a.shared_points())), 32);
  EXPECT_EQ(global_sum(static_cast<long>(b.shared_points())), 32);
  auto& c = store.add_region("insect3", {13, 0, 0}, {4, 4, 4});
  EXPECT_EQ(global_sum(static_cast<long>(c.shared_points())), 16);
  EXPECT_EQ(global_sum(static_cast<long>(a.shared_points())), 48);
  b.move_to({8, 8, 8});
  EXPECT_EQ(global_sum(static_cast<long>(b.shared_points())), 0);
  EXPECT_EQ(global_sum(static_cast<long>(a.shared_points())), 16);
  EXPECT_EQ(&store.regions().front(), &a);  // references stay valid as regions are added
  // A point both hold goes to the larger χ, whichever region moved last.
  a.draw([](double, double, double) { return penal::SolidPoint{0.75, {1, 0, 0}, 1}; });
  c.draw([](double, double, double) { return penal::SolidPoint{0.5, {2, 0, 0}, 6}; });
  if (g.z_begin() == 0) {
    const long ka = a.local_point(0, 0, 0), kc = c.local_point(0, 0, 0);
    ASSERT_GE(ka, 0);
    ASSERT_GE(kc, 0);
    EXPECT_TRUE(a.wins(static_cast<std::size_t>(ka)));
    EXPECT_FALSE(c.wins(static_cast<std::size_t>(kc)));
    EXPECT_EQ(store.chi_at(0, 0, 0), 0.75);
  }
}

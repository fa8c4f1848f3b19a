#include <gtest/gtest.h>

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "grid/grid.hpp"
#include "insect/bee_units.hpp"
#include "insect/body_shapes.hpp"
#include "insect/bumblebee.hpp"
#include "insect/insect.hpp"
#include "insect/kinematics.hpp"
#include "penalization/mask_store.hpp"
#include "penalization/smooth_step.hpp"

using namespace wingbeat::insect;
constexpr double deg = std::numbers::pi / 180.0;

namespace {
// The bumblebee's kinematics (MODEL.md §2): phi = 24 + 57.5 cos, alpha = 15 + odd sines, theta const.
FourierKinematics bumblebee_kinematics() {
  FourierKinematics k;
  k.phi = {48.0, {57.5}, {0.0}};
  k.alpha = {30.0, std::vector<double>(20, 0.0),
             {67.8694337123, 0, 17.4794137404, 0, 5.9638033606, 0, 1.4956796494, 0, 0.0268947169, 0,
              -0.1670080326, 0, -0.0355547689, 0, 0.0368365656, 0, 0.0196780663, 0, -0.0091297885, 0}};
  k.theta = {-12.5540784374, {}, {}};
  return k;
}

// The bee of app/cases/bumblebee_tethered_coarse.ini (yaw 180°, pitch −24.5°, stroke plane
// −37.5°, its hinges), wings 4 dx thick, smoothed over dx.
InsectParameters coarse_case_bee(double dx) {
  InsectParameters p;
  p.centre = {2.0, 2.0, 2.0};
  p.attitude = wingbeat::rigidbody::YawPitchRoll{180.0 * deg, -24.5 * deg, 0.0};
  p.eta = -37.5 * deg;
  p.pivot_left = {0.3, 0.23, 0.23}, p.pivot_right = {0.3, -0.23, 0.23};
  p.wing_thickness = 4.0 * dx, p.smooth = dx;
  p.left = p.right = fourier_motion(bumblebee_kinematics());
  return p;
}
}  // namespace

TEST(Kinematics, FourierSeriesUsesHalfA0AndDifferentiatesExactly) {
  const FourierSeries s{2.0, {0.5, -0.25}, {1.0}};
  EXPECT_DOUBLE_EQ(s.value(0.0), 1.0 + 0.5 - 0.25);
  const double h = 1e-6, t = 0.3;
  EXPECT_NEAR(s.derivative(t), (s.value(t + h) - s.value(t - h)) / (2 * h), 1e-7);
  const auto a = bumblebee_kinematics().at(0.25);
  EXPECT_NEAR(a.alpha / deg, 70.008, 1e-3);
  EXPECT_NEAR(a.phi / deg, 24.0, 1e-12);
  EXPECT_NEAR(a.theta / deg, -6.2770392187, 1e-9);
}

TEST(Kinematics, WingAngularVelocityAtTheStartOfTheDownstroke) {
  const auto a = bumblebee_kinematics().at(0.0);  // FLUSI kinematics.t: (0, ±17.4640, 0)
  const Vec3 l = wing_angular_velocity(Side::left, a), r = wing_angular_velocity(Side::right, a);
  EXPECT_NEAR(l[1], 17.4640249, 1e-6);
  EXPECT_NEAR(r[1], -17.4640249, 1e-6);
  EXPECT_NEAR(l[0], 0.0, 1e-12);
  EXPECT_NEAR(r[2], 0.0, 1e-12);
}

TEST(Frames, LeftWingTipFollowsMODELsTestVectors) {
  // Bumblebee setup of MODEL.md §0.2: yaw 180, pitch −24.5, roll 0, η = −37.5, left hinge
  // (0.3, 0.23, 0.23), body centre (3, 2, 2), wing point x_w = (0, 1, 0).
  const FourierKinematics k = bumblebee_kinematics();
  const Mat3 body = wingbeat::rigidbody::global_to_body(wingbeat::rigidbody::YawPitchRoll{180 * deg, -24.5 * deg, 0.0});
  const Vec3 pivot{0.3, 0.23, 0.23}, centre{3, 2, 2}, tip{0, 1, 0};
  struct Expect {
    double t;
    Vec3 xb, xg, us;
  };
  const Expect cases[] = {{0.0, {-0.21172, 0.37692, 1.07649}, {3.63907, 1.62308, 2.89177}, {0, 0, 0}},
                          {0.25, {0.14062, 1.13807, 0.61731}, {3.12804, 0.86193, 2.62004}, {-5.05567, -2.54933, -2.68815}}};
  for (const auto& e : cases) {
    const WingAngles a = k.at(e.t);
    const Mat3 wing = wing_rotation(Side::left, a, -37.5 * deg);
    const Vec3 xb = wing.transpose() * tip + pivot;
    const Vec3 xg = body.transpose() * xb + centre;
    const Vec3 us = body.transpose() * (wing.transpose() * wing_angular_velocity(Side::left, a).cross(tip));
    EXPECT_LT((xb - e.xb).norm(), 2e-5) << "t = " << e.t;
    EXPECT_LT((xg - e.xg).norm(), 2e-5) << "t = " << e.t;
    EXPECT_LT((us - e.us).norm(), 2e-4) << "t = " << e.t;
  }
  // The right wing is the mirror image: same x_g, y_g mirrored about the centre's y.
  const WingAngles a = k.at(0.25);
  const Vec3 xr = body.transpose() * (wing_rotation(Side::right, a, -37.5 * deg).transpose() * tip + Vec3{0.3, -0.23, 0.23}) + centre;
  EXPECT_NEAR(xr[0], 3.12804, 2e-5);
  EXPECT_NEAR(xr[1], 4.0 - 0.86193, 2e-5);
}

TEST(BumblebeeShape, WingOutlineAndBodyHaveTheDocumentedSize) {
  // Wing area 0.30333 R² (MODEL.md §1.2): integrate the polar outline.
  const auto& w = bumblebee_wing();
  double area = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) area += 0.5 * std::pow(w.radius((i + 0.5) / n), 2) * 2 * std::numbers::pi / n;
  EXPECT_NEAR(area, 0.30333, 1e-4);
  EXPECT_NEAR(bumblebee_body({0, 0, 0}, 0.01, 0.035, BodyDetails::all), 1.0, 1e-12);  // inside the thorax
  EXPECT_EQ(bumblebee_body({0, 0, 1.0}, 0.01, 0.035, BodyDetails::all), 0.0);
  EXPECT_NEAR(bumblebee_body({0.58125, 0, -0.1}, 0.01, 0.035, BodyDetails::none), 1.0, 1e-12);  // head centre
}

// ---- free flight: the bee's units, the coin, a moving body's mask and solid velocity ----------

TEST(BumblebeeShape, TheWingRadiusBoundsHoldAtEveryAngleAndAreTight) {
  // 200,001 angles, bin edges included: every radius within its bin's bounds, which are at
  // most 2 % of the radius apart in the outline's steepest bin.
  const FourierWing& w = bumblebee_wing();
  const WingRadiusBounds& b = wing_radius_bounds();
  double widest = 0.0;
  for (int i = 0; i <= 200000; ++i) {
    const double theta = i / 200000.0, r = w.radius(theta);
    const WingRadiusBounds::Bin& bin = b.at(theta);
    ASSERT_LE(bin.lo, r) << theta;
    ASSERT_GE(bin.hi, r) << theta;
    widest = std::max(widest, (bin.hi - bin.lo) / r);
  }
  EXPECT_LT(widest, 0.02);  // measured: 0.0158
}

TEST(BumblebeeShape, TheBodysPreTestsSkipOnlyPointsWhereChiIsZero) {
  // Every pre-test of the body (the trunk's tube and angle, the head's box, the details' and
  // each leg's box, the cylinders' radii) widens with the safety margin, and beyond h of a
  // surface χ is 0 whatever the margin: so χ must not depend on it. 96³ points over the body's
  // reach at h = R/32, with FLUSI's 3.5 h and with 0.15: bit for bit the same. A pre-test that
  // cuts into the body at 3.5 h (and not at the wider margin) shows here.
  const double h = 1.0 / 32.0;
  std::size_t solid = 0, differ = 0;
  for (int i = 0; i < 96; ++i)
    for (int j = 0; j < 96; ++j)
      for (int k = 0; k < 96; ++k) {
        const Vec3 x{-1.1 + 2.2 * i / 95.0, -1.1 + 2.2 * j / 95.0, -1.1 + 2.2 * k / 95.0};
        const double chi = bumblebee_body(x, h, 3.5 * h, BodyDetails::all);
        differ += chi != bumblebee_body(x, h, 0.15, BodyDetails::all);
        solid += chi > 0.0;
      }
  EXPECT_GT(solid, 20000u);
  EXPECT_EQ(differ, 0u);
}

TEST(BeeUnits, MatchTheTableOfModelSection5_6) {
  PhysicalBee bee;  // the paper's bee, air at 1.225 kg/m^3
  const FreeFlightUnits u = bee.free_flight_units();
  EXPECT_NEAR(u.mass, 62.11, 5e-3);
  EXPECT_NEAR(u.J_yawpitchroll[0], 8.820, 5e-4);
  EXPECT_NEAR(u.J_yawpitchroll[1], 8.515, 5e-4);
  EXPECT_NEAR(u.J_yawpitchroll[2], 2.322, 5e-4);
  EXPECT_NEAR(u.gravity, -0.032167, 5e-7);
  EXPECT_NEAR(bee.weight(), u.mass * -u.gravity, 1e-12);  // m g in rho R^4 f^2, both ways
  bee.air_density = 1.204;
  const FreeFlightUnits v = bee.free_flight_units();
  EXPECT_NEAR(v.mass, 63.20, 5e-3);
  EXPECT_NEAR(v.J_yawpitchroll[0], 8.974, 5e-4);
  EXPECT_NEAR(v.J_yawpitchroll[2], 2.363, 5e-4);
  bee.air_density = 0.0;
  EXPECT_THROW(bee.free_flight_units(), std::invalid_argument);
  EXPECT_NEAR(degrees_per_second(1.0, 152.0), 152.0 * 180.0 / std::numbers::pi, 1e-9);
}

TEST(Coin, IsOneInsideHalfOnItsRimAndFacesZeroOutside) {
  const double thickness = 0.1, h = 0.02, safety = 3.5 * h;
  EXPECT_DOUBLE_EQ(coin_body({0, 0, 0}, thickness, h, safety), 1.0);
  EXPECT_DOUBLE_EQ(coin_body({0.5, 0, 0}, thickness, h, safety), 0.5);   // rim
  EXPECT_DOUBLE_EQ(coin_body({0, 0.3, 0.05}, thickness, h, safety), 0.5);  // face
  EXPECT_DOUBLE_EQ(coin_body({0.6, 0, 0}, thickness, h, safety), 0.0);
  EXPECT_DOUBLE_EQ(coin_body({0, 0, 0.2}, thickness, h, safety), 0.0);
}

TEST(MovingBody, SolidVelocityIsTranslationPlusRotationAndTheRegionFollows) {
  using namespace wingbeat;
  const grid::Grid g(grid::Box{{32, 32, 32}, {2.0, 2.0, 2.0}}, MPI_COMM_SELF);
  InsectParameters p;
  p.body = make_coin_body(), p.left_wing = p.right_wing = false;
  p.wing_thickness = 0.25, p.smooth = g.spacing(grid::X), p.centre = {0.7, 1.0, 1.1};
  Insect coin(p, {2.0, 2.0, 2.0});
  const std::array<double, 3> spacing{g.spacing(grid::X), g.spacing(grid::Y), g.spacing(grid::Z)};
  penal::MaskStore store(g);
  const auto box = coin.index_box(spacing);
  auto& region = store.add_region("coin", box[0], box[1]);
  BodyPose pose;
  pose.centre = {1.3, 0.9, 1.0};  // moved: the region must follow
  pose.body = rigidbody::global_to_body(rigidbody::YawPitchRoll{0.3, -0.2, 0.5});
  pose.velocity = {0.1, -0.2, 0.3}, pose.omega = {2.0, -1.0, 0.5}, pose.moving = true;
  coin.set_pose(pose);
  region.move_to(coin.index_box(spacing)[0]);
  coin.draw(region, 0.0);
  double volume = 0.0, worst = 0.0;
  Vec3 centroid{0, 0, 0};
  for (std::size_t k = 0; k < region.size(); ++k) {
    if (region.chi(k) <= 0.0) continue;
    const auto ijk = region.grid_index(k);
    const Vec3 x{ijk[0] * spacing[0], ijk[1] * spacing[1], ijk[2] * spacing[2]};
    const Vec3 expected = pose.velocity + pose.body.transpose() * pose.omega.cross(pose.body * (x - pose.centre));
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(region.us(c, k) - expected[c]));
    volume += region.chi(k);
    centroid += region.chi(k) * x;
  }
  EXPECT_LT(worst, 1e-14);
  centroid /= volume;
  EXPECT_LT((centroid - pose.centre).norm(), 0.5 * spacing[0]);  // the disc is drawn about the new centre
  const double disc = std::numbers::pi * 0.25 * 0.25 / (spacing[0] * spacing[1] * spacing[2]);
  EXPECT_NEAR(volume / disc, 1.0, 0.05);  // χ sums to the disc's volume in grid cells
}

TEST(MaskRegion, TheBeesReachBallLosesNoPointOfItsBoxOverABeat) {
  // The tethered bee of the coarse case (yaw 180°, pitch −24.5°, stroke plane −37.5°) at
  // 96 × 64 × 64 in 6 × 4 × 4, and a free-flying one rolled and moving: drawn into its whole
  // index box and into the box cut to its reach ball, every point of the box that is drawn
  // (χ > 0) is a point of the ball region, with the same χ, u_s and colour.
  using namespace wingbeat;
  const grid::Grid g(grid::Box{{96, 64, 64}, {6.0, 4.0, 4.0}}, MPI_COMM_SELF);
  const std::array<double, 3> spacing{g.spacing(grid::X), g.spacing(grid::Y), g.spacing(grid::Z)};
  InsectParameters p = coarse_case_bee(spacing[0]);
  for (bool moving : {false, true}) {
    Insect bee(p, {6.0, 4.0, 4.0});
    if (moving) {
      BodyPose pose;
      pose.centre = {3.07, 1.93, 2.11};
      pose.body = rigidbody::global_to_body(rigidbody::YawPitchRoll{2.0, 0.7, -0.9});
      pose.velocity = {0.4, -0.1, 0.2}, pose.omega = {3.0, 1.0, -2.0}, pose.moving = true;
      bee.set_pose(pose);
    }
    const auto box = bee.index_box(spacing);
    const penal::RegionBall ball = bee.region_ball(spacing);
    penal::MaskStore whole_store(g), cut_store(g);
    auto& whole = whole_store.add_region("box", box[0], box[1]);
    auto& cut = cut_store.add_region("ball", box[0], box[1], &ball);
    ASSERT_TRUE(cut.cut_to_ball());
    EXPECT_LT(cut.size(), 0.6 * whole.size());
    for (int step = 0; step < 10; ++step) {
      const double t = 0.1 * step + 0.013;
      bee.draw(whole, t);
      bee.draw(cut, t);
      std::size_t drawn = 0, lost = 0, differ = 0;
      whole.for_each_point([&](std::size_t k, std::size_t, int i, int j, int kz) {
        if (whole.chi(k) <= 0.0) return;
        ++drawn;
        const long c = cut.local_point(i, j, kz);
        if (c < 0) return void(++lost);
        const auto q = static_cast<std::size_t>(c);
        bool same = whole.chi(k) == cut.chi(q) && whole.colour(k) == cut.colour(q) && whole.partner(k) == cut.partner(q);
        for (int a = 0; a < 3; ++a) same = same && whole.us(a, k) == cut.us(a, q);
        differ += !same;
      });
      EXPECT_GT(drawn, 1000u);
      EXPECT_EQ(lost, 0u) << "moving " << moving << ", t = " << t;
      EXPECT_EQ(differ, 0u) << "moving " << moving << ", t = " << t;
    }
  }
}

TEST(WingDrawing, SkipsOnlyPointsWhereChiIsZero) {
  // One wing (no body) of the coarse case's bee at h = R/32, drawn at five times of a beat:
  // every point of its region has the χ and u_s of the wing's formula evaluated there without
  // any pre-test (the outline's 25 harmonics everywhere). The drawing evaluates them only
  // within h of the outline's extent and the thickness, and there only in the outline's
  // smoothing layer as far as WingRadiusBounds can tell.
  using namespace wingbeat;
  const grid::Grid g(grid::Box{{192, 128, 128}, {6.0, 4.0, 4.0}}, MPI_COMM_SELF);
  const std::array<double, 3> spacing{g.spacing(grid::X), g.spacing(grid::Y), g.spacing(grid::Z)};
  InsectParameters p = coarse_case_bee(spacing[0]);
  p.body = make_no_body(), p.right_wing = false;
  Insect bee(p, {6.0, 4.0, 4.0});
  const auto box = bee.index_box(spacing);
  const penal::RegionBall ball = bee.region_ball(spacing);
  penal::MaskStore store(g);
  auto& region = store.add_region("wing", box[0], box[1], &ball);
  const FourierWing& outline = bumblebee_wing();
  const double h = p.smooth, half = 0.5 * p.wing_thickness;
  for (double t : {0.0, 0.21, 0.43, 0.65, 0.87}) {
    bee.draw(region, t);
    const InsectState s = bee.state(t);
    std::size_t solid = 0, lost = 0;
    double worst = 0.0;
    region.for_each_point([&](std::size_t k, std::size_t, int i, int j, int kz) {
      const Vec3 x{i * spacing[0], j * spacing[1], kz * spacing[2]};
      const Vec3 xw = s.wing[0] * (s.body * (x - p.centre) - p.pivot_left);
      const double theta = (std::atan2(xw[1] - outline.outline().yc, xw[0] - outline.outline().xc) + std::numbers::pi) /
                           (2.0 * std::numbers::pi);
      const double R = std::hypot(xw[0] - outline.outline().xc, xw[1] - outline.outline().yc);
      const double chi = penal::smooth_step(R, outline.radius(theta), h) * penal::smooth_step(std::abs(xw[2]), half, h);
      const Vec3 us = s.body.transpose() * (s.wing[0].transpose() * s.omega_wing[0].cross(xw));
      // The same arithmetic, compiled elsewhere, may round differently: equal to 1e-12, and no
      // point where the formula gives χ > 1e-14 is left out.
      double err = std::abs(region.chi(k) - chi);
      if (chi > 0.0)
        for (int a = 0; a < 3; ++a) err = std::max(err, std::abs(region.us(a, k) - us[a]));
      worst = std::max(worst, err);
      lost += chi > 1e-14 && region.chi(k) == 0.0;
      solid += chi > 0.0;
    });
    EXPECT_GT(solid, 2000u) << "t = " << t;
    EXPECT_EQ(lost, 0u) << "t = " << t;
    EXPECT_LT(worst, 1e-12) << "t = " << t;
  }
}

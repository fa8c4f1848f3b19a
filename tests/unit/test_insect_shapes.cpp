// The insect parts behind the four interfaces, each against an exact value of its own (a wing's
// area, a body's volume, a motion's angular velocity), and the registration list against the
// parameter schema (the names parsed are the names drawn).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "insect/body_motion.hpp"
#include "insect/drosophila.hpp"
#include "insect/fourier_wing.hpp"
#include "insect/registry.hpp"
#include "insect/two_ellipses.hpp"
#include "io/schema.hpp"

using namespace wingbeat::insect;

namespace {

constexpr double kPi = std::numbers::pi;

/// ∫ χ dx dy over the wing plane (a thick plate, so the thickness step is 1 at z = 0) by the
/// midpoint rule with spacing d, h = d; and the farthest point with χ > 0 from the hinge and
/// from the box.
struct PlaneSample {
  double area = 0, far = 0, outside_box = 0;
};
PlaneSample sample_plane(const WingShape& w, double d) {
  const DrawScale s{d, 3.5 * d, 1.0};
  const WingBox b = w.box();
  PlaneSample out;
  for (double x = b.x_min - 5 * d; x <= b.x_max + 5 * d; x += d)
    for (double y = b.y_min - 5 * d; y <= b.y_max + 5 * d; y += d) {
      const double chi = w.chi({x, y, 0.0}, s);
      if (chi <= 0.0) continue;
      out.area += chi * d * d;
      out.far = std::max(out.far, std::hypot(x, y));
      const double dx = std::max({b.x_min - x, x - b.x_max, 0.0}), dy = std::max({b.y_min - y, y - b.y_max, 0.0});
      out.outside_box = std::max({out.outside_box, dx, dy});
    }
  return out;
}

}  // namespace

TEST(FourierWing, AreaIsTheCoefficientsExactIntegral) {
  // A circle of radius 0.3: a0/2 = 0.3, no harmonics: π 0.09.
  const FourierWing circle("circle", {0.6, {0.0}, {0.0}, 0.0, 0.5});
  EXPECT_DOUBLE_EQ(circle.area(), kPi * 0.09);
  EXPECT_NEAR(circle.box().y_max, 0.8 + 1e-3, 1e-6);  // 3600 samples of the outline
  EXPECT_NEAR(circle.span(), 0.8, 1e-6);
  // Each Fourier wing's drawn in-plane χ integrates to its exact area (the symmetric smoothing
  // layer costs O(h²)).
  for (const FourierWing* w : {&bumblebee_wing(), &drosophila_wing(), &drosophila_maeda_wing()}) {
    const PlaneSample p = sample_plane(*w, 5e-4);
    EXPECT_NEAR(p.area / w->area(), 1.0, 2e-4) << w->name();
    EXPECT_LE(p.far, w->span() + 1e-3) << w->name();  // χ > 0 within span + h of the hinge
    EXPECT_LE(p.outside_box, 5e-4 + 1e-12) << w->name();  // and within h of the box
  }
}

TEST(FourierWing, TheFruitFlyOutlinesHaveFlusisCentresAndSize) {
  // FLUSI: drosophila's centre (−0.1206 + 0.1122, 0.3619 − 0.0157), maeda's (0.0473, 0.702);
  // both outlines about one wing length long.
  EXPECT_NEAR(drosophila_wing().outline().xc, -0.0084, 1e-7);
  EXPECT_NEAR(drosophila_wing().outline().yc, 0.3462, 1e-7);
  EXPECT_NEAR(drosophila_maeda_wing().outline().yc, 0.702, 1e-7);
  for (const FourierWing* w : {&drosophila_wing(), &drosophila_maeda_wing()}) {
    EXPECT_GT(w->span(), 0.8) << w->name();
    EXPECT_LT(w->span(), 1.2) << w->name();
  }
}

TEST(TwoEllipses, AreaIsTwoHalfEllipses) {
  const TwoEllipsesWing w(0.1, 0.3, 1.0);  // FLUSI's test values
  EXPECT_DOUBLE_EQ(w.area(), kPi * 1.0 * 0.4 / 4.0);
  const PlaneSample p = sample_plane(w, 5e-4);
  EXPECT_NEAR(p.area / w.area(), 1.0, 2e-3);
  EXPECT_LE(p.far, w.span() + 1e-3);
  EXPECT_LE(p.outside_box, 5e-4 + 1e-12);
  // Off the plane χ falls with FLUSI's thickness step: 0 beyond half + h.
  const DrawScale s{0.01, 0.035, 0.04};
  EXPECT_DOUBLE_EQ(w.chi({0.0, 0.5, 0.0}, s), 1.0);
  EXPECT_DOUBLE_EQ(w.chi({0.0, 0.5, 0.03}, s), 0.0);
  EXPECT_THROW(TwoEllipsesWing(0.1, 0.3, 0.0), std::invalid_argument);
}

TEST(DrosophilaMaeda, VolumeIsTheTubesAndTheHeadsAndExtentHolds) {
  // The trunk is a tube about an arc of radius rbc = 0.94644 through angles 112° -> 53°, its
  // section in each meridian plane a disc of radius R0(s) centred on the arc: by Pappus, the
  // volume is rbc |Δθ| ∫ π R0(s)² ds. The head an ellipsoid of semi-axes 0.0925, 0.135, 0.135.
  const double rbc = 0.9464435146443515, dtheta = (112.0 - 53.0) * kPi / 180.0;
  auto R0 = [](double s) {  // FLUSI's profile, as drosophila.cpp draws it
    double s1 = 1.0 - (s + 0.08 * std::tanh(30.0 * s)) / (1.0 + 0.08 * std::tanh(30.0));
    s1 = (s1 + 0.04 * std::tanh(60.0 * s1)) / (1.0 + 0.04 * std::tanh(60.0));
    s1 = std::sin(1.2 * s1) / std::sin(1.2);
    s1 = std::copysign(std::pow(std::abs(s1), 1.25), s1);
    const double x1 = 1.075 * s1;
    double r = 0.0;
    if (x1 < 0.6333) r = std::max(-1.2990 * x1 * x1 + 0.9490 * x1 + 0.0267, 0.0);
    else if (x1 <= 1.075) r = std::max(-2.1667 * x1 * x1 + 3.4661 * x1 - 1.2194, 0.0);
    return 0.8158996 * (1.0 + 0.6 * (1.0 - s) * (1.0 - s)) * r;
  };
  double tube = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double s = 1.075 * (i + 0.5) / n;
    tube += kPi * R0(s) * R0(s) * 1.075 / n;
  }
  tube *= rbc * dtheta;
  const double head = 4.0 / 3.0 * kPi * 0.0925 * 0.135 * 0.135;
  // The drawn parts with h = d/4, safety 0 (s in [0, 1.075]): the smoothing is cut where the
  // shapes end (q² <= 1, 0 <= s <= 1.075), which costs O(h) there.
  const double d = 0.004, hd = d / 4;
  double trunk = 0.0, drawn_head = 0.0, far = 0.0;
  for (double x = -1.0; x <= 0.45; x += d)
    for (double y = -0.3; y <= 0.3; y += d)
      for (double z = -0.6; z <= 0.3; z += d) {
        const Vec3 p{x, y, z};
        trunk += drosophila_maeda_trunk(p, hd, 0.0) * d * d * d;
        drawn_head += drosophila_maeda_head(p, hd, 0.0) * d * d * d;
        if (drosophila_maeda_body(p, d, 3.5 * d) > 0.0) far = std::max(far, std::sqrt(x * x + y * y + z * z));
      }
  EXPECT_NEAR(trunk / tube, 1.0, 3e-3);  // measured 2.4e-3 at h = 1e-3 (9.6e-3 at h = 4e-3: O(h))
  EXPECT_NEAR(drawn_head / head, 1.0, 3e-3);  // measured 2.0e-3 (1.2e-2 at h = 4e-3)
  // χ > 0 (with FLUSI's safety) only within the shape's extent + h of the centre.
  EXPECT_LT(far, make_drosophila_maeda_body()->extent({}) + d);
  const double volume = trunk;
  std::printf("drosophila_maeda: tube %.6f (drawn %.6f), head %.6f (drawn %.6f), farthest point %.4f\n", tube, volume, head, drawn_head, far);
}

TEST(BodyMotion, YawPitchRollsAngularVelocityTurnsItsFrame) {
  // FLUSI's yawpitchroll: each angle 30° sin(2πt), centre x0 + v0 t; the body-frame Ω must
  // satisfy dM/dt = −[Ω]× M for M = global -> body.
  const BodyStart start{{1.5, 1.5, 1.5}, {0.7, 0.1, -0.2}, {}};
  const auto motion = make_yawpitchroll(start);
  for (double t : {0.1, 0.3, 0.77}) {
    const BodyPose p = motion->pose(t);
    const double eps = 1e-6;
    const Mat3 dM = (motion->pose(t + eps).body - motion->pose(t - eps).body) / (2 * eps);
    Mat3 cross;
    cross << 0, -p.omega[2], p.omega[1], p.omega[2], 0, -p.omega[0], -p.omega[1], p.omega[0], 0;
    EXPECT_LT((dM + cross * p.body).norm(), 1e-7) << "t = " << t;
    EXPECT_NEAR(p.centre[0], 1.5 + 0.7 * t, 1e-15);
    EXPECT_NEAR(p.attitude.yaw, 30.0 * kPi / 180.0 * std::sin(2 * kPi * t), 1e-15);
    EXPECT_TRUE(p.moving);
  }
  EXPECT_FALSE(make_tethered(start)->moves());
  EXPECT_TRUE(make_free_flight(start)->free());
}

TEST(Registry, TheSchemaAllowsExactlyTheRegisteredNames) {
  auto choices = [](const char* key) { return wingbeat::io::find_spec("Insects", key)->choices; };
  EXPECT_EQ(choices("BodyType"), names_of(body_shapes()));
  EXPECT_EQ(choices("WingShape"), names_of(wing_shapes()));
  EXPECT_EQ(choices("BodyMotion"), names_of(body_motions()));
  // Every entry makes its part, named as registered.
  ShapeOptions o;
  o.b_top = 0.1, o.b_bot = 0.3, o.L_span = 1.0;
  for (const auto& e : body_shapes()) EXPECT_EQ(e.make(o)->name(), e.name);
  for (const auto& e : wing_shapes()) EXPECT_EQ(e.make(o)->name(), e.name);
  for (const auto& e : body_motions()) EXPECT_EQ(e.make({})->name(), e.name);
  AngleTable two_samples;  // the least table a time-series motion takes
  for (auto* c : {&two_samples.phi, &two_samples.alpha, &two_samples.theta, &two_samples.dphi, &two_samples.dalpha,
                  &two_samples.dtheta})
    *c = {0.0, 0.0};
  two_samples.t = {0.0, 1.0};
  for (const auto& e : wing_motions())
    EXPECT_EQ((e.make_from_table ? e.make_from_table(two_samples) : e.make({}))->name(), e.name);
}

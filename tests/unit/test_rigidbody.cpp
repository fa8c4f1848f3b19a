#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rigidbody/rigid_body.hpp"
#include "rigidbody/rotation.hpp"

using namespace wingbeat::rigidbody;
constexpr double deg = std::numbers::pi / 180.0;

TEST(Quaternion, Roll45DegreesMatchesFlusi) {
  const Quaternion q = quaternion_from_yaw_pitch_roll({0.0, 0.0, 45 * deg});
  EXPECT_NEAR(q.q0, 0.92388, 1e-5);
  EXPECT_NEAR(q.q1, 0.38268, 1e-5);
  EXPECT_DOUBLE_EQ(q.q2, 0.0);
  EXPECT_DOUBLE_EQ(q.q3, 0.0);
}

TEST(Quaternion, MatrixAndAnglesRoundTrip) {
  const YawPitchRoll a{180 * deg, -24.5 * deg, 10 * deg};  // the bumblebee's attitude, rolled
  const Quaternion q = quaternion_from_yaw_pitch_roll(a);
  EXPECT_NEAR(q.norm(), 1.0, 1e-15);
  // The quaternion's matrix is FLUSI's prescribed-attitude matrix Rx(roll) Ry(pitch) Rz(yaw).
  EXPECT_LT((global_to_body(q) - global_to_body(a)).norm(), 1e-14);
  const YawPitchRoll back = yaw_pitch_roll(q);
  EXPECT_NEAR(std::remainder(back.yaw - a.yaw, 2 * std::numbers::pi), 0.0, 1e-13);
  EXPECT_NEAR(back.pitch, a.pitch, 1e-13);
  EXPECT_NEAR(back.roll, a.roll, 1e-13);
  EXPECT_LT((body_to_global(q) * global_to_body(q) - Mat3::Identity()).norm(), 1e-14);
}

TEST(Quaternion, CompositionIsTheMatrixProduct) {
  const Quaternion a = quaternion_from_yaw_pitch_roll({0.3, -0.7, 1.1});
  const Quaternion b = quaternion_from_yaw_pitch_roll({-1.2, 0.4, 0.25});
  EXPECT_LT((body_to_global(a * b) - body_to_global(a) * body_to_global(b)).norm(), 1e-14);
}

TEST(Quaternion, NormalizationGivesUnitLength) {
  const Quaternion q = Quaternion{2.0, -1.0, 0.5, 3.0}.normalized();
  EXPECT_NEAR(q.norm(), 1.0, 1e-15);
  EXPECT_NEAR(q.q3 / q.q0, 1.5, 1e-15);
}

TEST(ElementaryRotations, ArePassive) {
  // A frame rotated by +90° about z sees the global x axis at −y.
  const Vec3 v = rotation_z(std::numbers::pi / 2) * Vec3::UnitX();
  EXPECT_LT((v - Vec3(0, -1, 0)).norm(), 1e-15);
}

TEST(RigidBodyRhs, MatchesAHandComputedCase) {
  RigidBodyParameters p;
  p.mass = 2.0, p.gravity = -1.0, p.inertia = {1.0, 2.0, 4.0};
  State s{};
  s[0] = 1, s[3] = 0.5, s[4] = -0.25, s[6] = 1.0;  // identity attitude
  s[10] = 1.0, s[11] = 2.0, s[12] = 3.0;
  const State r = rigid_body_rhs(s, {2.0, 0.0, 4.0}, {1.0, 2.0, 8.0}, 0.0, p);
  EXPECT_DOUBLE_EQ(r[0], 0.5);
  EXPECT_DOUBLE_EQ(r[1], -0.25);
  EXPECT_DOUBLE_EQ(r[3], 1.0);
  EXPECT_DOUBLE_EQ(r[5], 2.0 - 1.0);
  // q' = ½ q ⊗ (0, Ω) with q = 1: (0, Ω/2).
  EXPECT_DOUBLE_EQ(r[6], 0.0);
  EXPECT_DOUBLE_EQ(r[7], 0.5);
  EXPECT_DOUBLE_EQ(r[8], 1.0);
  EXPECT_DOUBLE_EQ(r[9], 1.5);
  // Ωx' = ((Jy − Jz) Ωy Ωz + Tx)/Jx = (−2·6 + 1)/1, Ωy' = ((Jz − Jx) Ωz Ωx + Ty)/Jy = (9 + 2)/2,
  // Ωz' = ((Jx − Jy) Ωx Ωy + Tz)/Jz = (−2 + 8)/4.
  EXPECT_DOUBLE_EQ(r[10], -11.0);
  EXPECT_DOUBLE_EQ(r[11], 5.5);
  EXPECT_DOUBLE_EQ(r[12], 1.5);
}

TEST(RigidBodyRhs, MomentIsRotatedIntoTheBodyFrame) {
  RigidBodyParameters p;
  State s = initial_state(Vec3::Zero(), Vec3::Zero(), {std::numbers::pi / 2, 0.0, 0.0});  // yaw 90°
  const State r = rigid_body_rhs(s, Vec3::Zero(), Vec3::UnitX(), 0.0, p);
  // Global x is the body's −y axis after a yaw of +90°.
  EXPECT_NEAR(r[10], 0.0, 1e-15);
  EXPECT_NEAR(r[11], -1.0, 1e-15);
}

TEST(DofMask, ParsesFlusiStringsAndRejectsBadOnes) {
  const auto m = DofMask::parse("101010");
  EXPECT_TRUE(m.free[0]);
  EXPECT_FALSE(m.free[1]);
  EXPECT_THROW(DofMask::parse("11111"), std::invalid_argument);
  EXPECT_THROW(DofMask::parse("11a111"), std::invalid_argument);
}

TEST(StartupConditioner, RampsSmoothlyFromReleaseOverItsDuration) {
  EXPECT_DOUBLE_EQ(startup_factor(0.05), 0.0);
  EXPECT_DOUBLE_EQ(startup_factor(0.35), 0.5);
  EXPECT_DOUBLE_EQ(startup_factor(0.7), 1.0);
  RigidBodyParameters p;
  p.startup_conditioner = true;
  const State r = rigid_body_rhs(State{0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0}, {1, 0, 0}, {0, 0, 0}, 0.0, p);
  EXPECT_DOUBLE_EQ(r[3], 0.0);
}

TEST(RigidBody, StepsWithTheSharedAb2AndWrapsPeriodically) {
  RigidBodyParameters p;
  p.box = {4.0, 4.0, 4.0};
  RigidBody body(p, initial_state({3.95, 1.0, 1.0}, {1.0, 0.0, 0.0}, {}));
  body.step(0.1, Vec3::Zero(), Vec3::Zero());
  EXPECT_NEAR(body.state()[0], 0.05, 1e-14);
  EXPECT_EQ(body.clock().step(), 1);
  EXPECT_EQ(RigidBody::columns().size(), body.row().size());
  RigidBodyParameters massless;
  massless.mass = 0.0;
  EXPECT_THROW(RigidBody(massless, State{}), std::invalid_argument);
}

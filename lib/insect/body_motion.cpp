#include "insect/body_motion.hpp"

#include <cmath>
#include <numbers>

namespace wingbeat::insect {

Vec3 body_omega(const rigidbody::YawPitchRoll& a, const rigidbody::YawPitchRoll& r) {
  const double psi = a.roll, beta = a.pitch;
  return {r.roll - r.yaw * std::sin(beta), r.pitch * std::cos(psi) + r.yaw * std::cos(beta) * std::sin(psi),
          r.yaw * std::cos(beta) * std::cos(psi) - r.pitch * std::sin(psi)};
}

namespace {

BodyPose at_rest(const BodyStart& s) {
  BodyPose p;
  p.centre = s.centre;
  p.body = rigidbody::global_to_body(s.attitude);
  p.attitude = s.attitude;
  return p;
}

class Tethered : public BodyMotion {
 public:
  explicit Tethered(const BodyStart& s) : pose_(at_rest(s)) {}
  std::string name() const override { return "tethered"; }
  BodyPose pose(double) const override { return pose_; }
  bool moves() const override { return false; }

 private:
  BodyPose pose_;
};

class YawPitchRollMotion : public BodyMotion {
 public:
  explicit YawPitchRollMotion(const BodyStart& s) : start_(s) {}
  std::string name() const override { return "yawpitchroll"; }
  bool moves() const override { return true; }
  BodyPose pose(double t) const override {
    // FLUSI: every angle 30° sin(2πt) (yawpitchroll_0 is not used), rates 30° cos(2πt) 2π.
    const double deg30 = 30.0 * std::numbers::pi / 180.0;
    const double angle = deg30 * std::sin(2.0 * std::numbers::pi * t);
    const double rate = deg30 * std::cos(2.0 * std::numbers::pi * t) * 2.0 * std::numbers::pi;
    const rigidbody::YawPitchRoll a{angle, angle, angle}, r{rate, rate, rate};
    BodyPose p;
    p.centre = start_.centre + t * start_.velocity;
    p.velocity = start_.velocity;
    p.body = rigidbody::global_to_body(a);
    p.attitude = a;
    p.omega = body_omega(a, r);
    p.moving = true;
    return p;
  }

 private:
  BodyStart start_;
};

class FreeFlight : public BodyMotion {
 public:
  explicit FreeFlight(const BodyStart& s) : pose_(at_rest(s)) {}
  std::string name() const override { return "free_flight"; }
  BodyPose pose(double) const override { return pose_; }
  bool moves() const override { return true; }
  bool free() const override { return true; }

 private:
  BodyPose pose_;
};

}  // namespace

BodyMotionPtr make_tethered(const BodyStart& s) { return std::make_shared<Tethered>(s); }
BodyMotionPtr make_yawpitchroll(const BodyStart& s) { return std::make_shared<YawPitchRollMotion>(s); }
BodyMotionPtr make_free_flight(const BodyStart& s) { return std::make_shared<FreeFlight>(s); }

}  // namespace wingbeat::insect

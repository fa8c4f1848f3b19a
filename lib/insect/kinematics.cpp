#include "insect/kinematics.hpp"

#include <cmath>
#include <numbers>

namespace wingbeat::insect {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}

double FourierSeries::value(double t) const {
  double u = 0.5 * a0;
  for (std::size_t i = 0; i < a.size(); ++i) u += a[i] * std::cos(kTwoPi * (i + 1) * t);
  for (std::size_t i = 0; i < b.size(); ++i) u += b[i] * std::sin(kTwoPi * (i + 1) * t);
  return u;
}

double FourierSeries::derivative(double t) const {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d -= kTwoPi * (i + 1) * a[i] * std::sin(kTwoPi * (i + 1) * t);
  for (std::size_t i = 0; i < b.size(); ++i) d += kTwoPi * (i + 1) * b[i] * std::cos(kTwoPi * (i + 1) * t);
  return d;
}

WingAngles FourierKinematics::at(double t) const {
  // Degrees become radians after evaluation, angles and rates alike (FLUSI).
  const double s = degrees ? std::numbers::pi / 180.0 : 1.0;
  return {s * phi.value(t),      s * alpha.value(t),      s * theta.value(t),
          s * phi.derivative(t), s * alpha.derivative(t), s * theta.derivative(t)};
}

WingMotionPtr fourier_motion(const FourierKinematics& k) { return std::make_shared<FourierMotion>(k, "from_file"); }

WingMotionPtr wing_at_rest() {
  FourierKinematics rest;
  rest.alpha.a0 = 2.0 * 45.0;  // the series' constant is a0/2, in degrees
  return std::make_shared<FourierMotion>(rest, "none");
}

Mat3 stroke_rotation(Side side, double eta) {
  const Mat3 r = rigidbody::rotation_y(eta);
  return side == Side::left ? r : Mat3(rigidbody::rotation_x(std::numbers::pi) * r);
}

Mat3 wing_rotation(Side side, const WingAngles& a, double eta) {
  const double sign = side == Side::left ? 1.0 : -1.0;
  return rigidbody::rotation_y(sign * a.alpha) * rigidbody::rotation_z(a.theta) *
         rigidbody::rotation_x(sign * a.phi) * stroke_rotation(side, eta);
}

Vec3 wing_angular_velocity(Side side, const WingAngles& w) {
  const double s = side == Side::left ? 1.0 : -1.0;
  const double alpha = s * w.alpha, phi_dot = s * w.dphi, alpha_dot = s * w.dalpha;
  const double ca = std::cos(alpha), sa = std::sin(alpha), ct = std::cos(w.theta), st = std::sin(w.theta);
  return {phi_dot * ca * ct - w.dtheta * sa, alpha_dot - phi_dot * st, w.dtheta * ca + phi_dot * sa * ct};
}

Vec3 wing_angular_acceleration(Side side, const WingMotion& k, double t, double eta, const Mat3& body) {
  return wing_angular_acceleration(side, k, t, eta, body, body);
}

Vec3 wing_angular_acceleration(Side side, const WingMotion& k, double t, double eta, const Mat3& body,
                               const Mat3& body_later) {
  const double h = kAccelerationStep;
  auto omega_global = [&](double time, const Mat3& m_body) {
    const WingAngles a = k.at(time);
    return Vec3(m_body.transpose() * wing_rotation(side, a, eta).transpose() * wing_angular_velocity(side, a));
  };
  const Mat3 wing = wing_rotation(side, k.at(t), eta);
  return wing * body * ((omega_global(t + h, body_later) - omega_global(t, body)) / h);
}

}  // namespace wingbeat::insect

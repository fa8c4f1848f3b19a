#include "rigidbody/rotation.hpp"

#include <algorithm>
#include <cmath>

namespace wingbeat::rigidbody {

Mat3 rotation_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << 1, 0, 0, 0, c, s, 0, -s, c;
  return r;
}

Mat3 rotation_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << c, 0, -s, 0, 1, 0, s, 0, c;
  return r;
}

Mat3 rotation_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << c, s, 0, -s, c, 0, 0, 0, 1;
  return r;
}

double Quaternion::norm() const { return std::sqrt(q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3); }

Quaternion Quaternion::normalized() const {
  const double n = norm();
  return {q0 / n, q1 / n, q2 / n, q3 / n};
}

Quaternion Quaternion::operator*(const Quaternion& b) const {
  return {q0 * b.q0 - q1 * b.q1 - q2 * b.q2 - q3 * b.q3,
          q0 * b.q1 + q1 * b.q0 + q2 * b.q3 - q3 * b.q2,
          q0 * b.q2 - q1 * b.q3 + q2 * b.q0 + q3 * b.q1,
          q0 * b.q3 + q1 * b.q2 - q2 * b.q1 + q3 * b.q0};
}

Quaternion quaternion_from_yaw_pitch_roll(const YawPitchRoll& a) {
  const double cy = std::cos(a.yaw / 2), sy = std::sin(a.yaw / 2);
  const double cp = std::cos(a.pitch / 2), sp = std::sin(a.pitch / 2);
  const double cr = std::cos(a.roll / 2), sr = std::sin(a.roll / 2);
  return {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
          cr * cp * sy - sr * sp * cy};
}

Mat3 body_to_global(const Quaternion& q) {
  const double a = q.q0, b = q.q1, c = q.q2, d = q.q3;
  Mat3 r;
  r << a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c),
      2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b),
      2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d;
  return r;
}

YawPitchRoll yaw_pitch_roll(const Quaternion& q) {
  const double a = q.q0, b = q.q1, c = q.q2, d = q.q3;
  YawPitchRoll r;
  r.roll = std::atan2(2 * (c * d + a * b), a * a - b * b - c * c + d * d);
  r.pitch = std::asin(std::clamp(-2 * (b * d - a * c), -1.0, 1.0));
  r.yaw = std::atan2(2 * (b * c + a * d), a * a + b * b - c * c - d * d);
  return r;
}

Mat3 global_to_body(const YawPitchRoll& a) {
  return rotation_x(a.roll) * rotation_y(a.pitch) * rotation_z(a.yaw);
}

}  // namespace wingbeat::rigidbody

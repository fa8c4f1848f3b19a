#pragma once
/// \file rotation.hpp
/// Rotations as FLUSI writes them (MODEL.md §0.1, §5.3, §5.4): elementary matrices in the
/// passive (coordinate-transform) form, unit quaternions q = (q0, q1, q2, q3) of the body
/// attitude, and yaw/pitch/roll (psi = roll about x, beta = pitch about y, gamma = yaw about z).

#include <Eigen/Dense>

namespace wingbeat::rigidbody {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// Passive rotations: R v gives the components of v in a frame rotated by +a about the axis.
Mat3 rotation_x(double a);
Mat3 rotation_y(double a);
Mat3 rotation_z(double a);

struct Quaternion {
  double q0 = 1.0, q1 = 0.0, q2 = 0.0, q3 = 0.0;

  double norm() const;
  Quaternion normalized() const;
  /// Hamilton product (this ⊗ other).
  Quaternion operator*(const Quaternion& other) const;
};

/// Yaw/pitch/roll in radians. FLUSI applies yaw first, then pitch, then roll:
/// M_body = Rx(roll) Ry(pitch) Rz(yaw) (global -> body).
struct YawPitchRoll {
  double yaw = 0.0, pitch = 0.0, roll = 0.0;
};

/// FLUSI rigid_solid_init: the quaternion of a yaw/pitch/roll attitude.
Quaternion quaternion_from_yaw_pitch_roll(const YawPitchRoll& a);
/// FLUSI rotation_matrix_from_quaternion: body -> global matrix R_bg (not renormalized).
Mat3 body_to_global(const Quaternion& q);
/// global -> body: M_body = R_bg^T.
inline Mat3 global_to_body(const Quaternion& q) { return body_to_global(q).transpose(); }
/// The attitude of a quaternion (for logs), FLUSI's formulas.
YawPitchRoll yaw_pitch_roll(const Quaternion& q);
/// M_body for a prescribed attitude: Rx(roll) Ry(pitch) Rz(yaw).
Mat3 global_to_body(const YawPitchRoll& a);

}  // namespace wingbeat::rigidbody

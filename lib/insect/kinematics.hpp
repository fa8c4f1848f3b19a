#pragma once
/// \file kinematics.hpp
/// Prescribed wing kinematics (MODEL.md §0.2, §0.3, §2): the three wing angles as Fourier
/// series in t (period 1) with FLUSI's a0/2 convention, the rotation chain body → stroke plane
/// → wing for the left and the right wing (the right one mirrored by Rx(π), so the same angles
/// give a mirror-symmetric motion), the wing's angular velocity in its own frame, and its
/// angular acceleration as FLUSI computes it (a one-sided difference of ω in the global frame).

#include <string>
#include <utility>
#include <vector>

#include "insect/shapes.hpp"

namespace wingbeat::insect {

/// u(t) = a0/2 + Σ_i a_i cos(2π i t) + b_i sin(2π i t) (FLUSI fseries_eval).
struct FourierSeries {
  double a0 = 0.0;
  std::vector<double> a, b;
  double value(double t) const;
  double derivative(double t) const;
};

/// FLUSI's `type=fourier` kinematics: three series, in degrees when `degrees`.
struct FourierKinematics {
  FourierSeries phi, alpha, theta;
  bool degrees = true;
  WingAngles at(double t) const;
};

/// FLUSI's FlappingMotion=from_file::FILE (type=fourier) and its default `none` as a wing motion.
class FourierMotion : public WingMotion {
 public:
  FourierMotion(FourierKinematics k, std::string name) : k_(std::move(k)), name_(std::move(name)) {}
  std::string name() const override { return name_; }
  WingAngles at(double t) const override { return k_.at(t); }
  const FourierKinematics& kinematics() const { return k_; }

 private:
  FourierKinematics k_;
  std::string name_;
};

/// A Fourier wing motion (name: "from_file").
WingMotionPtr fourier_motion(const FourierKinematics& k);
/// FLUSI's FlappingMotion=none (wings_motion.f90): the wing at rest, φ = θ = 0, α = 45°.
WingMotionPtr wing_at_rest();

enum class Side { left, right };

/// Stroke plane: left Ry(η), right Rx(π) Ry(η) (body frame -> stroke frame).
Mat3 stroke_rotation(Side side, double eta);
/// Wing: left Ry(α) Rz(θ) Rx(φ) M_stroke, right Ry(−α) Rz(θ) Rx(−φ) M_stroke (body -> wing).
Mat3 wing_rotation(Side side, const WingAngles& a, double eta);
/// ω of the wing relative to the body, in the wing frame (MODEL.md §0.3).
Vec3 wing_angular_velocity(Side side, const WingAngles& a);
/// FLUSI's wing angular acceleration in the wing frame: M_wing M_body (ω_g(t + h) − ω_g(t))/h,
/// ω_g = M_body^T M_wing^T ω_w, h = 1e-8 (tethered body: M_body constant).
Vec3 wing_angular_acceleration(Side side, const WingMotion& k, double t, double eta, const Mat3& body);
/// The same for a body that moves: `body_later` is M_body at t + h (FLUSI evaluates the body
/// motion there too).
Vec3 wing_angular_acceleration(Side side, const WingMotion& k, double t, double eta, const Mat3& body,
                               const Mat3& body_later);
/// FLUSI's step h of that difference.
inline constexpr double kAccelerationStep = 1e-8;

}  // namespace wingbeat::insect

#pragma once
/// \file kinematics_loader.hpp
/// FLUSI's FlappingMotion=kinematics_loader::FILE (kineloader.f90, wings_motion.f90): the wing
/// angles as a time series on a uniform grid t_k = k Δt from t = 0, each with its rate, between
/// the samples FLUSI's cubic Hermite interpolation (hermite1d). It is not periodic: FLUSI stops
/// on a time outside [0, t_last], and so does this (std::out_of_range).
///
/// The rate is not the interpolant's derivative everywhere. On an interval with a neighbour on
/// each side FLUSI interpolates the rates themselves by the same Hermite cubic, their slopes
/// taken as central differences of the rates; only on the first and the last interval is it the
/// derivative of the angle's cubic. Both reproduce a cubic angle exactly.

#include <vector>

#include "insect/shapes.hpp"

namespace wingbeat::insect {

/// The table after FLUSI's normalisation: t in wing beats (t / t_period), angles in degrees as
/// in the file, rates in degrees per wing beat (the file's deg/s times t_period). theta is the
/// file's elevation, before FLUSI's change of sign.
struct AngleTable {
  std::vector<double> t, phi, alpha, theta, dphi, dalpha, dtheta;
};

/// One value and its rate at time ti from samples (t_k, u_k, du_k), FLUSI's hermite1d: the
/// interval is the one of floor(ti / Δt), Δt = t_1 − t_0 (moved by one where round-off puts ti
/// just across a sample, where both intervals give the same value). Throws std::out_of_range when
/// no interval holds ti (FLUSI: "not a uniform grid").
struct HermiteSample {
  double value, rate;
};
HermiteSample hermite_flusi(const std::vector<double>& t, const std::vector<double>& u,
                            const std::vector<double>& du, double ti);

class KinematicsLoaderMotion : public WingMotion {
 public:
  explicit KinematicsLoaderMotion(AngleTable table);
  std::string name() const override { return "kinematics_loader"; }
  /// FLUSI's angles: degrees to radians, the deviation θ = −(file's elevation).
  WingAngles at(double t) const override;
  double last_time() const { return table_.t.back(); }

 private:
  AngleTable table_;
};

/// Needs at least two samples and the same count in every column (std::invalid_argument).
WingMotionPtr kinematics_loader_motion(const AngleTable& table);

}  // namespace wingbeat::insect

#pragma once
/// \file rigid_body.hpp
/// Free-flight rigid body of 13 first-order ODEs (MODEL.md §5, after FLUSI
/// rigid_solid_time_stepper.f90 and Maeda et al. 2012):
///   x' = v,   v' = s F/m + (0, 0, g),   q' = ½ q ⊗ (0, Ω),
///   J Ω' = (JΩ) × Ω ... written per axis: Ωx' = ((Jy − Jz) Ωy Ωz + s T_x)/Jx (and cyclic),
/// x, v, F global; Ω and T = M_body M body frame; s the startup conditioner; a 6-character
/// DoF mask (x y z yaw pitch roll) zeroes rows 4, 5, 6, 13, 12, 11. Time stepping reuses the
/// fluid's variable-step AB2 (time/ab2.hpp).

#include <array>
#include <string>
#include <vector>

#include "rigidbody/rotation.hpp"
#include "time/ab2.hpp"

namespace wingbeat::rigidbody {

/// STATE(1:13) of FLUSI, zero-based: x y z, vx vy vz, q0 q1 q2 q3, Ωx Ωy Ωz.
using State = std::array<double, 13>;
enum StateIndex : int { X = 0, VX = 3, Q0 = 6, OMEGA_X = 10 };

/// Which degrees of freedom move. Parsed from FLUSI's Insects/DoF string ("111111" = all,
/// characters in the order x, y, z, yaw, pitch, roll).
struct DofMask {
  std::array<bool, 6> free{true, true, true, true, true, true};
  static DofMask parse(const std::string& text);  ///< throws std::invalid_argument
};

struct RigidBodyParameters {
  double mass = 1.0;
  double gravity = 0.0;              ///< acceleration along +z (FLUSI: negative to fall)
  Vec3 inertia{1.0, 1.0, 1.0};       ///< principal moments (J_roll, J_pitch, J_yaw) = (Jx, Jy, Jz)
  DofMask dof;
  bool startup_conditioner = false;  ///< ramp forces in from t = 0.1 over 0.5 (FLUSI)
  std::array<double, 3> box{0.0, 0.0, 0.0};  ///< periodic wrap of x into [0, L); 0 = no wrap
};

/// FLUSI's soft start: 0 up to t_release, then −2τ³ + 3τ² of τ = (t − t_release)/duration, then 1.
double startup_factor(double t, double t_release = 0.1, double duration = 0.5);

/// The state of a body at rest at x0 with velocity v0 and a yaw/pitch/roll attitude.
State initial_state(const Vec3& x0, const Vec3& v0, const YawPitchRoll& attitude);

/// The right-hand side for a global force F and a global moment M (about the centre of mass).
State rigid_body_rhs(const State& s, const Vec3& force, const Vec3& moment, double t,
                     const RigidBodyParameters& p);

inline Quaternion attitude(const State& s) { return {s[Q0], s[Q0 + 1], s[Q0 + 2], s[Q0 + 3]}; }

/// A rigid body advanced with the variable-step AB2 shared with the fluid (Euler first step),
/// explicitly coupled: each step uses the force and moment at the start of the step.
class RigidBody {
 public:
  RigidBody(const RigidBodyParameters& p, const State& initial, double t0 = 0.0);

  void step(double dt, const Vec3& force, const Vec3& moment);

  const State& state() const { return state_; }
  const RigidBodyParameters& parameters() const { return p_; }
  double time() const { return clock_.time(); }
  const time::Ab2Clock& clock() const { return clock_; }
  /// The last right-hand side (what a checkpoint must keep for exact restart).
  const State& rhs_history() const { return rhs_prev_; }
  void restore(const State& state, const State& rhs_history, const time::Ab2Clock& clock);

  /// Columns of rigidsolidsolver.t (FLUSI): time and STATE(1:13).
  static std::vector<std::string> columns();
  std::vector<double> row() const;

 private:
  RigidBodyParameters p_;
  State state_;
  State rhs_prev_{};
  time::Ab2Clock clock_;
};

/// Energy ½ Ω·JΩ and |JΩ| of the rotation (invariants of the torque-free top).
double rotational_energy(const State& s, const RigidBodyParameters& p);
double angular_momentum_norm(const State& s, const RigidBodyParameters& p);

}  // namespace wingbeat::rigidbody

#include "rigidbody/rigid_body.hpp"

#include <cmath>
#include <stdexcept>

namespace wingbeat::rigidbody {

DofMask DofMask::parse(const std::string& text) {
  if (text.size() != 6 || text.find_first_not_of("01") != std::string::npos)
    throw std::invalid_argument("DoF mask '" + text +
                                "' must be 6 characters of 0/1 (x y z yaw pitch roll), e.g. 111111");
  DofMask m;
  for (int i = 0; i < 6; ++i) m.free[i] = text[i] == '1';
  return m;
}

double startup_factor(double t, double t_release, double duration) {
  if (t <= t_release) return 0.0;
  if (t >= t_release + duration) return 1.0;
  const double tau = (t - t_release) / duration;
  return -2.0 * tau * tau * tau + 3.0 * tau * tau;
}

State initial_state(const Vec3& x0, const Vec3& v0, const YawPitchRoll& attitude) {
  const Quaternion q = quaternion_from_yaw_pitch_roll(attitude);
  return {x0[0], x0[1], x0[2], v0[0], v0[1], v0[2], q.q0, q.q1, q.q2, q.q3, 0.0, 0.0, 0.0};
}

State rigid_body_rhs(const State& s, const Vec3& force, const Vec3& moment, double t,
                     const RigidBodyParameters& p) {
  const double ramp = p.startup_conditioner ? startup_factor(t) : 1.0;
  const Quaternion q = attitude(s);
  const Vec3 omega{s[OMEGA_X], s[OMEGA_X + 1], s[OMEGA_X + 2]};
  const Vec3 torque = global_to_body(q) * moment;
  const Vec3& J = p.inertia;

  State r{};
  for (int i = 0; i < 3; ++i) r[X + i] = s[VX + i];
  for (int i = 0; i < 3; ++i) r[VX + i] = ramp * force[i] / p.mass;
  r[VX + 2] += p.gravity;
  r[Q0 + 0] = 0.5 * (-q.q1 * omega[0] - q.q2 * omega[1] - q.q3 * omega[2]);
  r[Q0 + 1] = 0.5 * (q.q0 * omega[0] - q.q3 * omega[1] + q.q2 * omega[2]);
  r[Q0 + 2] = 0.5 * (q.q3 * omega[0] + q.q0 * omega[1] - q.q1 * omega[2]);
  r[Q0 + 3] = 0.5 * (-q.q2 * omega[0] + q.q1 * omega[1] + q.q0 * omega[2]);
  r[OMEGA_X + 0] = ((J[1] - J[2]) * omega[1] * omega[2] + ramp * torque[0]) / J[0];
  r[OMEGA_X + 1] = ((J[2] - J[0]) * omega[2] * omega[0] + ramp * torque[1]) / J[1];
  r[OMEGA_X + 2] = ((J[0] - J[1]) * omega[0] * omega[1] + ramp * torque[2]) / J[2];

  // DoF mask: x, y, z freeze the velocity rows; yaw, pitch, roll freeze Ωz, Ωy, Ωx.
  const int rows[6] = {VX, VX + 1, VX + 2, OMEGA_X + 2, OMEGA_X + 1, OMEGA_X};
  for (int i = 0; i < 6; ++i)
    if (!p.dof.free[i]) r[rows[i]] = 0.0;
  return r;
}

RigidBody::RigidBody(const RigidBodyParameters& p, const State& initial, double t0)
    : p_(p), state_(initial), clock_(t0, 0, 0.0) {
  if (!(p.mass > 0.0)) throw std::invalid_argument("rigid body mass must be > 0");
  for (int i = 0; i < 3; ++i)
    if (!(p.inertia[i] > 0.0)) throw std::invalid_argument("rigid body inertia moments must be > 0");
}

void RigidBody::step(double dt, const Vec3& force, const Vec3& moment) {
  const State rhs = rigid_body_rhs(state_, force, moment, clock_.time(), p_);
  time::ab2_update(state_, rhs, rhs_prev_, clock_.weights(dt));
  rhs_prev_ = rhs;
  clock_.advance(dt);
  for (int i = 0; i < 3; ++i)
    if (p_.box[i] > 0.0) state_[X + i] -= p_.box[i] * std::floor(state_[X + i] / p_.box[i]);
}

void RigidBody::restore(const State& state, const State& rhs_history, const time::Ab2Clock& clock) {
  state_ = state;
  rhs_prev_ = rhs_history;
  clock_ = clock;
}

std::vector<std::string> RigidBody::columns() {
  return {"time", "x", "y", "z", "vx", "vy", "vz", "q0", "q1", "q2", "q3", "Omega_x", "Omega_y", "Omega_z"};
}

std::vector<double> RigidBody::row() const {
  std::vector<double> r{clock_.time()};
  r.insert(r.end(), state_.begin(), state_.end());
  return r;
}

double rotational_energy(const State& s, const RigidBodyParameters& p) {
  double e = 0.0;
  for (int i = 0; i < 3; ++i) e += 0.5 * p.inertia[i] * s[OMEGA_X + i] * s[OMEGA_X + i];
  return e;
}

double angular_momentum_norm(const State& s, const RigidBodyParameters& p) {
  double l2 = 0.0;
  for (int i = 0; i < 3; ++i) l2 += std::pow(p.inertia[i] * s[OMEGA_X + i], 2);
  return std::sqrt(l2);
}

}  // namespace wingbeat::rigidbody

#pragma once
/// \file body_motion.hpp
/// FLUSI's prescribed body motions (body_motion.f90): tethered (at rest at x0, yawpitchroll_0),
/// yawpitchroll (yaw, pitch and roll each 30° sin(2πt), the centre x0 + v0 t), and free_flight
/// (the rigid body the insect term steps; its pose here is the start).

#include "insect/shapes.hpp"

namespace wingbeat::insect {

BodyMotionPtr make_tethered(const BodyStart& start);
BodyMotionPtr make_yawpitchroll(const BodyStart& start);
BodyMotionPtr make_free_flight(const BodyStart& start);

/// FLUSI's body angular velocity of a prescribed yaw (γ), pitch (β), roll (ψ) and their rates,
/// in the body frame (module_insects.f90 body_angular_velocity, variant b):
/// (ψ' − γ' sin β, β' cos ψ + γ' cos β sin ψ, γ' cos β cos ψ − β' sin ψ).
Vec3 body_omega(const rigidbody::YawPitchRoll& a, const rigidbody::YawPitchRoll& rate);

}  // namespace wingbeat::insect

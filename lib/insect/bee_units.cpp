#include "insect/bee_units.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wingbeat::insect {

FreeFlightUnits free_flight_units(const PhysicalBee& bee, double rho_air) {
  if (!(rho_air > 0.0)) throw std::invalid_argument("air density must be > 0 kg/m^3");
  const double R = bee.wing_length, f = bee.frequency;
  const double mass_unit = rho_air * R * R * R, inertia_unit = mass_unit * R * R, acceleration_unit = R * f * f;
  FreeFlightUnits u{};
  u.mass = bee.mass / mass_unit;
  u.gravity = -bee.gravity / acceleration_unit;
  u.J_yawpitchroll = {bee.J_yaw / inertia_unit, bee.J_pitch / inertia_unit, bee.J_roll / inertia_unit};
  u.weight = u.mass * -u.gravity;
  return u;
}

double degrees_per_second(double rad_per_beat, double frequency) {
  return rad_per_beat * frequency * 180.0 / std::numbers::pi;
}

}  // namespace wingbeat::insect

#include "insect/bee_units.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wingbeat::insect {

double PhysicalBee::weight() const {
  return mass_kg * gravity / (air_density * std::pow(wing_length_m, 4) * frequency_hz * frequency_hz);
}

double PhysicalBee::watts_per_kg() const {
  return air_density * std::pow(wing_length_m, 5) * std::pow(frequency_hz, 3) / mass_kg;
}

FreeFlightUnits PhysicalBee::free_flight_units() const {
  for (double v : {mass_kg, J_roll, J_pitch, J_yaw, wing_length_m, frequency_hz, gravity, air_density})
    if (!(v > 0.0)) throw std::invalid_argument("bee: mass, inertias, R, f, g and air density must all be > 0");
  const double R = wing_length_m, mass_unit = air_density * R * R * R, inertia_unit = mass_unit * R * R;
  return {mass_kg / mass_unit, -gravity / (R * frequency_hz * frequency_hz),
          {J_yaw / inertia_unit, J_pitch / inertia_unit, J_roll / inertia_unit}};
}

double degrees_per_second(double rad_per_beat, double frequency_hz) {
  return rad_per_beat * frequency_hz * 180.0 / std::numbers::pi;
}

}  // namespace wingbeat::insect

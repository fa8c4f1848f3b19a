#pragma once
/// \file bee_units.hpp
/// The one place where the bumblebee's physical numbers meet Wingbeat's (and FLUSI's) units:
/// lengths in wing lengths R, times in wing beats T = 1/f, densities in ρ_air, so masses in
/// ρ R³, moments of inertia in ρ R⁵, forces in ρ R⁴ f², powers in ρ R⁵ f³ and accelerations in
/// R f² (MODEL.md §4, §5.6). FLUSI stores mass, gravity and J_body_yawpitchroll already
/// nondimensional and has no conversion; the paper does not say which ρ_air it used (1.225
/// kg/m³, ISA sea level, is the default here; every case file states its choice).

#include <array>

namespace wingbeat::insect {

/// FLUSI's free-flight numbers of a bee: [Insects] mass, gravity, J_body_yawpitchroll.
struct FreeFlightUnits {
  double mass;                            ///< m / (ρ R³)
  double gravity;                         ///< −g / (R f²) (FLUSI's sign: negative falls)
  std::array<double, 3> J_yawpitchroll;  ///< J / (ρ R⁵) in the order yaw, pitch, roll
};

/// The model bumblebee, SI units. Defaults: Engels et al. (2019), §2.1 and §3 (Bombus
/// terrestris): m = 175 mg, J_roll = 1.14e-9, J_pitch = 4.18e-9, J_yaw = 4.33e-9 kg m² (body
/// frame), R = 13.2 mm, f = 152 Hz, g = 9.81 m/s²; air at ρ = 1.225 kg/m³ (UNVERIFIED, see above).
struct PhysicalBee {
  double mass_kg = 175e-6;
  double J_roll = 1.14e-9, J_pitch = 4.18e-9, J_yaw = 4.33e-9;  ///< kg m²
  double wing_length_m = 13.2e-3;                                 ///< R
  double frequency_hz = 152.0;                                    ///< f
  double gravity = 9.81;                                          ///< m/s²
  double air_density = 1.225;                                     ///< kg/m³

  /// m g in the code's units ρ R⁴ f² (forces): 2.00 with the defaults.
  double weight() const;
  /// W/kg of one code unit of power ρ R⁵ f³, per body mass: 9.85 with the defaults.
  double watts_per_kg() const;
  /// Throws std::invalid_argument unless every number is > 0.
  FreeFlightUnits free_flight_units() const;
};

/// An angular velocity in rad per wing beat as degrees per second at f (Hz): ω · f · 180/π.
double degrees_per_second(double rad_per_beat, double frequency_hz);

}  // namespace wingbeat::insect

#pragma once
/// \file bee_units.hpp
/// The one place where the bumblebee's physical numbers become Wingbeat's (and FLUSI's) units:
/// lengths in wing lengths R, times in wing beats T = 1/f, densities in ρ_air, so masses in
/// ρ_air R³, moments of inertia in ρ_air R⁵ and accelerations in R f² (MODEL.md §5.6). FLUSI
/// stores mass, gravity and J_body_yawpitchroll already nondimensional and has no conversion;
/// the paper does not say which ρ_air it used, so the caller names it (1.225 kg/m³, ISA sea
/// level, is the default of `wingbeat post bee-units`; every case file states its choice).

#include <array>

namespace wingbeat::insect {

/// Physical parameters of the bee, SI units.
struct PhysicalBee {
  double mass = 175e-6;          ///< kg
  double J_roll = 1.14e-9;       ///< kg m², body frame
  double J_pitch = 4.18e-9;      ///< kg m²
  double J_yaw = 4.33e-9;        ///< kg m²
  double wing_length = 13.2e-3;  ///< R, m
  double frequency = 152.0;      ///< f, Hz
  double gravity = 9.81;         ///< m/s²
};

/// Engels et al. (2019), §2.1 and §3 (Bombus terrestris): m = 175 mg, J_roll = 1.14e-9,
/// J_yaw = 4.33e-9, J_pitch = 4.18e-9 kg m², R = 13.2 mm, f = 152 Hz, g = 9.81 m/s².
inline constexpr PhysicalBee kPaperBumblebee{};

/// FLUSI's free-flight numbers for a bee in air of density rho_air (kg/m³).
struct FreeFlightUnits {
  double mass;                            ///< [Insects] mass = m / (ρ R³)
  double gravity;                         ///< [Insects] gravity = −g / (R f²) (negative: falls)
  std::array<double, 3> J_yawpitchroll;  ///< [Insects] J_body_yawpitchroll = J / (ρ R⁵), yaw pitch roll
  double weight;                          ///< m g in ρ R⁴ f² (forces / weight = forces in units of mg)
};
FreeFlightUnits free_flight_units(const PhysicalBee& bee, double rho_air);

/// An angular velocity in rad per wing beat as degrees per second at f (Hz): ω · f · 180/π.
double degrees_per_second(double rad_per_beat, double frequency);

}  // namespace wingbeat::insect

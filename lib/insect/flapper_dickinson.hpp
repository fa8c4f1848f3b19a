#pragma once
/// \file flapper_dickinson.hpp
/// FLUSI's FlappingMotion=flapper_dickinson (src/insects/wings_motion.f90): the robotic fly
/// wing of Dickinson, Lehmann & Sane (Science 1999), as closed-form Fourier series in t
/// (period 1), angles in degrees turned to radians:
///   α(t) = (50/40) Σ_{i=1..29} b_i sin(2π i (t + t_adv)),  t_adv = 0.08 (advanced rotation),
///   φ(t) = (180/180) Σ_{i=1..31} a_i cos(2π i t),
///   θ = 0,
/// with their exact time derivatives. α is the feathering angle from the vertical.

#include <array>

#include "insect/shapes.hpp"

namespace wingbeat::insect {

/// FLUSI's coefficients (degrees): feathering b_i, i = 1..29, and positional a_i, i = 1..31
/// (even harmonics zero).
const std::array<double, 29>& flapper_dickinson_alpha_sine();
const std::array<double, 31>& flapper_dickinson_phi_cosine();
/// FLUSI's t_adv, a single-precision literal there (0.08 rounded to float).
inline constexpr double kFlapperDickinsonAdvance = static_cast<double>(0.08f);

WingMotionPtr make_flapper_dickinson();

}  // namespace wingbeat::insect

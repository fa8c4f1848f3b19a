#pragma once
/// \file drosophila_hovering_fry.hpp
/// FLUSI's FlappingMotion=Drosophila_hovering_fry (src/insects/wings_motion.f90): the hovering
/// fruit fly's wing angles digitised from Fry, Sayaman & Dickinson (JEB 208, 2005), as Fourier
/// series in t (period 1) of 10 harmonics each, in degrees turned to radians, evaluated as FLUSI's
/// fseries_eval: u(t) = a0/2 + Σ a_i cos(2π i t) + b_i sin(2π i t), with its exact derivative.

#include <array>

#include "insect/shapes.hpp"

namespace wingbeat::insect {

/// One angle's series (degrees).
struct FrySeries {
  double a0;
  std::array<double, 10> a, b;
};
/// FLUSI's coefficients for φ, α, θ, kept in the single precision FLUSI writes them in.
const FrySeries& fry_phi();
const FrySeries& fry_alpha();
const FrySeries& fry_theta();

WingMotionPtr make_drosophila_hovering_fry();

}  // namespace wingbeat::insect

#pragma once
/// \file bumblebee.hpp
/// The bumblebee's shape: the BB1 body of Dudley & Ellington (1990) as FLUSI draws it (trunk
/// on a curved centreline, ellipsoidal head, legs, antennae and proboscis as capped cylinders)
/// and the Fourier wing outline. The numbers are facts of the model, kept in bumblebee.cpp with
/// their origin: FLUSI src/insects/body_geometry.f90 (draw_body_bumblebee) and
/// src/insects/wings_geometry.f90 (Setup_Wing_Fourier_coefficients, case 'bumblebee'), as
/// transcribed in shared/data/bumblebee/bumblebee_body.ini and bumblebee_wing_shape.ini.

#include "rigidbody/rotation.hpp"

namespace wingbeat::insect {

using rigidbody::Vec3;

enum class BodyDetails { none, legs, antennae_proboscis, all };

/// χ of the body at a point in the body frame; h = smoothing half-width, safety = margin of
/// the pre-tests (FLUSI: 3.5 h). FLUSI's max rule over the parts.
double bumblebee_body(const Vec3& x_body, double h, double safety, BodyDetails details);

/// The wing outline in polar form about (xc, yc) of the wing plane: R0(θ), θ ∈ [0, 1).
struct WingOutline {
  double xc, yc;
  double radius(double theta) const;
};
const WingOutline& bumblebee_wing();

/// Bounds of the bumblebee outline's radius over bins of θ: lo <= R0(θ) <= hi for every θ in a
/// bin (from 9 samples per bin and the bound Σ 2π i (|a_i| + |b_i|) on |dR0/dθ| between them,
/// widened by 1e-12). A point clearly outside or inside the outline's smoothing layer then
/// needs no evaluation of the 25 harmonics.
struct WingRadiusBounds {
  static constexpr int kBins = 1024;
  struct Bin {
    double lo, hi;
  };
  Bin bin[kBins];
  /// The bin of θ ∈ [0, 1] (θ = 1, atan2's π, goes to the last).
  const Bin& at(double theta) const {
    const int i = static_cast<int>(theta * kBins);
    return bin[i < 0 ? 0 : (i >= kBins ? kBins - 1 : i)];
  }
};
const WingRadiusBounds& wing_radius_bounds();

/// The bumblebee wing outline's extent in the wing frame (x chordwise, y spanwise), from 3600
/// samples of the outline widened by 1e-3 (far more than the sampling can miss).
struct WingExtent {
  double x_min, x_max, y_min, y_max;
};
const WingExtent& wing_extent();

}  // namespace wingbeat::insect

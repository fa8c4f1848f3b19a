#pragma once
/// \file bumblebee.hpp
/// The bumblebee's shape: the BB1 body of Dudley & Ellington (1990) as FLUSI draws it (trunk
/// on a curved centreline, ellipsoidal head, legs, antennae and proboscis as capped cylinders)
/// and the Fourier wing outline. The numbers are facts of the model, kept in bumblebee.cpp with
/// their origin: FLUSI src/insects/body_geometry.f90 (draw_body_bumblebee) and
/// src/insects/wings_geometry.f90 (Setup_Wing_Fourier_coefficients, case 'bumblebee'), as
/// transcribed in shared/data/bumblebee/bumblebee_body.ini and bumblebee_wing_shape.ini.

#include "insect/fourier_wing.hpp"
#include "insect/shapes.hpp"

namespace wingbeat::insect {

enum class BodyDetails { none, legs, antennae_proboscis, all };

/// χ of the body at a point in the body frame; h = smoothing half-width, safety = margin of
/// the pre-tests (FLUSI: 3.5 h). FLUSI's max rule over the parts.
double bumblebee_body(const Vec3& x_body, double h, double safety, BodyDetails details);

/// The bumblebee's body as a body shape (FLUSI's BodyType=bumblebee, with HasDetails).
BodyShapePtr make_bumblebee_body(BodyDetails details);

/// The bumblebee's wing outline (FLUSI's WingShape=bumblebee).
const FourierWing& bumblebee_wing();
/// Its radius bounds (bumblebee_wing().bounds()).
const WingRadiusBounds& wing_radius_bounds();
WingShapePtr make_bumblebee_wing();

}  // namespace wingbeat::insect

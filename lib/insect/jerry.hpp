#pragma once
/// \file jerry.hpp
/// FLUSI's BodyType=jerry (src/insects/body_geometry.f90 draw_body_jerry): a model insect made
/// of an ellipsoid of revolution (length L_body = 1 along x_b, radius b_body = 0.1), a spherical
/// head at its front tip and two spherical eyes. FLUSI hard-codes every dimension, whatever the
/// parameter file says, and also overwrites the wing hinges x_pivot_l/r with jerry's.

#include "insect/shapes.hpp"

namespace wingbeat::insect {

/// Jerry's dimensions, body frame (FLUSI's values, in its arithmetic order).
struct JerryGeometry {
  double L_body = 1.0, b_body = 0.1, R_head = 0.125, R_eye = 0.0625;
  Vec3 head{0.5, 0.0, 0.0};  ///< 0.5 L_body on the axis
  Vec3 eye_left, eye_right;  ///< head + sin(45°) 0.8 R_head (1, ±1, 1)
  Vec3 hinge_left{0.05, +0.2165, 0.0}, hinge_right{0.05, -0.2165, 0.0};
};
const JerryGeometry& jerry_geometry();

/// χ of the ellipsoid alone, with FLUSI's pre-tests (|y|, |z| <= b + safety, |x| < L/2 + safety,
/// inside the tips' planes |x| <= L/2) and its smoothing of the radial distance R against R0(x).
double jerry_trunk(const Vec3& x_body, double h, double safety);
/// χ of a sphere of radius r about c (FLUSI drawsphere: R <= r + safety, smoothed over h).
double jerry_sphere(const Vec3& x_body, const Vec3& c, double r, double h, double safety);
/// The whole body: the largest χ of trunk, head and eyes.
double jerry_body(const Vec3& x_body, double h, double safety);

BodyShapePtr make_jerry_body();

}  // namespace wingbeat::insect

#pragma once
/// \file body_shapes.hpp
/// Bodies other than the insects' own that FLUSI's insect module draws: the coin, a flat disc
/// FLUSI uses as a "macroscopic particle" in its free-flight test insects_flow_COIN_freeflight
/// (FLUSI src/insects/body_geometry.f90 draw_body_coin, MODEL.md §1.4), and `nobody` (wings only).

#include "insect/shapes.hpp"

namespace wingbeat::insect {

/// χ of the coin at a point in the body frame: diameter 1, thickness `thickness`, axis z_b,
/// smoothed over h, with FLUSI's pre-test box |x_b1|, |x_b2| <= 0.5 + safety,
/// |x_b3| <= thickness + safety (0 outside it).
double coin_body(const rigidbody::Vec3& x_body, double thickness, double h, double safety);

/// FLUSI's BodyType=coin: thickness WingThickness.
BodyShapePtr make_coin_body();
/// FLUSI's BodyType=nobody: nothing is drawn (extent 0).
BodyShapePtr make_no_body();

}  // namespace wingbeat::insect

#pragma once
/// \file body_shapes.hpp
/// Bodies other than the bumblebee that FLUSI's insect module draws, for its tests: the coin,
/// a flat disc FLUSI uses as a "macroscopic particle" in its free-flight test
/// insects_flow_COIN_freeflight (FLUSI src/insects/body_geometry.f90 draw_body_coin,
/// MODEL.md §1.4).

#include "rigidbody/rotation.hpp"

namespace wingbeat::insect {

/// χ of the coin at a point in the body frame: diameter 1, thickness `thickness`, axis z_b,
/// smoothed over h, with FLUSI's pre-test box |x_b1|, |x_b2| <= 0.5 + safety,
/// |x_b3| <= thickness + safety (0 outside it).
double coin_body(const rigidbody::Vec3& x_body, double thickness, double h, double safety);

}  // namespace wingbeat::insect

#include "insect/jerry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "penalization/smooth_step.hpp"

namespace wingbeat::insect {

using penal::smooth_step;

const JerryGeometry& jerry_geometry() {
  static const JerryGeometry g = [] {
    JerryGeometry j;
    // FLUSI: x_head + sin(45 pi/180) R_head 0.8 (1, ±1, 1), multiplied in this order.
    const double r = std::sin(45.0 * std::numbers::pi / 180.0) * j.R_head * 0.8;
    j.eye_left = j.head + r * Vec3(1.0, 1.0, 1.0);
    j.eye_right = j.head + r * Vec3(1.0, -1.0, 1.0);
    return j;
  }();
  return g;
}

double jerry_trunk(const Vec3& x, double h, double safety) {
  const JerryGeometry& g = jerry_geometry();
  const double a = g.L_body / 2.0, b = g.b_body;
  if (std::abs(x[1]) > b + safety || std::abs(x[2]) > b + safety || std::abs(x[0]) >= g.L_body / 2 + safety) return 0.0;
  const double q = (x[0] / a) * (x[0] / a);
  if (q > 1.0) return 0.0;  // FLUSI cuts the smoothing at the tips' planes
  const double R = std::sqrt(x[1] * x[1] + x[2] * x[2]);
  const double R0 = std::sqrt(b * b * (1.0 - q));
  return R < R0 + safety ? smooth_step(R, R0, h) : 0.0;
}

double jerry_sphere(const Vec3& x, const Vec3& c, double r, double h, double safety) {
  const Vec3 d = x - c;
  const double R = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  return R <= r + safety ? smooth_step(R, r, h) : 0.0;
}

double jerry_body(const Vec3& x, double h, double safety) {
  const JerryGeometry& g = jerry_geometry();
  return std::max({jerry_trunk(x, h, safety), jerry_sphere(x, g.head, g.R_head, h, safety),
                   jerry_sphere(x, g.eye_left, g.R_eye, h, safety), jerry_sphere(x, g.eye_right, g.R_eye, h, safety)});
}

namespace {

class JerryBody : public BodyShape {
 public:
  std::string name() const override { return "jerry"; }
  double chi(const Vec3& x, const DrawScale& s) const override { return jerry_body(x, s.h, s.safety); }
  // The farthest surface point from the centre: an eye's (|c| + R_eye = 0.642; the head's
  // reaches 0.625, the ellipsoid's tips 0.5).
  double extent(const DrawScale&) const override {
    const JerryGeometry& g = jerry_geometry();
    return std::max({g.L_body / 2, g.head.norm() + g.R_head, g.eye_left.norm() + g.R_eye, g.eye_right.norm() + g.R_eye});
  }
  std::optional<Hinges> fixed_hinges() const override {
    return Hinges{jerry_geometry().hinge_left, jerry_geometry().hinge_right};
  }
};

}  // namespace

BodyShapePtr make_jerry_body() { return std::make_shared<JerryBody>(); }

}  // namespace wingbeat::insect

#include "insect/body_shapes.hpp"

#include <algorithm>
#include <cmath>

#include "penalization/smooth_step.hpp"

namespace wingbeat::insect {

double coin_body(const rigidbody::Vec3& x, double thickness, double h, double safety) {
  if (std::abs(x[0]) > 0.5 + safety || std::abs(x[1]) > 0.5 + safety || std::abs(x[2]) > thickness + safety)
    return 0.0;
  // Signed distance to the disc: the larger of the distances to its faces and to its rim
  // (the rim's radius summed in FLUSI's order, y² + x², for bit-equal masks).
  const double rim = std::sqrt(x[1] * x[1] + x[0] * x[0]) - 0.5;
  const double distance = std::max(std::abs(x[2]) - 0.5 * thickness, rim);
  return penal::smooth_step(distance, 0.0, h);
}

}  // namespace wingbeat::insect

namespace wingbeat::insect {

namespace {

class CoinBody : public BodyShape {
 public:
  std::string name() const override { return "coin"; }
  double chi(const Vec3& x, const DrawScale& s) const override { return coin_body(x, s.wing_thickness, s.h, s.safety); }
  double extent(const DrawScale& s) const override { return std::hypot(0.5, 0.5, s.wing_thickness); }  // its pre-test box
};

class NoBody : public BodyShape {
 public:
  std::string name() const override { return "nobody"; }
  double chi(const Vec3&, const DrawScale&) const override { return 0.0; }
  double extent(const DrawScale&) const override { return 0.0; }
};

}  // namespace

BodyShapePtr make_coin_body() { return std::make_shared<CoinBody>(); }
BodyShapePtr make_no_body() { return std::make_shared<NoBody>(); }

}  // namespace wingbeat::insect

#pragma once
/// \file two_ellipses.hpp
/// FLUSI's WingShape=TwoEllipses (wings_geometry.f90, draw_wing_twoellipses): a flat plate whose
/// leading half is half an ellipse of semi-axes L_span/2 (spanwise) and b_top (chordwise, +x),
/// and whose trailing half one of b_bot (−x), the span along y from the hinge, 0 <= y <= L_span.

#include "insect/shapes.hpp"

namespace wingbeat::insect {

class TwoEllipsesWing : public WingShape {
 public:
  /// Throws std::invalid_argument unless L_span > 0 and b_top, b_bot >= 0.
  TwoEllipsesWing(double b_top, double b_bot, double L_span);
  std::string name() const override { return "TwoEllipses"; }
  double chi(const Vec3& x_wing, const DrawScale& s) const override;
  WingBox box() const override { return {-b_bot_, b_top_, 0.0, L_span_}; }
  double span() const override;
  /// The plate's area, π L_span (b_top + b_bot) / 4.
  double area() const;

 private:
  double b_top_, b_bot_, L_span_;
};

WingShapePtr make_two_ellipses_wing(double b_top, double b_bot, double L_span);

}  // namespace wingbeat::insect

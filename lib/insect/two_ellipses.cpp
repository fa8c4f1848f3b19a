#include "insect/two_ellipses.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "penalization/smooth_step.hpp"

namespace wingbeat::insect {

using penal::smooth_step;

TwoEllipsesWing::TwoEllipsesWing(double b_top, double b_bot, double L_span) : b_top_(b_top), b_bot_(b_bot), L_span_(L_span) {
  if (!(L_span > 0.0) || !(b_top >= 0.0) || !(b_bot >= 0.0))
    throw std::invalid_argument("WingShape=TwoEllipses needs L_span > 0 and b_top, b_bot >= 0 (given L_span = " +
                                std::to_string(L_span) + ", b_top = " + std::to_string(b_top) +
                                ", b_bot = " + std::to_string(b_bot) + ")");
}

double TwoEllipsesWing::span() const {
  // The farthest outline point from the hinge lies on one of the half ellipses, |x| <= max b.
  const double b = std::max(b_top_, b_bot_);
  return std::hypot(L_span_, b);
}

double TwoEllipsesWing::area() const { return std::numbers::pi * L_span_ * (b_top_ + b_bot_) / 4.0; }

double TwoEllipsesWing::chi(const Vec3& xw, const DrawScale& s) const {
  const double a = 0.5 * L_span_, h = s.h, half = 0.5 * s.wing_thickness;
  if (xw[1] < -s.safety || xw[1] > L_span_ + s.safety || std::abs(xw[2]) > half + s.safety) return 0.0;
  // The chordwise bounds at this span station (0 beyond the ellipses' ends, as FLUSI).
  const double q = 1.0 - ((xw[1] - a) * (xw[1] - a)) / (a * a);
  double x_top = 0.0, x_bot = 0.0;
  if (q >= 0.0) {
    x_top = std::sqrt((b_top_ * b_top_) * q);
    x_bot = -std::sqrt((b_bot_ * b_bot_) * q);
  }
  if (!(xw[0] > x_bot - s.safety && xw[0] < x_top + s.safety)) return 0.0;
  const double y_step = xw[1] < 0.0 ? smooth_step(-xw[1], 0.0, h) : smooth_step(xw[1], L_span_, h);
  const double z_step = smooth_step(std::abs(xw[2]), half, h);
  const double x_step = xw[0] < 0.0 ? smooth_step(-xw[0], -x_bot, h) : smooth_step(xw[0], x_top, h);
  return z_step * y_step * x_step;
}

WingShapePtr make_two_ellipses_wing(double b_top, double b_bot, double L_span) {
  return std::make_shared<TwoEllipsesWing>(b_top, b_bot, L_span);
}

}  // namespace wingbeat::insect

#include "insect/fourier_wing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "penalization/smooth_step.hpp"

namespace wingbeat::insect {

FourierWing::FourierWing(std::string name, FourierOutline outline) : name_(std::move(name)), o_(std::move(outline)) {
  auto bounds = std::make_shared<WingRadiusBounds>();
  double slope = 0.0;  // a bound on |dR0/dθ|
  for (std::size_t i = 0; i < o_.a.size(); ++i)
    slope += 2.0 * std::numbers::pi * static_cast<double>(i + 1) * (std::abs(o_.a[i]) + std::abs(o_.b[i]));
  constexpr int kSamples = 8;  // intervals per bin
  const double width = 1.0 / WingRadiusBounds::kBins, step = width / kSamples;
  const double between = 0.5 * step * slope + 1e-12;  // from a sample to any θ within half a step
  for (int k = 0; k < WingRadiusBounds::kBins; ++k) {
    double lo = 1e300, hi = -1e300;
    for (int s = 0; s <= kSamples; ++s) {
      const double r = radius(k * width + s * step);
      lo = std::min(lo, r), hi = std::max(hi, r);
    }
    bounds->bin[k] = {lo - between, hi + between};
  }
  bounds_ = std::move(bounds);

  WingBox x{1e300, -1e300, 1e300, -1e300};
  double far = 0.0;
  constexpr int kOutline = 3600;
  for (int i = 0; i < kOutline; ++i) {
    const double theta = (i + 0.5) / kOutline, phi = 2.0 * std::numbers::pi * theta - std::numbers::pi;
    const double r = radius(theta), px = o_.xc + r * std::cos(phi), py = o_.yc + r * std::sin(phi);
    x.x_min = std::min(x.x_min, px), x.x_max = std::max(x.x_max, px);
    x.y_min = std::min(x.y_min, py), x.y_max = std::max(x.y_max, py);
    far = std::max(far, std::hypot(px, py));
  }
  constexpr double kMargin = 1e-3;
  x.x_min -= kMargin, x.y_min -= kMargin, x.x_max += kMargin, x.y_max += kMargin;
  box_ = x;
  span_ = far;
}

double FourierWing::radius(double theta) const {
  double r = 0.5 * o_.a0;
  for (std::size_t i = 0; i < o_.a.size(); ++i) {
    const double w = 2.0 * std::numbers::pi * static_cast<double>(i + 1) * theta;
    r += o_.a[i] * std::cos(w) + o_.b[i] * std::sin(w);
  }
  return r;
}

double FourierWing::area() const {
  double sum = 0.25 * o_.a0 * o_.a0;
  for (std::size_t i = 0; i < o_.a.size(); ++i) sum += 0.5 * (o_.a[i] * o_.a[i] + o_.b[i] * o_.b[i]);
  return std::numbers::pi * sum;
}

double FourierWing::chi(const Vec3& xw, const DrawScale& s) const {
  const double h = s.h;
  const double theta = (std::atan2(xw[1] - o_.yc, xw[0] - o_.xc) + std::numbers::pi) / (2.0 * std::numbers::pi);
  const double R = std::hypot(xw[0] - o_.xc, xw[1] - o_.yc);
  // Outside the outline's smoothing layer the in-plane step is 0 or 1 whatever R0(θ) is within
  // its bin's bounds: only the layer's points evaluate the harmonics.
  const WingRadiusBounds::Bin& b = bounds_->at(theta);
  if (R >= b.hi + h) return 0.0;
  const double in_plane = R <= b.lo - h ? 1.0 : penal::smooth_step(R, radius(theta), h);
  return in_plane * penal::smooth_step(std::abs(xw[2]), 0.5 * s.wing_thickness, h);
}

}  // namespace wingbeat::insect

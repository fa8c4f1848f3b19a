#pragma once
/// \file fourier_wing.hpp
/// FLUSI's Fourier wings (wings_geometry.f90, draw_wing_fourier): the outline in polar form
/// R0(θ) = a0/2 + Σ a_i cos(2π i θ) + b_i sin(2π i θ) about a centre (xc, yc) of the wing plane,
/// θ = (atan2(y − yc, x − xc) + π)/(2π) ∈ [0, 1], a flat plate of the run's thickness. The
/// bumblebee's, the fruit fly's (drosophila, drosophila_maeda) are such wings; their coefficients
/// live with their insect (bumblebee.cpp, drosophila.cpp).
///
/// FLUSI evaluates R0 from a table of 25000 samples by linear interpolation; this evaluates the
/// series itself (the two differ by < 1e-6 R on the bee's outline, far inside FLUSI's judges).

#include <vector>

#include "insect/shapes.hpp"

namespace wingbeat::insect {

struct FourierOutline {
  double a0 = 0.0;
  std::vector<double> a, b;
  double xc = 0.0, yc = 0.0;
};

/// Bounds of an outline's radius over bins of θ: lo <= R0(θ) <= hi for every θ in a bin (from 9
/// samples per bin and the bound Σ 2π i (|a_i| + |b_i|) on |dR0/dθ| between them, widened by
/// 1e-12). A point clearly outside or inside the outline's smoothing layer then needs no
/// evaluation of the harmonics.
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

class FourierWing : public WingShape {
 public:
  FourierWing(std::string name, FourierOutline outline);
  std::string name() const override { return name_; }
  double chi(const Vec3& x_wing, const DrawScale& s) const override;
  /// From 3600 samples of the outline, widened by 1e-3 (far more than the sampling can miss).
  WingBox box() const override { return box_; }
  /// The largest distance of the sampled outline from the hinge (the bee's: 1.0003 R).
  double span() const override { return span_; }

  double radius(double theta) const;
  /// The area inside the outline, ½ ∫ R0(θ)² dθ over the full turn: exact from the coefficients,
  /// π (a0²/4 + ½ Σ (a_i² + b_i²)).
  double area() const;
  const WingRadiusBounds& bounds() const { return *bounds_; }
  const FourierOutline& outline() const { return o_; }

 private:
  std::string name_;
  FourierOutline o_;
  std::shared_ptr<const WingRadiusBounds> bounds_;
  WingBox box_{};
  double span_ = 0.0;
};

}  // namespace wingbeat::insect

#pragma once
/// \file smooth_step.hpp
/// FLUSI's cosine smooth step (MODEL.md §3.1): 1 inside (x <= t − h), 0 outside (x >= t + h),
/// ½(1 + cos((x − t + h) π / (2h))) across the 2h-wide transition, ½ on the surface x = t.
/// h = 0 gives the sharp step (1 for x < t, ½ at x = t, 0 for x > t).

#include <cmath>
#include <numbers>

namespace wingbeat::penal {

inline double smooth_step(double x, double t, double h) {
  if (h <= 0.0) return x < t ? 1.0 : (x > t ? 0.0 : 0.5);
  if (x <= t - h) return 1.0;
  if (x >= t + h) return 0.0;
  return 0.5 * (1.0 + std::cos((x - t + h) * std::numbers::pi / (2.0 * h)));
}

/// x − c mapped into [−L/2, L/2): the shortest periodic separation.
inline double periodic_offset(double x, double c, double L) {
  double d = std::fmod(x - c, L);
  if (d < -0.5 * L) d += L;
  if (d >= 0.5 * L) d -= L;
  return d;
}

}  // namespace wingbeat::penal

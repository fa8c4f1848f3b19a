#pragma once
/// \file dealias.hpp
/// FLUSI's ellipsoidal 2/3 rule in integer wavenumbers: a mode is removed when
/// (mx/tx)² + (my/ty)² + (mz/tz)² >= 1 with t = (2/3)(n/2 − 1) per direction (MODEL.md §6.4).
/// Stored as three 1-D tables of (m/t)², so testing a mode costs two additions.

#include <array>
#include <optional>
#include <vector>

#include "fft/field.hpp"
#include "fft/pruned_transform.hpp"
#include "grid/grid.hpp"

namespace wingbeat::ops {

class DealiasMask {
 public:
  /// enabled = false keeps every mode (FLUSI's iDealias = 0).
  DealiasMask(const grid::Grid& g, bool enabled = true);

  /// (m/t)² along spectral dim d (0, 1, 2 = kx) for local index j; 0 when disabled.
  double q(int d, int j) const { return q_[d][j]; }
  const std::vector<double>& q(int d) const { return q_[d]; }
  /// (m/t)² for integer mode number m along grid axis a (the same numbers as q(d, j)).
  double q_mode(grid::Axis a, int m) const;
  static bool keeps(double q_sum) { return q_sum < 1.0; }
  bool enabled() const { return enabled_; }
  /// The smallest box of modes holding every kept mode (what a pruned transform may keep);
  /// none when disabled.
  std::optional<fft::SpectralBox> box() const;

  /// Zeroes the removed modes of a spectral field, in place.
  void apply(fft::Field& f) const;
  void apply(fft::VectorField& v) const;

 private:
  const grid::Grid& g_;
  bool enabled_;
  std::array<std::vector<double>, 3> q_;
};

/// The box of DealiasMask(g, enabled).box() without building the mask (for wiring transforms).
std::optional<fft::SpectralBox> dealias_box(const grid::Grid& g, bool enabled = true);

}  // namespace wingbeat::ops

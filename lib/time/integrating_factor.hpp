#pragma once
/// \file integrating_factor.hpp
/// The exact viscous factor E(dt) = exp(−ν|k|² dt) of the AB2 scheme, with the 2/3 dealiasing
/// folded in (E = 0 on removed modes, MODEL.md §6.4). Since exp(−ν(kx²+ky²+kz²)dt) is a product
/// of three 1-D factors, only three short tables are stored, never a 3-D array.

#include <array>
#include <vector>

#include "grid/grid.hpp"
#include "operators/dealias.hpp"

namespace wingbeat::time {

class IntegratingFactor {
 public:
  IntegratingFactor(const grid::Grid& g, const ops::DealiasMask& dealias, double nu);

  /// Recomputes the tables for step dt (cheap: O(nx + ny + nz)). No-op if dt is unchanged.
  void set_dt(double dt);
  double dt() const { return dt_; }

  /// Factor of the row (a, b) along spectral dims 0 and 1, and of kx index i.
  double row(int a, int b) const { return e_[0][a] * e_[1][b]; }
  double x(int i) const { return e_[2][i]; }
  /// Dealias sum of the row; a mode is kept when row_q + q_x(i) < 1.
  double row_q(int a, int b) const { return dealias_->q(0, a) + dealias_->q(1, b); }
  const std::vector<double>& q_x() const { return dealias_->q(2); }
  const std::vector<double>& x_table() const { return e_[2]; }

  /// The full factor of one mode (E = 0 where dealiased).
  double mode(int a, int b, int i) const {
    return ops::DealiasMask::keeps(row_q(a, b) + dealias_->q(2, i)) ? row(a, b) * x(i) : 0.0;
  }

 private:
  // Pointers, not references, so two factors can be swapped (now <-> previous step).
  const grid::Grid* g_;
  const ops::DealiasMask* dealias_;
  double nu_;
  double dt_ = -1.0;
  std::array<std::vector<double>, 3> e_;
};

}  // namespace wingbeat::time

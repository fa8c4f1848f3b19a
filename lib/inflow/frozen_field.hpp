#pragma once
/// \file frozen_field.hpp
/// A frozen turbulent velocity field u′ for the inlet (MODEL.md §6.6, FLUSI's
/// init_turbulent_inlet): nx_t columns along x with the run's spacing in y (its length
/// xl_t = yl nx_t / ny, FLUSI's rule), the run's ny rows and, on each rank, only the z planes
/// that rank owns — the field is read once and held as that slab, never re-read.

#include <array>
#include <vector>

namespace wingbeat::inflow {

class FrozenField {
 public:
  /// values[c] (component c = x, y, z): the rank's z planes in C order (z_count, ny, nx);
  /// length: the field's extent along x. Throws std::invalid_argument on inconsistent sizes.
  FrozenField(int nx, double length, int ny, int z_count, std::array<std::vector<double>, 3> values);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int z_count() const { return z_count_; }
  double length() const { return length_; }
  double spacing() const { return length_ / nx_; }

  /// Multiplies u′ by s (FLUSI's [TurbulentInlet] rescale).
  void scale(double s);
  /// max |u′| over this rank's points (the caller reduces over ranks).
  double local_max_magnitude() const;

  /// Linear interpolation along x between the columns that bracket x (taken periodically in
  /// [0, length)), FLUSI's weights: u′(x) = C1 u′_i1 + C2 u′_i2.
  struct Columns {
    int i1 = 0, i2 = 0;
    double c1 = 1.0, c2 = 0.0;
  };
  Columns columns_at(double x) const;
  double value(int component, const Columns& at, int y, int z_local) const {
    const auto& v = values_[component];
    const std::size_t row = (static_cast<std::size_t>(z_local) * ny_ + y) * nx_;
    return at.c1 * v[row + at.i1] + at.c2 * v[row + at.i2];
  }

 private:
  int nx_, ny_, z_count_;
  double length_;
  std::array<std::vector<double>, 3> values_;
};

}  // namespace wingbeat::inflow

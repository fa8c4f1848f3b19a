#include "inflow/frozen_field.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace wingbeat::inflow {

FrozenField::FrozenField(int nx, double length, int ny, int z_count, std::array<std::vector<double>, 3> values)
    : nx_(nx), ny_(ny), z_count_(z_count), length_(length), values_(std::move(values)) {
  if (nx < 2 || ny < 1 || z_count < 0 || !(length > 0.0))
    throw std::invalid_argument("frozen field: needs nx >= 2, ny >= 1 and a positive length");
  const std::size_t want = static_cast<std::size_t>(nx) * ny * z_count;
  for (const auto& v : values_)
    if (v.size() != want)
      throw std::invalid_argument("frozen field: " + std::to_string(v.size()) + " values for " + std::to_string(want) + " points");
}

void FrozenField::scale(double s) {
  for (auto& v : values_)
    for (double& x : v) x *= s;
}

double FrozenField::local_max_magnitude() const {
  double m = 0.0;
  for (std::size_t p = 0; p < values_[0].size(); ++p)
    m = std::max(m, std::sqrt(values_[0][p] * values_[0][p] + values_[1][p] * values_[1][p] + values_[2][p] * values_[2][p]));
  return m;
}

FrozenField::Columns FrozenField::columns_at(double x) const {
  x -= length_ * std::floor(x / length_);  // into [0, length); may round to length itself
  const double h = spacing();
  Columns c;
  const double s = x / h;
  int i1 = static_cast<int>(std::floor(s));
  c.c2 = s - i1;  // FLUSI's C2 = (x − i1 h)/h, C1 = (i2 h − x)/h = 1 − C2
  c.c1 = 1.0 - c.c2;
  i1 %= nx_;
  c.i1 = i1;
  c.i2 = (i1 + 1) % nx_;
  return c;
}

}  // namespace wingbeat::inflow

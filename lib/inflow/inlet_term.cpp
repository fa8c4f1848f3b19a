#include "inflow/inlet_term.hpp"

#include <cstdio>
#include <stdexcept>

namespace wingbeat::inflow {

TurbulentInlet::TurbulentInlet(const grid::Grid& g, penal::MaskRegion& region, FrozenField field,
                               std::array<double, 3> mean_flow, double start_time)
    : g_(g), region_(region), field_(std::move(field)), mean_flow_(mean_flow), time_(start_time) {
  if (field_.ny() != g.n(grid::Y) || field_.z_count() != g.z_count())
    throw std::invalid_argument("turbulent inlet: the frozen field's rows and planes are not the grid's");
}

std::string TurbulentInlet::name() const {
  char s[200];
  std::snprintf(s, sizeof s, "turbulent inlet: %d columns, frozen field of %d x %d x %d (x length %.4g), carried at U = %.4g",
                region_.extent()[0], field_.nx(), field_.ny(), g_.n(grid::Z), field_.length(), mean_flow_[0]);
  return s;
}

void TurbulentInlet::before_rhs(double t) {
  const double s = shift(t), dx = g_.spacing(grid::X);
  const int z0 = g_.z_begin(), first = region_.start()[0];
  // The interpolation weights depend on the grid column only: once per column, not per point.
  columns_.resize(static_cast<std::size_t>(region_.extent()[0]));
  for (std::size_t c = 0; c < columns_.size(); ++c)
    columns_[c] = field_.columns_at((first + static_cast<int>(c)) * dx - s);
  region_.for_each_point([&](std::size_t k, std::size_t, int i, int y, int kz) {
    const FrozenField::Columns& at = columns_[static_cast<std::size_t>(i - first)];
    const int z = kz - z0;
    region_.set_point(k, 1.0,
                      {mean_flow_[0] + field_.value(0, at, y, z), mean_flow_[1] + field_.value(1, at, y, z),
                       mean_flow_[2] + field_.value(2, at, y, z)},
                      0);
  });
}

void TurbulentInlet::after_step(fft::VectorField&, double t) {
  shift_ = shift(t);
  time_ = t;
}

void TurbulentInlet::restore_state(const std::vector<double>& values) {
  if (values.size() != 2)
    throw std::invalid_argument("turbulent_inlet state: expected 2 values (shift, time), got " + std::to_string(values.size()));
  shift_ = values[0], time_ = values[1];
}

}  // namespace wingbeat::inflow

#pragma once
// Helpers that fill fields with analytic functions for the unit tests.
#include <cmath>
#include <functional>
#include <numbers>

#include "fft/field.hpp"
#include "grid/grid.hpp"
#include "operators/spectral_loop.hpp"

namespace wingbeat::test_fields {

inline constexpr double tau = 2.0 * std::numbers::pi;

/// f(x, y, z) at every local point, coordinates x_i = i L/n.
inline void fill(const grid::Grid& g, fft::Field& f, const std::function<double(double, double, double)>& fn) {
  f.fill_zero();
  const double dx = g.spacing(grid::X), dy = g.spacing(grid::Y), dz = g.spacing(grid::Z);
  for (int z = 0; z < g.z_count(); ++z)
    for (int y = 0; y < g.n(grid::Y); ++y)
      for (int x = 0; x < g.n(grid::X); ++x)
        f.real()[g.physical_index(z, y, x)] = fn(x * dx, y * dy, (g.z_begin() + z) * dz);
}

/// max over the whole box of |f − fn|.
inline double max_error(const grid::Grid& g, const fft::Field& f,
                        const std::function<double(double, double, double)>& fn) {
  const double dx = g.spacing(grid::X), dy = g.spacing(grid::Y), dz = g.spacing(grid::Z);
  double m = 0.0;
  for (int z = 0; z < g.z_count(); ++z)
    for (int y = 0; y < g.n(grid::Y); ++y)
      for (int x = 0; x < g.n(grid::X); ++x)
        m = std::max(m, std::abs(f.real()[g.physical_index(z, y, x)] -
                                 fn(x * dx, y * dy, (g.z_begin() + z) * dz)));
  MPI_Allreduce(MPI_IN_PLACE, &m, 1, MPI_DOUBLE, MPI_MAX, g.comm());
  return m;
}

}  // namespace wingbeat::test_fields

#pragma once
/// \file spectral_loop.hpp
/// The one loop over the local spectral modes that every spectral operator uses: rows of
/// constant (ky, kz) along kx, parallel over rows with OpenMP. Callers write the kx loop
/// themselves so it vectorizes.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdlib>
#include <vector>

#include "fft/pruned_transform.hpp"
#include "grid/grid.hpp"

namespace wingbeat::ops {

/// One row of spectral modes: fixed (ky, kz), kx = grid.k(2)[i] for i in [0, nkx).
struct SpectralRow {
  std::size_t offset;  ///< spectral index of the mode kx = 0 of this row
  int a, b;            ///< local indices along spectral dims 0 and 1
  double ky, kz;       ///< derivative wavenumbers (Nyquist -> 0)
  double ky2, kz2;     ///< squared wavenumbers (Nyquist kept)
  int my, mz;          ///< integer mode numbers
  /// Its place in the BoxRows list a loop over box rows walks (0 in loops over all rows):
  /// storage that keeps the box's rows only (the solver's history) puts it at box × nk.
  std::size_t box = 0;
};

/// The row (a, b) of the local spectral slab.
inline SpectralRow spectral_row(const grid::Grid& g, int a, int b) {
  SpectralRow r{g.spectral_index(a, b, 0), a, b, 0, 0, 0, 0, 0, 0, 0};
  const int ya = g.order() == grid::SpectralOrder::transposed ? 0 : 1;  // spectral dim of y
  const int yi = ya == 0 ? a : b, zi = ya == 0 ? b : a;
  r.ky = g.k(ya)[yi], r.ky2 = g.k2(ya)[yi], r.my = g.m(ya)[yi];
  r.kz = g.k(1 - ya)[zi], r.kz2 = g.k2(1 - ya)[zi], r.mz = g.m(1 - ya)[zi];
  return r;
}

template <class RowFunction>
void for_each_row(const grid::Grid& g, RowFunction&& f) {
  const int n0 = g.s0_count(), n1 = g.s1_count();
#pragma omp parallel for collapse(2) schedule(static)
  for (int a = 0; a < n0; ++a)
    for (int b = 0; b < n1; ++b) f(spectral_row(g, a, b));
}

/// The local rows (a, b) whose (m_y, m_z) lie in a truncation box, and how many kx modes of
/// each the box keeps: the only modes a pruned solver reads or writes (all rows and nkx
/// without a box).
struct BoxRows {
  std::vector<std::array<int, 2>> rows;
  int nk = 0;
  /// Modes of a store that holds these rows only (row.box × nk + i).
  std::size_t modes() const { return rows.size() * static_cast<std::size_t>(nk); }
};

inline BoxRows box_rows(const grid::Grid& g, const fft::SpectralBox* box) {
  BoxRows r;
  r.nk = box ? box->kx_count : g.nkx();
  for (int a = 0; a < g.s0_count(); ++a)
    for (int b = 0; b < g.s1_count(); ++b) {
      const SpectralRow row = spectral_row(g, a, b);
      if (!box || (std::abs(row.my) <= box->my_max && std::abs(row.mz) <= box->mz_max)) r.rows.push_back({a, b});
    }
  return r;
}

template <class RowFunction>
void for_each_row(const grid::Grid& g, const BoxRows& rows, RowFunction&& f) {
  const int n = static_cast<int>(rows.rows.size());
#pragma omp parallel for schedule(static)
  for (int j = 0; j < n; ++j) {
    SpectralRow r = spectral_row(g, rows.rows[j][0], rows.rows[j][1]);
    r.box = static_cast<std::size_t>(j);
    f(r);
  }
}

template <class RowFunction>
double sum_over_rows(const grid::Grid& g, const BoxRows& rows, RowFunction&& f) {
  const int n = static_cast<int>(rows.rows.size());
  double total = 0.0;
#pragma omp parallel for reduction(+ : total) schedule(static)
  for (int j = 0; j < n; ++j) {
    SpectralRow r = spectral_row(g, rows.rows[j][0], rows.rows[j][1]);
    r.box = static_cast<std::size_t>(j);
    total += f(r);
  }
  return total;
}

/// Σ over rows of f(row) (local to this rank; the caller reduces over MPI).
template <class RowFunction>
double sum_over_rows(const grid::Grid& g, RowFunction&& f) {
  const int n0 = g.s0_count(), n1 = g.s1_count();
  double total = 0.0;
#pragma omp parallel for collapse(2) reduction(+ : total) schedule(static)
  for (int a = 0; a < n0; ++a)
    for (int b = 0; b < n1; ++b) total += f(spectral_row(g, a, b));
  return total;
}

/// Weight of mode kx index i in sums over the full spectrum from the r2c half spectrum:
/// the planes kx = 0 and kx = nx/2 appear once, every other kx twice (its conjugate).
inline double half_spectrum_weight(int i, int nx) { return (i == 0 || 2 * i == nx) ? 1.0 : 2.0; }

/// Loop over the local physical points (z_local, y, x < nx), skipping the r2c padding.
template <class PointFunction>
void for_each_point(const grid::Grid& g, PointFunction&& f) {
  const int nz = g.z_count(), ny = g.n(grid::Y), nx = g.n(grid::X);
#pragma omp parallel for collapse(2) schedule(static)
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y) {
      const std::size_t row = g.physical_index(z, y, 0);
      for (int x = 0; x < nx; ++x) f(row + x, x, y, z);
    }
}

/// Reduction over the local physical points of f(index) with op (+ or max), local to this rank.
enum class Reduce { sum, max };
template <Reduce op, class PointValue>
double reduce_points(const grid::Grid& g, PointValue&& f) {
  const int nz = g.z_count(), ny = g.n(grid::Y), nx = g.n(grid::X);
  double acc = 0.0;
  if constexpr (op == Reduce::sum) {
#pragma omp parallel for collapse(2) reduction(+ : acc) schedule(static)
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y) {
        const std::size_t row = g.physical_index(z, y, 0);
        for (int x = 0; x < nx; ++x) acc += f(row + x);
      }
  } else {
#pragma omp parallel for collapse(2) reduction(max : acc) schedule(static)
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y) {
        const std::size_t row = g.physical_index(z, y, 0);
        for (int x = 0; x < nx; ++x) acc = std::max(acc, f(row + x));
      }
  }
  return acc;
}

}  // namespace wingbeat::ops

#pragma once
/// \file grid.hpp
/// The periodic box: global sizes, lengths, spacings, the MPI slab ranges FFTW-MPI assigns to
/// this rank, and the wavenumbers of the local spectral modes. Geometry only: no fields.

#include <mpi.h>

#include <array>
#include <cstddef>
#include <vector>

namespace wingbeat::grid {

enum Axis : int { X = 0, Y = 1, Z = 2 };

/// How the spectral array is laid out. Physical arrays are always [z][y][x] (x contiguous,
/// slabs of z per rank). The r2c half dimension is x (kx = 0 .. nx/2), as in FLUSI.
/// Transposed: spectral [y][z][kx], slabs of y (FFTW_MPI_TRANSPOSED_OUT saves one global
/// transpose per transform). Natural: spectral [z][y][kx], slabs of z. Automatic picks what
/// benchmarks/RESULTS.md measured faster: natural on 1 rank (no transpose to skip, and the
/// local transpose costs ~20 %), transposed on several.
enum class SpectralOrder { automatic, transposed, natural };

/// A periodic box [0, L) in each direction with n points, x_i = i L/n.
struct Box {
  std::array<int, 3> n{};         ///< points per direction (nx, ny, nz)
  std::array<double, 3> length{}; ///< box lengths (xl, yl, zl)
};

/// Grid of one rank: global box plus the local slabs in physical and spectral space.
class Grid {
 public:
  /// Throws std::invalid_argument when the box or the rank count cannot work
  /// (odd nx, sizes < 4, a rank that would receive no slab).
  Grid(const Box& box, MPI_Comm comm, SpectralOrder order = SpectralOrder::automatic);

  const Box& box() const { return box_; }
  int n(Axis a) const { return box_.n[a]; }
  double length(Axis a) const { return box_.length[a]; }
  double spacing(Axis a) const { return box_.length[a] / box_.n[a]; }
  double min_spacing() const;
  double cell_volume() const { return spacing(X) * spacing(Y) * spacing(Z); }
  /// Total number of grid points N = nx ny nz (the forward FFT divides by it).
  std::size_t points() const;

  MPI_Comm comm() const { return comm_; }
  int rank() const { return rank_; }
  int ranks() const { return ranks_; }
  /// The resolved order (never automatic).
  SpectralOrder order() const { return order_; }

  // Physical slab: local z planes [z_begin, z_begin + z_count), each ny rows of padded_nx reals.
  int z_begin() const { return z_begin_; }
  int z_count() const { return z_count_; }
  /// Row length of a physical array: 2 (nx/2 + 1) reals; the tail is r2c padding, never data.
  int padded_nx() const { return 2 * (box_.n[X] / 2 + 1); }
  std::size_t physical_index(int z_local, int y, int x) const {
    return (static_cast<std::size_t>(z_local) * box_.n[Y] + y) * padded_nx() + x;
  }

  // Spectral slab: dims [s0][s1][kx]; s0 is distributed. spectral_axis(0/1) tells which of y, z.
  int nkx() const { return box_.n[X] / 2 + 1; }
  int s0_begin() const { return s0_begin_; }
  int s0_count() const { return s0_count_; }
  int s1_count() const { return order_ == SpectralOrder::transposed ? box_.n[Z] : box_.n[Y]; }
  Axis spectral_axis(int dim) const;
  std::size_t spectral_index(int a, int b, int i) const {
    return (static_cast<std::size_t>(a) * s1_count() + b) * nkx() + i;
  }
  std::size_t spectral_size() const {
    return static_cast<std::size_t>(s0_count_) * s1_count() * nkx();
  }

  /// Complex numbers each distributed field must hold (FFTW-MPI may need more than the slab).
  std::size_t alloc_complex() const { return alloc_complex_; }

  /// Signed integer mode number m in [-n/2, n/2) of global index j along axis a.
  static int mode_number(int j, int n) { return j < n / 2 ? j : j - n; }

  // Wavenumbers of the local spectral modes along each spectral dim (0, 1, 2 = kx):
  /// derivative wavenumber 2 pi m / L, with the Nyquist mode set to 0 (odd derivatives of a
  /// real field must stay real), and k^2 with the Nyquist mode kept (damping, Laplacian).
  const std::vector<double>& k(int dim) const { return k_[dim]; }
  const std::vector<double>& k2(int dim) const { return k2_[dim]; }
  const std::vector<int>& m(int dim) const { return m_[dim]; }

 private:
  Box box_;
  MPI_Comm comm_;
  int rank_ = 0, ranks_ = 1;
  SpectralOrder order_;
  int z_begin_ = 0, z_count_ = 0;
  int s0_begin_ = 0, s0_count_ = 0;
  std::size_t alloc_complex_ = 0;
  std::array<std::vector<double>, 3> k_, k2_;
  std::array<std::vector<int>, 3> m_;
};

}  // namespace wingbeat::grid

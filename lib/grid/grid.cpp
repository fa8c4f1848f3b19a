#include "grid/grid.hpp"

#include <fftw3-mpi.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace wingbeat::grid {

namespace {

void check_box(const Box& box) {
  const char* names[] = {"nx", "ny", "nz"};
  for (int a = 0; a < 3; ++a) {
    if (box.n[a] < 4)
      throw std::invalid_argument(std::string(names[a]) + " = " + std::to_string(box.n[a]) +
                                  " is too small (allowed: >= 4)");
    if (!(box.length[a] > 0.0) || !std::isfinite(box.length[a]))
      throw std::invalid_argument("box length " + std::string(1, "xyz"[a]) + "l = " +
                                  std::to_string(box.length[a]) + " must be finite and > 0");
  }
  if (box.n[X] % 2 != 0)
    throw std::invalid_argument("nx = " + std::to_string(box.n[X]) +
                                " must be even (real-to-complex half spectrum)");
}

}  // namespace

Grid::Grid(const Box& box, MPI_Comm comm, SpectralOrder order) : box_(box), comm_(comm), order_(order) {
  check_box(box);
  MPI_Comm_rank(comm, &rank_);
  MPI_Comm_size(comm, &ranks_);
  if (order_ == SpectralOrder::automatic)
    order_ = ranks_ > 1 ? SpectralOrder::transposed : SpectralOrder::natural;

  // FFTW's row-major dims are (n0, n1, n2) = (nz, ny, nx): x is contiguous, z is distributed.
  const ptrdiff_t n0 = box.n[Z], n1 = box.n[Y], nh = box.n[X] / 2 + 1;
  ptrdiff_t local_n0 = 0, local_0_start = 0, local_n1 = 0, local_1_start = 0;
  const ptrdiff_t dims[3] = {n0, n1, nh};
  if (order_ == SpectralOrder::transposed) {
    alloc_complex_ = fftw_mpi_local_size_many_transposed(3, dims, 1, FFTW_MPI_DEFAULT_BLOCK,
                                                         FFTW_MPI_DEFAULT_BLOCK, comm, &local_n0,
                                                         &local_0_start, &local_n1, &local_1_start);
    s0_begin_ = static_cast<int>(local_1_start);
    s0_count_ = static_cast<int>(local_n1);
  } else {
    alloc_complex_ = fftw_mpi_local_size_many(3, dims, 1, FFTW_MPI_DEFAULT_BLOCK, comm, &local_n0,
                                              &local_0_start);
    s0_begin_ = static_cast<int>(local_0_start);
    s0_count_ = static_cast<int>(local_n0);
  }
  z_begin_ = static_cast<int>(local_0_start);
  z_count_ = static_cast<int>(local_n0);

  int empty = (z_count_ == 0 || s0_count_ == 0) ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &empty, 1, MPI_INT, MPI_MAX, comm);
  if (empty)
    throw std::invalid_argument(
        "the slab decomposition gives a rank no data: " + std::to_string(ranks_) +
        " ranks need nz >= ranks and " + std::string(order_ == SpectralOrder::transposed ? "ny" : "nz") +
        " >= ranks (nx ny nz = " + std::to_string(box.n[X]) + " " + std::to_string(box.n[Y]) + " " +
        std::to_string(box.n[Z]) + "); use at most " +
        std::to_string(std::min(box.n[Y], box.n[Z])) + " ranks, ideally a divisor of ny and nz");

  // Wavenumber tables of the local spectral modes.
  const int counts[3] = {s0_count_, s1_count(), nkx()};
  const int begins[3] = {s0_begin_, 0, 0};
  for (int d = 0; d < 3; ++d) {
    const Axis a = spectral_axis(d);
    const int n = box.n[a];
    const double dk = 2.0 * std::numbers::pi / box.length[a];
    k_[d].resize(counts[d]);
    k2_[d].resize(counts[d]);
    m_[d].resize(counts[d]);
    for (int j = 0; j < counts[d]; ++j) {
      const int m = mode_number(begins[d] + j, n);
      m_[d][j] = (a == X) ? begins[d] + j : m;  // kx runs 0..nx/2, Nyquist included as +nx/2
      const double kk = dk * m_[d][j];
      k2_[d][j] = kk * kk;
      k_[d][j] = (std::abs(m_[d][j]) == n / 2) ? 0.0 : kk;
    }
  }
}

Axis Grid::spectral_axis(int dim) const {
  if (dim == 2) return X;
  const bool transposed = order_ == SpectralOrder::transposed;
  if (dim == 0) return transposed ? Y : Z;
  return transposed ? Z : Y;
}

double Grid::min_spacing() const { return std::min({spacing(X), spacing(Y), spacing(Z)}); }

std::size_t Grid::points() const {
  return static_cast<std::size_t>(box_.n[X]) * box_.n[Y] * box_.n[Z];
}

}  // namespace wingbeat::grid

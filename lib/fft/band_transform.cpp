#include "fft/band_transform.hpp"

#include <fftw3.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "fft/runtime.hpp"

namespace wingbeat::fft {

namespace {

fftw_complex* fc(Complex* p) { return reinterpret_cast<fftw_complex*>(p); }

/// In-place forward c2c of length n along stride L, for L adjacent columns (FFTW_ESTIMATE: the
/// arrays hold data, and these transforms are small). Executed on other arrays of the same
/// alignment (all from fftw_malloc, blocks a multiple of 64 bytes apart).
fftw_plan plan_columns(Complex* data, int n, int L) {
  if (L == 0) return nullptr;
  const int dims[1] = {n};
  fftw_plan_with_nthreads(1);
  fftw_plan p = fftw_plan_many_dft(1, dims, L, fc(data), nullptr, L, 1, fc(data), nullptr, L, 1, FFTW_FORWARD, FFTW_ESTIMATE);
  fftw_plan_with_nthreads(plan_threads());
  if (p == nullptr) throw std::runtime_error("FFTW could not plan the sponge band's transform");
  return p;
}

Complex* allocate(std::size_t n) {
  auto* p = static_cast<Complex*>(fftw_malloc(std::max<std::size_t>(n, 1) * sizeof(Complex)));
  if (p == nullptr) throw std::bad_alloc();
  std::fill(p, p + n, Complex{0.0, 0.0});
  return p;
}

}  // namespace

BandTransform::BandTransform(const grid::Grid& g, std::vector<int> band_x, const SpectralBox& box, int fields)
    : g_(g), band_x_(std::move(band_x)), box_(box), fields_(fields), L_(static_cast<int>(band_x_.size())) {
  const bool natural = g.order() == grid::SpectralOrder::natural;
  if (natural && g.ranks() > 1)
    throw std::invalid_argument("the band transform needs the transposed spectral order on several ranks");
  const int nx = g.n(grid::X), ny = g.n(grid::Y), nz = g.n(grid::Z), ranks = g.ranks(), me = g.rank();
  for (int x : band_x_)
    if (x < 0 || x >= nx) throw std::invalid_argument("band plane outside the grid");

  std::vector<int> keeps(ny, 0);
  for (int y = 0; y < ny; ++y)
    if (std::abs(grid::Grid::mode_number(y, ny)) <= box.my_max) keeps[y] = 1, kept_y_.push_back(y);
  // Transposed: the kept local rows of the y slab; natural (one rank): every kept y.
  std::vector<int> kept_index(natural ? 0 : g.s0_count(), -1);
  for (int a = 0; a < static_cast<int>(kept_index.size()); ++a)
    if (keeps[g.s0_begin() + a]) kept_index[a] = kept_local_++;
  if (natural) kept_local_ = static_cast<int>(kept_y_.size());

  const int mine[4] = {g.z_begin(), g.z_count(), g.s0_begin(), g.s0_count()};
  std::vector<int> all(4 * ranks);
  MPI_Allgather(mine, 4, MPI_INT, all.data(), 4, MPI_INT, g.comm());
  z_begin_.resize(ranks), z_count_.resize(ranks), kept_per_rank_.assign(ranks, 0), kept_before_rank_.assign(ranks, 0);
  for (int r = 0; r < ranks; ++r) {
    z_begin_[r] = all[4 * r], z_count_[r] = all[4 * r + 1];
    if (natural) {
      kept_per_rank_[r] = kept_local_;
      continue;
    }
    for (int a = 0; a < all[4 * r + 3]; ++a) kept_per_rank_[r] += keeps[all[4 * r + 2] + a];
    if (r > 0) kept_before_rank_[r] = kept_before_rank_[r - 1] + kept_per_rank_[r - 1];
  }
  kept_rank_.resize(kept_y_.size());
  for (int r = 0; r < ranks; ++r)
    for (int j = 0; j < kept_per_rank_[r]; ++j) kept_rank_[kept_before_rank_[r] + j] = r;
  if (natural) kept_a_ = kept_y_;
  for (int a = 0; a < static_cast<int>(kept_index.size()); ++a)
    if (kept_index[a] >= 0) kept_a_.push_back(a);
  // gather() writes this rank's own rows in place: no block for it in the exchange.
  NodeExchange::Layout blocks;
  for (int r = 0; r < ranks; ++r) {
    const std::size_t peer = r == me ? 0 : 1;
    blocks.send.push_back(peer * fields * kept_per_rank_[r] * z_count_[me] * L_);
    blocks.recv.push_back(peer * fields * kept_local_ * z_count_[r] * L_);
  }
  block_ = (static_cast<std::size_t>(nz) * L_ + 3) / 4 * 4;  // 64-byte steps: one alignment for every block
  rows_ = allocate(static_cast<std::size_t>(kept_local_) * fields * block_);
  planes_.resize(omp_get_max_threads());
  for (auto& plane : planes_) plane = allocate(static_cast<std::size_t>(ny) * L_);
  if (ranks > 1)
    exchange_ = std::make_unique<NodeExchange>(g.comm(), std::vector<NodeExchange::Layout>{blocks},
                                               NodeExchange::mode_from_environment());
  y_plan_ = plan_columns(planes_[0], ny, L_);
  z_plan_ = plan_columns(rows_, nz, L_);

  const int K = box.kx_count;
  tw_re_.resize(static_cast<std::size_t>(L_) * K), tw_im_.resize(static_cast<std::size_t>(L_) * K);
  for (int b = 0; b < L_; ++b)
    for (int k = 0; k < K; ++k) {
      // The phase from the integer product modulo nx: exact whatever the size of k x.
      const double theta = 2.0 * std::numbers::pi * static_cast<double>((static_cast<long>(k) * band_x_[b]) % nx) / nx;
      tw_re_[static_cast<std::size_t>(b) * K + k] = std::cos(theta);
      tw_im_[static_cast<std::size_t>(b) * K + k] = -std::sin(theta);
    }
}

BandTransform::~BandTransform() {
  if (y_plan_) fftw_destroy_plan(static_cast<fftw_plan>(y_plan_));
  if (z_plan_) fftw_destroy_plan(static_cast<fftw_plan>(z_plan_));
  fftw_free(rows_);
  for (Complex* plane : planes_) fftw_free(plane);
}

void BandTransform::gather(const Fill& fill) {
  const int ny = g_.n(grid::Y), nzl = g_.z_count(), ranks = g_.ranks(), L = L_;
  const int nkept = static_cast<int>(kept_y_.size()), me = g_.rank();
  const int planes = fields_ * nzl;
  std::vector<Complex*> out(ranks, nullptr);
  for (int r = 0; r < ranks; ++r)
    if (r != me) out[r] = exchange_->outgoing(0, r);
#pragma omp parallel for schedule(static)
  for (int p = 0; p < planes; ++p) {
    const int c = p / nzl, z = p % nzl;
    Complex* plane = planes_[omp_get_thread_num()];
    for (int y = 0; y < ny; ++y) fill(c, z, y, plane + static_cast<std::size_t>(y) * L);
    if (y_plan_) fftw_execute_dft(static_cast<fftw_plan>(y_plan_), fc(plane), fc(plane));
    for (int jg = 0; jg < nkept; ++jg) {
      const Complex* from = plane + static_cast<std::size_t>(kept_y_[jg]) * L;
      const int r = kept_rank_[jg];
      Complex* to;
      if (r == me) {  // this rank's own rows go where the z stage wants them, not through MPI
        to = rows_block(jg - kept_before_rank_[me], c) + static_cast<std::size_t>(z_begin_[me] + z) * L;
      } else {
        const int n = kept_per_rank_[r], j = jg - kept_before_rank_[r];
        to = out[r] + ((static_cast<std::size_t>(c) * n + j) * nzl + z) * L;
      }
      std::copy(from, from + L, to);
    }
  }
  if (ranks == 1) return;
  exchange_->exchange(0);
  for (int src = 0; src < ranks; ++src) {
    if (src == me) continue;  // already in place
    const int zc = z_count_[src], z_begin = z_begin_[src];
    const Complex* in = exchange_->incoming(0, src);
#pragma omp parallel for collapse(2) schedule(static)
    for (int c = 0; c < fields_; ++c)
      for (int j = 0; j < kept_local_; ++j)
        for (int z = 0; z < zc; ++z) {
          const Complex* from = in + ((static_cast<std::size_t>(c) * kept_local_ + j) * zc + z) * L;
          std::copy(from, from + L, rows_block(j, c) + static_cast<std::size_t>(z_begin + z) * L);
        }
  }
  exchange_->release();
}

void BandTransform::for_each_row(const std::function<void(int j, int a)>& visit) {
#pragma omp parallel for schedule(dynamic, 1)
  for (int j = 0; j < kept_local_; ++j) {
    for (int c = 0; c < fields_; ++c)
      if (z_plan_) fftw_execute_dft(static_cast<fftw_plan>(z_plan_), fc(rows_block(j, c)), fc(rows_block(j, c)));
    visit(j, kept_a_[j]);
  }
}

}  // namespace wingbeat::fft

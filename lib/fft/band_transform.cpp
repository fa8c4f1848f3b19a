#include "fft/band_transform.hpp"

#include <fftw3.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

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

BandTransform::BandTransform(const grid::Grid& g, std::vector<int> band_x, const SpectralBox& box, int fields,
                             const KxCount& kx_count)
    : g_(g), band_x_(std::move(band_x)), box_(box), fields_(fields), L_(static_cast<int>(band_x_.size())),
      natural_(g.order() == grid::SpectralOrder::natural) {
  if (natural_ && g.ranks() > 1)
    throw std::invalid_argument("the band transform needs the transposed spectral order on several ranks");
  const int nx = g.n(grid::X), ny = g.n(grid::Y), nz = g.n(grid::Z), ranks = g.ranks(), me = g.rank();
  for (int x : band_x_)
    if (x < 0 || x >= nx) throw std::invalid_argument("band plane outside the grid");
  const int K_box = box.kx_count;

  for (int z = 0; z < nz; ++z)
    if (std::abs(grid::Grid::mode_number(z, nz)) <= box.mz_max) box_z_.push_back(z);
  std::vector<char> keeps_y(ny, 0);
  for (int y = 0; y < ny; ++y) keeps_y[y] = std::abs(grid::Grid::mode_number(y, ny)) <= box.my_max;
  kx_.assign(static_cast<std::size_t>(ny) * nz, 0);
  for (int y = 0; y < ny; ++y)
    for (int z : box_z_)
      if (keeps_y[y]) kx_[static_cast<std::size_t>(y) * nz + z] = kx_count ? std::clamp(kx_count(y, z), 0, K_box) : K_box;
  for (int y = 0; y < ny; ++y)
    for (int z : box_z_)
      if (kx_[static_cast<std::size_t>(y) * nz + z] != kx_[static_cast<std::size_t>((ny - y) % ny) * nz + (nz - z) % nz])
        throw std::invalid_argument("band transform: the k_x counts differ between a row and its mirror");
  // The source rows: kept y on the k_y >= 0 side (0, the Nyquist row and the rows whose mirror is larger).
  for (int y = 0; y < ny; ++y)
    if (keeps_y[y] && y <= (ny - y) % ny) source_y_.push_back(y);

  const int mine[4] = {g.z_begin(), g.z_count(), g.s0_begin(), g.s0_count()};
  std::vector<int> all(4 * ranks);
  MPI_Allgather(mine, 4, MPI_INT, all.data(), 4, MPI_INT, g.comm());
  z_begin_.resize(ranks), z_count_.resize(ranks), s0_begin_.resize(ranks), s0_count_.resize(ranks);
  for (int r = 0; r < ranks; ++r)
    z_begin_[r] = all[4 * r], z_count_[r] = all[4 * r + 1], s0_begin_[r] = all[4 * r + 2], s0_count_[r] = all[4 * r + 3];
  // Dealt out in turn: a row's work (its modes) falls with |k_y|, so this balances the ranks.
  const int n_src = static_cast<int>(source_y_.size());
  sources_per_rank_.assign(ranks, 0), source_rank_.resize(n_src), source_local_.resize(n_src);
  std::vector<std::vector<int>> sources_of(ranks);
  for (int jg = 0; jg < n_src; ++jg) {
    const int r = jg % ranks;
    source_rank_[jg] = r, source_local_[jg] = sources_per_rank_[r]++;
    sources_of[r].push_back(jg);
  }
  my_sources_ = sources_of[me];
  sources_local_ = sources_per_rank_[me];

  // Where each source row's sums go: blocks for other ranks in the order (source, own, mirror),
  // which both sides walk the same way.
  std::vector<std::size_t> send(ranks, 0), recv(ranks, 0);
  for (int s = 0; s < ranks; ++s)
    for (int jg : sources_of[s]) {
      const int sy = source_y_[jg];
      std::array<Target, 2> t;
      for (int side = 0; side < 2; ++side) {
        const int y = side == 0 ? sy : (ny - sy) % ny;
        if (side == 1 && y == sy) break;  // its own mirror: its own sums cover it
        t[side].y = y, t[side].rank = owner_of_y(y);
        if (s == me && t[side].rank != me) t[side].at = send[t[side].rank], send[t[side].rank] += row_doubles(sy);
        if (s != me && t[side].rank == me) incoming_.push_back({s, sy, side == 1, recv[s]}), recv[s] += row_doubles(sy);
      }
      if (s == me) targets_.push_back(t);
    }

  NodeExchange::Layout rows, sums;
  for (int r = 0; r < ranks; ++r) {
    const std::size_t peer = r == me ? 0 : 1;  // gather() writes this rank's own rows in place
    rows.send.push_back(peer * fields * sources_per_rank_[r] * z_count_[me] * L_);
    rows.recv.push_back(peer * fields * sources_local_ * z_count_[r] * L_);
    sums.send.push_back(send[r] / 2), sums.recv.push_back(recv[r] / 2);  // complex numbers
  }
  block_ = (static_cast<std::size_t>(nz) * L_ + 3) / 4 * 4;  // 64-byte steps: one alignment for every block
  rows_ = allocate(static_cast<std::size_t>(std::max(sources_local_, 1)) * fields * block_);
  planes_.resize(omp_get_max_threads());
  for (auto& plane : planes_) plane = allocate(static_cast<std::size_t>(ny) * L_);
  if (ranks > 1)
    exchange_ = std::make_unique<NodeExchange>(g.comm(), std::vector<NodeExchange::Layout>{rows, sums},
                                               NodeExchange::mode_from_environment());
  out_.assign(ranks, nullptr);  // where gather_plane writes for each other rank
  for (int r = 0; r < ranks; ++r)
    if (r != me) out_[r] = exchange_->outgoing(0, r);
  y_plan_ = plan_columns(planes_[0], ny, L_);
  z_plan_ = plan_columns(rows_, nz, L_);

  // Rows padded to whole SIMD blocks (zeros beyond K_box): every block is summed alike.
  const int Kp = (K_box + kSumBlock - 1) / kSumBlock * kSumBlock;
  tw_re_.assign(static_cast<std::size_t>(L_) * Kp, 0.0), tw_im_.assign(static_cast<std::size_t>(L_) * Kp, 0.0);
  for (int b = 0; b < L_; ++b)
    for (int k = 0; k < K_box; ++k) {
      // The phase from the integer product modulo nx: exact whatever the size of k x.
      const double theta = 2.0 * std::numbers::pi * static_cast<double>((static_cast<long>(k) * band_x_[b]) % nx) / nx;
      tw_re_[static_cast<std::size_t>(b) * Kp + k] = std::cos(theta);
      tw_im_[static_cast<std::size_t>(b) * Kp + k] = -std::sin(theta);
    }
}

BandTransform::~BandTransform() {
  if (y_plan_) fftw_destroy_plan(static_cast<fftw_plan>(y_plan_));
  if (z_plan_) fftw_destroy_plan(static_cast<fftw_plan>(z_plan_));
  fftw_free(rows_);
  for (Complex* plane : planes_) fftw_free(plane);
}

int BandTransform::owner_of_y(int y) const {
  if (natural_) return 0;
  for (std::size_t r = 0; r < s0_begin_.size(); ++r)
    if (y >= s0_begin_[r] && y < s0_begin_[r] + s0_count_[r]) return static_cast<int>(r);
  throw std::logic_error("band transform: no rank owns spectral row " + std::to_string(y));
}

int BandTransform::local_y(int y) const { return natural_ ? y : y - g_.s0_begin(); }

std::size_t BandTransform::row_doubles(int source_y) const {
  std::size_t n = 0;
  for (int z : box_z_) n += 2 * static_cast<std::size_t>(fields_) * kx_[static_cast<std::size_t>(source_y) * g_.n(grid::Z) + z];
  return n;
}

void BandTransform::gather_plane(int c, int z, const Fill& fill) {
  const int ny = g_.n(grid::Y), nzl = g_.z_count(), L = L_, me = g_.rank();
  const int n_src = static_cast<int>(source_y_.size());
  Complex* plane = planes_[omp_get_thread_num()];
  for (int y = 0; y < ny; ++y) fill(c, z, y, plane + static_cast<std::size_t>(y) * L);
  if (y_plan_) fftw_execute_dft(static_cast<fftw_plan>(y_plan_), fc(plane), fc(plane));
  for (int jg = 0; jg < n_src; ++jg) {
    const Complex* from = plane + static_cast<std::size_t>(source_y_[jg]) * L;
    const int r = source_rank_[jg];
    Complex* to;
    if (r == me) {  // this rank's own rows go where the z stage wants them, not through MPI
      to = rows_block(source_local_[jg], c) + static_cast<std::size_t>(z_begin_[me] + z) * L;
    } else {
      const int n = sources_per_rank_[r], j = source_local_[jg];
      to = out_[r] + ((static_cast<std::size_t>(c) * n + j) * nzl + z) * L;
    }
    std::copy(from, from + L, to);
  }
}

void BandTransform::gather(const Fill& fill) {
  const int nzl = g_.z_count(), planes = fields_ * nzl;
#pragma omp parallel for schedule(static)
  for (int p = 0; p < planes; ++p) gather_plane(p / nzl, p % nzl, fill);
  send();
}

void BandTransform::send() {
  const int ranks = g_.ranks(), me = g_.rank(), L = L_;
  if (ranks == 1) return;
  exchange_->exchange(0);
  for (int src = 0; src < ranks; ++src) {
    if (src == me) continue;  // already in place
    const int zc = z_count_[src], z_begin = z_begin_[src];
    const Complex* in = exchange_->incoming(0, src);
#pragma omp parallel for collapse(2) schedule(static)
    for (int c = 0; c < fields_; ++c)
      for (int j = 0; j < sources_local_; ++j)
        for (int z = 0; z < zc; ++z) {
          const Complex* from = in + ((static_cast<std::size_t>(c) * sources_local_ + j) * zc + z) * L;
          std::copy(from, from + L, rows_block(j, c) + static_cast<std::size_t>(z_begin + z) * L);
        }
  }
  exchange_->release();
}

void BandTransform::transform(const Visit& visit) {
  const int nz = g_.n(grid::Z), K_box = box_.kx_count, L = L_, F = fields_, ranks = g_.ranks(), me = g_.rank();
  const int Kp = (K_box + kSumBlock - 1) / kSumBlock * kSumBlock;
  std::vector<double*> out(ranks, nullptr);
  for (int r = 0; r < ranks; ++r)
    if (r != me) out[r] = reinterpret_cast<double*>(exchange_->outgoing(1, r));
  const double* twr = tw_re_.data();
  const double* twi = tw_im_.data();
#pragma omp parallel
  {
    // [own re, own im, mirror re, mirror im], each F × Kp: the visit's layout.
    std::vector<double> w(4 * static_cast<std::size_t>(F) * Kp);
#pragma omp for schedule(dynamic, 1)
    for (int j = 0; j < sources_local_; ++j) {
      for (int c = 0; c < F; ++c)
        if (z_plan_) fftw_execute_dft(static_cast<fftw_plan>(z_plan_), fc(rows_block(j, c)), fc(rows_block(j, c)));
      const int sy = source_y_[my_sources_[j]];
      const std::array<Target, 2>& t = targets_[j];
      std::array<std::size_t, 2> at{t[0].at, t[1].at};
      for (int z : box_z_) {
        const int K = kx_[static_cast<std::size_t>(sy) * nz + z];
        if (K == 0) continue;
        double *own_re = w.data(), *own_im = own_re + F * K, *mir_re = own_im + F * K, *mir_im = mir_re + F * K;
        for (int c = 0; c < F; ++c) {
          const Complex* gr = rows_block(j, c) + static_cast<std::size_t>(z) * L;
          // Blocks of k_x held in registers across the band: A = Σ G cos θ and C = −Σ G sin θ
          // (complex G), four multiply-adds per point and mode, which give both rows' modes.
          for (int i0 = 0; i0 < K; i0 += kSumBlock) {
            double ar[kSumBlock] = {}, ai[kSumBlock] = {}, cr[kSumBlock] = {}, ci[kSumBlock] = {};
            for (int b = 0; b < L; ++b) {
              const double* tr = twr + static_cast<std::size_t>(b) * Kp + i0;
              const double* ti = twi + static_cast<std::size_t>(b) * Kp + i0;
              const double gre = gr[b].real(), gim = gr[b].imag();
#pragma omp simd
              for (int q = 0; q < kSumBlock; ++q) {
                ar[q] = std::fma(gre, tr[q], ar[q]), ai[q] = std::fma(gim, tr[q], ai[q]);
                cr[q] = std::fma(gre, ti[q], cr[q]), ci[q] = std::fma(gim, ti[q], ci[q]);
              }
            }
            const int n = std::min(kSumBlock, K - i0);
            for (int q = 0; q < n; ++q) {
              const std::size_t i = static_cast<std::size_t>(c) * K + i0 + q;
              own_re[i] = ar[q] - ci[q], own_im[i] = ai[q] + cr[q];  // Σ G e^{−iθ}
              mir_re[i] = ar[q] + ci[q], mir_im[i] = cr[q] - ai[q];  // conj Σ G e^{+iθ}
            }
          }
        }
        for (int side = 0; side < 2 && t[side].y >= 0; ++side) {
          const double* re = side == 0 ? own_re : mir_re;
          const double* im = side == 0 ? own_im : mir_im;
          const int zt = side == 0 ? z : (nz - z) % nz;
          if (t[side].rank == me) {
            visit(local_y(t[side].y), zt, K, re, im);
          } else {
            double* to = out[t[side].rank] + at[side];
            std::copy(re, re + F * K, to);
            std::copy(im, im + F * K, to + F * K);
            at[side] += 2 * static_cast<std::size_t>(F) * K;
          }
        }
      }
    }
  }
  if (ranks == 1) return;
  exchange_->exchange(1);
  const int n_in = static_cast<int>(incoming_.size()), ny = g_.n(grid::Y);
#pragma omp parallel for schedule(dynamic, 1)
  for (int e = 0; e < n_in; ++e) {
    const Incoming& row = incoming_[e];
    const double* p = reinterpret_cast<const double*>(exchange_->incoming(1, row.src_rank)) + row.at;
    const int y = row.mirror ? (ny - row.source_y) % ny : row.source_y;
    for (int z : box_z_) {
      const int K = kx_[static_cast<std::size_t>(row.source_y) * nz + z];
      if (K == 0) continue;
      visit(local_y(y), row.mirror ? (nz - z) % nz : z, K, p, p + F * K);
      p += 2 * static_cast<std::size_t>(F) * K;
    }
  }
  exchange_->release();
}

}  // namespace wingbeat::fft

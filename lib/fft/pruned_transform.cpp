#include "fft/pruned_transform.hpp"

#include <fftw3.h>
#include <omp.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <stdexcept>

#include "fft/runtime.hpp"

namespace wingbeat::fft {

namespace {

fftw_complex* fc(Complex* p) { return reinterpret_cast<fftw_complex*>(p); }

/// FFTW's planner is not thread-safe and its plans must not spawn threads of their own here:
/// the stages run many 1-D plans in parallel from an OpenMP loop.
struct SingleThreadedPlanning {
  SingleThreadedPlanning() { fftw_plan_with_nthreads(1); }
  ~SingleThreadedPlanning() { fftw_plan_with_nthreads(plan_threads()); }
};

}  // namespace

SpectralBox SpectralBox::everything(const grid::Grid& g) {
  return {g.nkx(), g.n(grid::Y) / 2, g.n(grid::Z) / 2};
}

class PrunedTransform::LinePlan {
 public:
  using Maker = std::function<fftw_plan(Complex*)>;
  /// Plans at `scratch` and, where FFTW sees another alignment, at scratch + 1 complex.
  LinePlan(const Maker& make, Complex* scratch) {
    plans_[0] = make(scratch);
    align_[0] = fftw_alignment_of(reinterpret_cast<double*>(scratch));
    align_[1] = fftw_alignment_of(reinterpret_cast<double*>(scratch + 1));
    plans_[1] = align_[1] == align_[0] ? nullptr : make(scratch + 1);
    if (plans_[0] == nullptr || (align_[1] != align_[0] && plans_[1] == nullptr))
      throw std::runtime_error("FFTW could not plan a 1-D stage of the pruned transform");
  }
  ~LinePlan() {
    for (auto p : plans_)
      if (p) fftw_destroy_plan(p);
  }
  LinePlan(const LinePlan&) = delete;
  LinePlan& operator=(const LinePlan&) = delete;

  void c2c(Complex* p) const { fftw_execute_dft(pick(p), fc(p), fc(p)); }
  void r2c(Complex* p) const { fftw_execute_dft_r2c(pick(p), reinterpret_cast<double*>(p), fc(p)); }
  void c2r(Complex* p) const { fftw_execute_dft_c2r(pick(p), fc(p), reinterpret_cast<double*>(p)); }

 private:
  fftw_plan pick(Complex* p) const {
    const int a = fftw_alignment_of(reinterpret_cast<double*>(p));
    return a == align_[0] ? plans_[0] : plans_[1];
  }
  std::array<fftw_plan, 2> plans_{nullptr, nullptr};
  std::array<int, 2> align_{0, 0};
};

PrunedTransform::PrunedTransform(const grid::Grid& g, const SpectralBox& box, unsigned fftw_flags, bool prune)
    : g_(g), box_(box), prune_(prune), natural_(g.order() == grid::SpectralOrder::natural) {
  const int nx = g.n(grid::X), ny = g.n(grid::Y), nz = g.n(grid::Z), nk = g.nkx();
  const int ranks = g.ranks();
  if (natural_ && ranks > 1)
    throw std::invalid_argument("the pruned transform needs the transposed spectral order on several ranks");
  if (box.kx_count < 1 || box.kx_count > nk || box.my_max < 0 || box.mz_max < 0)
    throw std::invalid_argument("spectral box outside the grid's spectrum");

  const int K = box.kx_count;
  width_ = prune ? K : nk;
  blocks_.push_back({0, K});
  if (!prune && K < nk) blocks_.push_back({K, nk - K});
  keeps_y_.assign(ny, 0);
  for (int y = 0; y < ny; ++y) {
    const bool kept = !prune || std::abs(grid::Grid::mode_number(y, ny)) <= box.my_max;
    keeps_y_[y] = kept ? 1 : 0;
    if (kept) kept_y_.push_back(y);
  }
  for (int z = 0; z < nz && prune; ++z)
    if (std::abs(grid::Grid::mode_number(z, nz)) > box.mz_max) pruned_z_.push_back(z);

  // Every rank's slabs, for the transpose's counts.
  z_begin_.resize(ranks), z_count_.resize(ranks);
  std::vector<int> s0_begin(ranks), s0_count(ranks);
  const int mine[4] = {g.z_begin(), g.z_count(), g.s0_begin(), g.s0_count()};
  std::vector<int> all(4 * ranks);
  MPI_Allgather(mine, 4, MPI_INT, all.data(), 4, MPI_INT, g.comm());
  kept_per_rank_.assign(ranks, 0), kept_before_rank_.assign(ranks, 0);
  for (int r = 0; r < ranks; ++r) {
    z_begin_[r] = all[4 * r], z_count_[r] = all[4 * r + 1];
    s0_begin[r] = all[4 * r + 2], s0_count[r] = all[4 * r + 3];
    if (natural_) continue;
    for (int a = 0; a < s0_count[r]; ++a) kept_per_rank_[r] += keeps_y_[s0_begin[r] + a];
    if (r > 0) kept_before_rank_[r] = kept_before_rank_[r - 1] + kept_per_rank_[r - 1];
  }
  if (!natural_) {
    for (int a = 0; a < g.s0_count(); ++a)
      if (keeps_y_[g.s0_begin() + a]) local_kept_rows_.push_back(a);
    // Backward: rank p sends its kept rows x r's z planes to r; receives s's kept rows x its planes.
    const int me = g.rank();
    NodeExchange::Layout backward, forward;
    for (int r = 0; r < ranks; ++r) {
      backward.send.push_back(static_cast<std::size_t>(kept_per_rank_[me]) * z_count_[r] * width_);
      backward.recv.push_back(static_cast<std::size_t>(kept_per_rank_[r]) * z_count_[me] * width_);
    }
    forward.send = backward.recv, forward.recv = backward.send;
    exchange_ = std::make_unique<NodeExchange>(g.comm(), std::vector<NodeExchange::Layout>{backward, forward},
                                               NodeExchange::mode_from_environment());
  }

  // The 1-D plans, made on a scratch array (MEASURE overwrites what it plans on).
  SingleThreadedPlanning single;
  const std::size_t scratch_size = std::max<std::size_t>(g.alloc_complex(), static_cast<std::size_t>(nz) * ny * nk) + 2;
  Complex* scratch = static_cast<Complex*>(fftw_malloc(scratch_size * sizeof(Complex)));
  if (scratch == nullptr) throw std::bad_alloc();
  std::memset(static_cast<void*>(scratch), 0, scratch_size * sizeof(Complex));
  const unsigned flags = fftw_flags;
  try {
    const int n_x[1] = {nx}, n_y[1] = {ny}, n_z[1] = {nz};
    x_forward_ = std::make_unique<LinePlan>([&](Complex* p) {
      return fftw_plan_many_dft_r2c(1, n_x, ny, reinterpret_cast<double*>(p), nullptr, 1, 2 * nk, fc(p), nullptr, 1, nk, flags);
    }, scratch);
    x_backward_ = std::make_unique<LinePlan>([&](Complex* p) {
      return fftw_plan_many_dft_c2r(1, n_x, ny, fc(p), nullptr, 1, nk, reinterpret_cast<double*>(p), nullptr, 1, 2 * nk, flags);
    }, scratch);
    const int z_stride = natural_ ? ny * nk : nk;
    for (const Block& b : blocks_) {
      for (int sign : {FFTW_FORWARD, FFTW_BACKWARD}) {
        auto y_plan = std::make_unique<LinePlan>([&](Complex* p) {
          return fftw_plan_many_dft(1, n_y, b.count, fc(p), nullptr, nk, 1, fc(p), nullptr, nk, 1, sign, flags);
        }, scratch);
        auto z_plan = std::make_unique<LinePlan>([&](Complex* p) {
          return fftw_plan_many_dft(1, n_z, b.count, fc(p), nullptr, z_stride, 1, fc(p), nullptr, z_stride, 1, sign, flags);
        }, scratch);
        (sign == FFTW_FORWARD ? y_forward_ : y_backward_).push_back(std::move(y_plan));
        (sign == FFTW_FORWARD ? z_forward_ : z_backward_).push_back(std::move(z_plan));
      }
    }
  } catch (...) {
    fftw_free(scratch);
    throw;
  }
  fftw_free(scratch);
}

PrunedTransform::~PrunedTransform() = default;

void PrunedTransform::zero_outside_kept_rows(Complex* plane) const {
  // One plane [y][kx] of the physical slab's complex view: what the kept lines do not cover.
  if (!prune_) return;
  const int ny = g_.n(grid::Y), nk = g_.nkx(), K = width_;
  for (int y = 0; y < ny; ++y) {
    Complex* row = plane + static_cast<std::size_t>(y) * nk;
    std::fill(row + (keeps_y_[y] ? K : 0), row + nk, Complex{0.0, 0.0});
  }
}

void PrunedTransform::zero_pruned_rows(Field& f) const {
  // Transposed spectral slab [a][z][kx]: the rows of pruned y, entirely.
  if (!prune_) return;
  const int nz = g_.n(grid::Z), nk = g_.nkx(), n0 = g_.s0_count();
  const std::size_t row = static_cast<std::size_t>(nz) * nk;
  Complex* c = f.spectral();
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n0; ++a)
    if (!keeps_y_[g_.s0_begin() + a]) std::fill(c + a * row, c + (a + 1) * row, Complex{0.0, 0.0});
}

void PrunedTransform::zero_pruned_z(Field& f) const {
  // Natural order: the kept lines along z, entries |m_z| > mz_max. Zeroed after the forward z
  // stage (they are outside the box) and before the backward one (the input there is to be
  // ignored). The transposed path does this per row, inside its z-stage loops.
  if (!prune_ || pruned_z_.empty()) return;
  const int ny = g_.n(grid::Y), nk = g_.nkx(), K = width_;
  Complex* c = f.spectral();
  const int nrows = static_cast<int>(kept_y_.size()), nzp = static_cast<int>(pruned_z_.size());
#pragma omp parallel for collapse(2) schedule(static)
  for (int j = 0; j < nrows; ++j)
    for (int q = 0; q < nzp; ++q) {
      Complex* line = c + (static_cast<std::size_t>(pruned_z_[q]) * ny + kept_y_[j]) * nk;
      std::fill(line, line + K, Complex{0.0, 0.0});
    }
}

void PrunedTransform::forward(Field& f) const {
  const int ny = g_.n(grid::Y), nz = g_.n(grid::Z), nk = g_.nkx(), nzl = g_.z_count();
  Complex* c = f.spectral();
  const std::size_t plane = static_cast<std::size_t>(ny) * nk;
  const int nb = static_cast<int>(blocks_.size());
  if (natural_) {
    // x: every physical line; y: only the kept kx columns; then what the box drops is zeroed
    // while the plane is still in cache (the z stage below touches kept lines only).
#pragma omp parallel for schedule(static)
    for (int z = 0; z < nzl; ++z) {
      x_forward_->r2c(c + z * plane);
      for (int b = 0; b < nb; ++b) y_forward_[b]->c2c(c + z * plane + blocks_[b].begin);
      zero_outside_kept_rows(c + z * plane);
    }
    const int nkept = static_cast<int>(kept_y_.size());
#pragma omp parallel for collapse(2) schedule(static)
    for (int j = 0; j < nkept; ++j)
      for (int b = 0; b < nb; ++b) z_forward_[b]->c2c(c + static_cast<std::size_t>(kept_y_[j]) * nk + blocks_[b].begin);
    zero_pruned_z(f);
    return;
  }
  // Each plane is transformed along x and y and packed straight away, while it is in cache:
  // for rank r its kept y rows (in order) x my z planes, `width_` columns each.
  const int ranks = g_.ranks(), W = width_;
  std::vector<Complex*> out(ranks);
  for (int r = 0; r < ranks; ++r) out[r] = exchange_->outgoing(kForward, r);
#pragma omp parallel for schedule(static)
  for (int z = 0; z < nzl; ++z) {
    Complex* p = c + z * plane;
    x_forward_->r2c(p);
    for (int b = 0; b < nb; ++b) y_forward_[b]->c2c(p + blocks_[b].begin);
    for (int r = 0; r < ranks; ++r)
      for (int j = 0; j < kept_per_rank_[r]; ++j) {
        const Complex* from = p + static_cast<std::size_t>(kept_y_[kept_before_rank_[r] + j]) * nk;
        std::copy(from, from + W, out[r] + (static_cast<std::size_t>(j) * nzl + z) * W);
      }
  }
  exchange_->exchange(kForward);
  // Each kept row is unpacked, transformed along z and trimmed to the box in one visit.
  const int nrows = static_cast<int>(local_kept_rows_.size());
  std::vector<const Complex*> in(ranks);
  for (int s = 0; s < ranks; ++s) in[s] = exchange_->incoming(kForward, s);
#pragma omp parallel for schedule(static)
  for (int j = 0; j < nrows; ++j) {
    Complex* row = c + static_cast<std::size_t>(local_kept_rows_[j]) * nz * nk;
    for (int s = 0; s < ranks; ++s) {
      const int zb = z_begin_[s], zc = z_count_[s];
      for (int z = 0; z < zc; ++z) {
        const Complex* from = in[s] + (static_cast<std::size_t>(j) * zc + z) * W;
        std::copy(from, from + W, row + static_cast<std::size_t>(zb + z) * nk);
      }
    }
    if (W < nk)
      for (int z = 0; z < nz; ++z) std::fill(row + static_cast<std::size_t>(z) * nk + W, row + (z + 1) * static_cast<std::size_t>(nk), Complex{});
    for (int b = 0; b < nb; ++b) z_forward_[b]->c2c(row + blocks_[b].begin);
    for (int z : pruned_z_) std::fill(row + static_cast<std::size_t>(z) * nk, row + static_cast<std::size_t>(z) * nk + W, Complex{});
  }
  exchange_->release();
  zero_pruned_rows(f);
}

void PrunedTransform::backward(Field& f, const PlaneVisitor* visit) const {
  const int ny = g_.n(grid::Y), nz = g_.n(grid::Z), nk = g_.nkx(), nzl = g_.z_count();
  Complex* c = f.spectral();
  const std::size_t plane = static_cast<std::size_t>(ny) * nk;
  const int nb = static_cast<int>(blocks_.size());
  if (natural_) {
    zero_pruned_z(f);
    const int nkept = static_cast<int>(kept_y_.size());
#pragma omp parallel for collapse(2) schedule(static)
    for (int j = 0; j < nkept; ++j)
      for (int b = 0; b < nb; ++b) z_backward_[b]->c2c(c + static_cast<std::size_t>(kept_y_[j]) * nk + blocks_[b].begin);
  } else {
    // Each kept row is trimmed, transformed along z and packed in one visit: for rank r my
    // kept rows x r's z planes.
    const int ranks = g_.ranks(), W = width_;
    const int nrows = static_cast<int>(local_kept_rows_.size());
    std::vector<Complex*> out(ranks);
    for (int r = 0; r < ranks; ++r) out[r] = exchange_->outgoing(kBackward, r);
#pragma omp parallel for schedule(static)
    for (int j = 0; j < nrows; ++j) {
      Complex* row = c + static_cast<std::size_t>(local_kept_rows_[j]) * nz * nk;
      for (int z : pruned_z_) std::fill(row + static_cast<std::size_t>(z) * nk, row + static_cast<std::size_t>(z) * nk + W, Complex{});
      for (int b = 0; b < nb; ++b) z_backward_[b]->c2c(row + blocks_[b].begin);
      for (int r = 0; r < ranks; ++r) {
        const int zb = z_begin_[r], zc = z_count_[r];
        for (int z = 0; z < zc; ++z) {
          const Complex* from = row + static_cast<std::size_t>(zb + z) * nk;
          std::copy(from, from + W, out[r] + (static_cast<std::size_t>(j) * zc + z) * W);
        }
      }
    }
    exchange_->exchange(kBackward);
  }
  // Each physical plane is filled (the kept rows from the transpose, zeros elsewhere) and
  // transformed along y (kept kx columns only) and x (every line) while it is in cache.
  const int ranks = natural_ ? 0 : g_.ranks(), W = width_;
  std::vector<const Complex*> in(ranks);
  for (int s = 0; s < ranks; ++s) in[s] = exchange_->incoming(kBackward, s);
#pragma omp parallel for schedule(static)
  for (int z = 0; z < nzl; ++z) {
    Complex* p = c + z * plane;
    zero_outside_kept_rows(p);
    for (int s = 0; s < ranks; ++s)
      for (int j = 0; j < kept_per_rank_[s]; ++j) {
        const Complex* from = in[s] + (static_cast<std::size_t>(j) * nzl + z) * W;
        std::copy(from, from + W, p + static_cast<std::size_t>(kept_y_[kept_before_rank_[s] + j]) * nk);
      }
    for (int b = 0; b < nb; ++b) y_backward_[b]->c2c(p + blocks_[b].begin);
    x_backward_->c2r(p);
    if (visit) (*visit)(z, reinterpret_cast<const double*>(p));
  }
  if (!natural_) exchange_->release();
}

}  // namespace wingbeat::fft

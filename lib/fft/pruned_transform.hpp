#pragma once
/// \file pruned_transform.hpp
/// The 3-D real transforms of a dealiased solver, done as 1-D FFTW stages (x, y, z) with an
/// explicit MPI transpose, so that lines the 2/3 rule makes zero are never transformed or sent.
///
/// Why: before each backward transform only the modes inside the dealiasing ellipse can be
/// nonzero, and after each forward one only those are kept. With the kept box kx < K ≈ nx/3,
/// |m_y| ≲ ny/3, the z stage touches 4/9 of the lines, the y stage 2/3, and the transpose moves
/// 4/9 of the data; the x stage (one r2c/c2r per physical line) is the only full one.
///
/// Each plane (x and y stages) and each spectral row (z stage) is visited once per transform:
/// its zeroing, packing or unpacking for the transpose and its 1-D transforms follow each other
/// while it is in cache. With separate passes over the field for each, a 2-rank step spent a
/// quarter of its time in memcpy and memset; fusing them made the coarse tunnel step 8 % and the
/// Taylor–Green 128³ step 9 % faster (docs/design/performance.md).
///
/// Bit-for-bit: every line is transformed by the same 1-D plan (same length, count and strides)
/// whether pruning is on or off and whatever the rank count, so the kept modes are identical in
/// both, and so is everything computed from them (tests/unit/test_pruned_transform.cpp).
///
/// Layouts are the grid's: physical [z][y][padded x] in slabs of z; spectral transposed
/// [y][z][kx] in slabs of y (any rank count) or natural [z][y][kx] (1 rank: no transpose at all).

#include <mpi.h>

#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "fft/field.hpp"
#include "fft/node_exchange.hpp"
#include "grid/grid.hpp"

namespace wingbeat::fft {

/// The spectral modes a truncated transform keeps: kx index i < kx_count, |m_y| <= my_max,
/// |m_z| <= mz_max. Outside it a pruned forward transform returns exact zeros and a pruned
/// backward transform treats the input as zero.
struct SpectralBox {
  int kx_count = 0;
  int my_max = 0;
  int mz_max = 0;
  /// Every mode of the grid (nothing pruned).
  static SpectralBox everything(const grid::Grid& g);
  bool operator==(const SpectralBox&) const = default;
};

/// Reads one local physical z plane ([y][padded x] real) as a backward transform finishes it,
/// from the thread that made it (several planes at once): a pass that needs a few points of
/// every plane reads them while the plane is in cache.
using PlaneVisitor = std::function<void(int z_local, const double* plane)>;

class PrunedTransform {
 public:
  /// fftw_flags: FFTW_ESTIMATE / FFTW_MEASURE / FFTW_PATIENT. prune = false transforms and
  /// sends every line (the reference the pruned path is tested against, bit for bit).
  /// Throws std::invalid_argument for natural order on several ranks (use transposed).
  PrunedTransform(const grid::Grid& g, const SpectralBox& box, unsigned fftw_flags, bool prune = true);
  ~PrunedTransform();
  PrunedTransform(const PrunedTransform&) = delete;
  PrunedTransform& operator=(const PrunedTransform&) = delete;

  /// Physical -> spectral, unnormalized (FFTW's sign convention, no 1/N).
  void forward(Field& f) const;
  /// Spectral -> physical; destroys the spectral data. visit (if any) sees every plane.
  void backward(Field& f, const PlaneVisitor* visit = nullptr) const;

  const SpectralBox& box() const { return box_; }
  bool prunes() const { return prune_; }

  /// One FFTW plan per alignment class of the arrays it runs on (plans may assume the
  /// planning array's SIMD alignment; rows at odd complex offsets can differ from it).
  class LinePlan;

 private:
  struct Block {
    int begin, count;  // kx columns [begin, begin + count)
  };
  void zero_outside_kept_rows(Complex* plane) const;  // physical plane: what the kept lines miss
  void zero_pruned_rows(Field& f) const;              // transposed: spectral rows of pruned y
  void zero_pruned_z(Field& f) const;                 // natural: |m_z| > mz_max on kept lines

  const grid::Grid& g_;
  SpectralBox box_;
  bool prune_;
  bool natural_;  // natural order, one rank: no transpose
  int width_;     // kx columns each kept line carries through the transpose
  std::vector<Block> blocks_;           // column blocks the y and z stages transform
  std::vector<int> kept_y_;             // global y rows the z stage and the transpose carry
  std::vector<char> keeps_y_;           // keeps_y_[y] for global y
  std::vector<int> pruned_z_;           // global z modes outside the box
  std::vector<int> local_kept_rows_;    // transposed: local spectral rows a with kept y
  std::vector<int> z_begin_, z_count_;  // per rank
  std::vector<int> kept_per_rank_;      // kept y rows in each rank's spectral slab
  std::vector<int> kept_before_rank_;   // kept y rows of the ranks before it
  // The transpose's blocks: layout kBackward sends my kept rows x r's z planes to each r;
  // kForward is its mirror image.
  static constexpr int kBackward = 0, kForward = 1;
  std::unique_ptr<NodeExchange> exchange_;
  std::unique_ptr<LinePlan> x_forward_, x_backward_;
  std::vector<std::unique_ptr<LinePlan>> y_forward_, y_backward_, z_forward_, z_backward_;  // per block
};

}  // namespace wingbeat::fft

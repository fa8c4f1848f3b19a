#pragma once
/// \file band_transform.hpp
/// The forward transform of real fields that are zero outside a band of x planes (a sponge
/// layer), to the modes of a truncation box, at a fraction of a full transform's cost.
///
/// Why: the vorticity sponge's source is nonzero in L of the nx planes only (L = 24 of 192 in
/// the coarse tunnel). Its y and z stages and the transpose therefore run on those L columns
/// alone (L/nx of the work); the x sums, from L points to each row's K modes, are done
/// directly, in registers, and handed to the caller row by row (`transform`): the sponge adds
/// its curl to N̂ there, so no full-size spectral field is ever stored. The y stage runs per
/// plane in a cache-sized buffer and the z stage per row just before its sums, so the band's
/// data cross memory about twice per step (the machine's bandwidth is the cost here).
///
/// The fields are real, so ŵ(k_x, −k_y, −k_z) = conj ŵ(−k_x, k_y, k_z): one row of partial
/// sums G(x_b, k_y, ·) gives both its own modes (Σ_b G e^{−iθ_b}) and those of its mirror row
/// −k_y (Σ_b G e^{+iθ_b}, conjugated), from the same products G·cos θ_b and G·sin θ_b. Only the
/// rows with k_y ≥ 0 (the "source" rows) are transposed, transformed along z and summed: half
/// of each. The mirror rows' modes go to the ranks that own them in a second exchange.
/// Sums over the same terms as the FFT, in another order: equal to round-off, and the same on
/// any rank count (each mode is computed by the same operations wherever it is computed).

#include <mpi.h>

#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "fft/field.hpp"
#include "fft/node_exchange.hpp"
#include "fft/pruned_transform.hpp"
#include "grid/grid.hpp"

namespace wingbeat::fft {

class BandTransform {
 public:
  /// How many k_x modes (at most box.kx_count) are needed at global (y, z) mode indices; it
  /// must give the same at (y, z) and at the mirror ((ny − y) % ny, (nz − z) % nz).
  using KxCount = std::function<int(int y, int z)>;
  /// band_x: the global x indices of the band (distinct, each in [0, nx)); fields: how many
  /// fields are transformed together (3 for a vector); kx_count: null for box.kx_count
  /// everywhere. Transposed spectral order, or natural on one rank.
  BandTransform(const grid::Grid& g, std::vector<int> band_x, const SpectralBox& box, int fields,
                const KxCount& kx_count = nullptr);
  ~BandTransform();
  BandTransform(const BandTransform&) = delete;
  BandTransform& operator=(const BandTransform&) = delete;

  int band_size() const { return static_cast<int>(band_x_.size()); }
  const std::vector<int>& band_x() const { return band_x_; }
  const SpectralBox& box() const { return box_; }

  /// Writes field c's band values along the physical line (z_local, y) into `line`
  /// (band_size() numbers, real: imaginary parts 0).
  using Fill = std::function<void(int c, int z_local, int y, Complex* line)>;
  /// Fills each (field, z plane) in a cache-sized buffer, transforms it along y there, and
  /// sends the source rows to the ranks that sum them. Called from the main thread.
  void gather(const Fill& fill);
  /// gather() in parts: gather_plane for every (field c, local plane z), from the main thread
  /// or an OpenMP team no larger than at construction (distinct planes at once; each thread
  /// uses its own buffer, by thread number), then send() (collective).
  void gather_plane(int c, int z_local, const Fill& fill);
  void send();

  /// The unnormalized transform at one row of modes of this rank: (y_local, z) with y_local
  /// the row's local index along the spectral dim of y and z its global z index; for
  /// k_x index i < K, field c: re[c * K + i] + i im[c * K + i].
  using Visit = std::function<void(int y_local, int z, int K, const double* re, const double* im)>;
  /// After gather(): visits every box row of this rank with a nonzero K once, in parallel
  /// (different rows at the same time). Collective.
  void transform(const Visit& visit);

 private:
  static constexpr int kSumBlock = 16;  // k_x modes summed together, in registers
  struct Target {       // where a source row's sums go, for its own row (+) or its mirror (−)
    int y = -1;         // global y of the modes
    int rank = -1;      // the rank that owns them
    std::size_t at = 0;  // offset in the block for that rank (doubles), when not this rank
  };
  struct Incoming {  // a row of modes another rank sums for this one
    int src_rank, source_y;
    bool mirror;
    std::size_t at;  // offset in the block from src_rank (doubles)
  };
  Complex* rows_block(int j, int c) { return rows_ + (static_cast<std::size_t>(j) * fields_ + c) * block_; }
  int owner_of_y(int y) const;
  int local_y(int y) const;
  std::size_t row_doubles(int source_y) const;  // what one source row's modes take in a block

  const grid::Grid& g_;
  std::vector<int> band_x_;
  SpectralBox box_;
  int fields_, L_;
  bool natural_;
  std::size_t block_ = 0;           // complex numbers per (row, field) block, padded
  std::vector<int> box_z_;          // global z of the box, in order
  std::vector<int> kx_;             // [y][z]: k_x modes needed
  std::vector<int> source_y_;       // global y of the source rows (k_y >= 0 side), in order
  std::vector<int> source_rank_;    // source index -> the rank that sums it
  std::vector<int> source_local_;   // source index -> its index among that rank's sources
  std::vector<int> my_sources_;     // this rank's sources, in order
  std::vector<int> sources_per_rank_, z_begin_, z_count_, s0_begin_, s0_count_;
  int sources_local_ = 0;
  std::vector<std::array<Target, 2>> targets_;  // per local source row: own row, mirror row
  std::vector<Incoming> incoming_;
  std::unique_ptr<NodeExchange> exchange_;  // several ranks: 0 the source rows, 1 the sums
  std::vector<Complex*> out_;               // layout 0's outgoing block for each other rank
  Complex* rows_ = nullptr;                 // [local source row][field][z][band], fftw_malloc
  std::vector<Complex*> planes_;            // one [y][band] buffer per thread
  void* y_plan_ = nullptr;                  // fftw_plan
  void* z_plan_ = nullptr;
  std::vector<double> tw_re_, tw_im_;  // cos θ, −sin θ with θ = 2π k x_b / nx, as [b][k]
};

}  // namespace wingbeat::fft

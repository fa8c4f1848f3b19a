#pragma once
/// \file band_transform.hpp
/// The forward transform of real fields that are zero outside a band of x planes (a sponge
/// layer), to the modes of a truncation box, at a fraction of a full transform's cost.
///
/// Why: the vorticity sponge's source is nonzero in L of the nx planes only (L = 24 of 192 in
/// the coarse tunnel). Its y and z stages and the transpose therefore run on those L columns
/// alone (L/nx of the work); the remaining x sums, from L points to the box's K modes, are done
/// directly by the caller per mode (`row` and `twiddle`), where it needs them: the sponge adds
/// its curl to N̂ in the same pass, so no full-size spectral field is ever stored. The y stage
/// runs per plane in a cache-sized buffer and the z stage per row just before its sums, so the
/// band's data cross memory about twice per step (the machine's bandwidth is the cost here).
/// Sums over the same terms as the FFT, in another order: equal to round-off.

#include <mpi.h>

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
  /// band_x: the global x indices of the band (distinct, each in [0, nx)); fields: how many
  /// fields are transformed together (3 for a vector). Transposed spectral order, or natural
  /// on one rank.
  BandTransform(const grid::Grid& g, std::vector<int> band_x, const SpectralBox& box, int fields);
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
  /// sends the box's k_y rows to the ranks that own them. Called from the main thread.
  void gather(const Fill& fill);

  /// For each kept k_y row of this rank, in parallel: transforms its fields along z, then calls
  /// visit(j, a) with a the row's local index along the spectral dim of y (dim 0 transposed,
  /// dim 1 natural); row(c, j, z) then holds the partial sums
  /// Σ_{y,z} f_c e^{−i(k_y y + k_z z)} at the band's x for every z mode index.
  void for_each_row(const std::function<void(int j, int a)>& visit);
  const Complex* row(int c, int j, int z) const {
    return rows_ + (static_cast<std::size_t>(j) * fields_ + c) * block_ + static_cast<std::size_t>(z) * L_;
  }
  /// e^{−2πi k x_b / nx} for k < box().kx_count, as [b][k] real and imaginary parts.
  const std::vector<double>& twiddle_re() const { return tw_re_; }
  const std::vector<double>& twiddle_im() const { return tw_im_; }

 private:
  Complex* rows_block(int j, int c) { return rows_ + (static_cast<std::size_t>(j) * fields_ + c) * block_; }

  const grid::Grid& g_;
  std::vector<int> band_x_;
  SpectralBox box_;
  int fields_, L_;
  std::size_t block_ = 0;                                // complex numbers per (row, field) block, padded
  std::vector<int> kept_y_;                              // global y the box keeps
  std::vector<int> kept_rank_;                           // global kept index -> owning rank
  std::vector<int> kept_a_;                              // local kept index -> local spectral row
  int kept_local_ = 0;
  std::vector<int> kept_per_rank_, kept_before_rank_, z_begin_, z_count_;
  std::unique_ptr<NodeExchange> exchange_;  // several ranks: the kept rows of the others
  Complex* rows_ = nullptr;                              // [kept row][field][z][band], fftw_malloc
  std::vector<Complex*> planes_;                         // one [y][band] buffer per thread
  void* y_plan_ = nullptr;  // fftw_plan
  void* z_plan_ = nullptr;
  std::vector<double> tw_re_, tw_im_;
};

}  // namespace wingbeat::fft

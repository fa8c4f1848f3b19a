#pragma once
/// \file z_halo.hpp
/// Ghost planes of a physical field along z, the one distributed direction of the physical
/// slabs: the `width` planes below this rank's slab and the `width` above it, taken
/// periodically from whichever ranks hold them (a rank with fewer planes than `width` is
/// fine: a plane may come from several ranks away, or from this rank itself). x and y are
/// whole on every rank, so finite differences along them wrap locally.

#include <vector>

#include "grid/grid.hpp"

namespace wingbeat::scalar {

class ZHalo {
 public:
  ZHalo(const grid::Grid& g, int width);

  /// Fills `halo` (resized to 2 width planes of ny padded_nx reals) from the physical array
  /// `field` ([z_local][y][padded x]): planes z_begin − width .. z_begin − 1 first, then
  /// z_end .. z_end + width − 1. Collective.
  void exchange(const double* field, std::vector<double>& halo) const;

  /// The plane of local index zl in [−width, z_count + width): the field's own, or a ghost.
  const double* plane(const double* field, const std::vector<double>& halo, int zl) const {
    if (zl < 0) return halo.data() + static_cast<std::size_t>(zl + width_) * plane_size_;
    if (zl >= z_count_) return halo.data() + static_cast<std::size_t>(width_ + zl - z_count_) * plane_size_;
    return field + static_cast<std::size_t>(zl) * plane_size_;
  }
  int width() const { return width_; }
  std::size_t plane_size() const { return plane_size_; }

 private:
  const grid::Grid& g_;
  int width_, z_count_;
  std::size_t plane_size_;
  /// One transfer of a plane: this rank's local plane `local` to ghost slot `slot` of `peer`
  /// (peer == own rank: a copy), or, receiving, the peer's plane into this rank's slot.
  struct Transfer {
    int peer, slot, local;
  };
  std::vector<Transfer> sends_, receives_;  // the plan, worked out once: every rank knows every slab
};

}  // namespace wingbeat::scalar

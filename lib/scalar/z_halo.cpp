#include "scalar/z_halo.hpp"

#include <mpi.h>

#include <algorithm>
#include <stdexcept>

namespace wingbeat::scalar {

ZHalo::ZHalo(const grid::Grid& g, int width)
    : g_(g),
      width_(width),
      z_count_(g.z_count()),
      plane_size_(static_cast<std::size_t>(g.n(grid::Y)) * g.padded_nx()),
      begin_(static_cast<std::size_t>(g.ranks())),
      count_(static_cast<std::size_t>(g.ranks())) {
  if (width < 1 || width > g.n(grid::Z)) throw std::invalid_argument("ZHalo: width must be 1 .. nz");
  const int mine[2] = {g.z_begin(), g.z_count()};
  std::vector<int> all(2 * begin_.size());
  MPI_Allgather(mine, 2, MPI_INT, all.data(), 2, MPI_INT, g.comm());
  for (std::size_t r = 0; r < begin_.size(); ++r) begin_[r] = all[2 * r], count_[r] = all[2 * r + 1];
}

int ZHalo::owner(int z) const {
  for (std::size_t r = 0; r < begin_.size(); ++r)
    if (z >= begin_[r] && z < begin_[r] + count_[r]) return static_cast<int>(r);
  throw std::logic_error("ZHalo: no rank holds plane " + std::to_string(z));
}

int ZHalo::slot_plane(int rank, int slot) const {
  const int nz = g_.n(grid::Z), r = rank;
  const int z = slot < width_ ? begin_[r] - width_ + slot : begin_[r] + count_[r] + slot - width_;
  return ((z % nz) + nz) % nz;
}

void ZHalo::exchange(const double* field, std::vector<double>& halo) const {
  halo.resize(2 * static_cast<std::size_t>(width_) * plane_size_);
  const int me = g_.rank(), ranks = g_.ranks();
  const int n = static_cast<int>(plane_size_);
  std::vector<MPI_Request> requests;
  // Every rank knows every slab, so each works out alone which of its planes go where: one
  // message per (rank, ghost slot), tagged with the slot.
  for (int q = 0; q < ranks; ++q) {
    for (int s = 0; s < 2 * width_; ++s) {
      const int z = slot_plane(q, s), o = owner(z);
      if (q != me && o != me) continue;
      double* target = halo.data() + static_cast<std::size_t>(s) * plane_size_;
      if (o != me) {
        requests.emplace_back();
        MPI_Irecv(target, n, MPI_DOUBLE, o, s, g_.comm(), &requests.back());
        continue;
      }
      const double* source = field + static_cast<std::size_t>(z - begin_[static_cast<std::size_t>(me)]) * plane_size_;
      if (q == me) {
        std::copy(source, source + plane_size_, target);
      } else {
        requests.emplace_back();
        MPI_Isend(source, n, MPI_DOUBLE, q, s, g_.comm(), &requests.back());
      }
    }
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}

}  // namespace wingbeat::scalar

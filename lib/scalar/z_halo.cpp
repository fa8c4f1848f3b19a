#include "scalar/z_halo.hpp"

#include <mpi.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace wingbeat::scalar {

ZHalo::ZHalo(const grid::Grid& g, int width)
    : g_(g), width_(width), z_count_(g.z_count()), plane_size_(static_cast<std::size_t>(g.n(grid::Y)) * g.padded_nx()) {
  const int nz = g.n(grid::Z), ranks = g.ranks(), me = g.rank();
  if (width < 1 || width > nz) throw std::invalid_argument("ZHalo: width must be 1 .. nz");
  const int mine[2] = {g.z_begin(), g.z_count()};
  std::vector<int> slabs(2 * static_cast<std::size_t>(ranks));
  MPI_Allgather(mine, 2, MPI_INT, slabs.data(), 2, MPI_INT, g.comm());
  // The rank holding each global plane.
  std::vector<int> owner(static_cast<std::size_t>(nz), -1);
  for (int r = 0; r < ranks; ++r)
    for (int z = slabs[2 * r]; z < slabs[2 * r] + slabs[2 * r + 1]; ++z) owner[static_cast<std::size_t>(z)] = r;
  if (std::count(owner.begin(), owner.end(), -1) > 0) throw std::logic_error("ZHalo: the slabs do not cover the box");
  // Ghost slot s of rank q: planes begin − width .. begin − 1, then end .. end + width − 1 (periodic).
  for (int q = 0; q < ranks; ++q)
    for (int s = 0; s < 2 * width; ++s) {
      const int begin = slabs[2 * q], end = begin + slabs[2 * q + 1];
      const int z = ((s < width ? begin - width + s : end + s - width) % nz + nz) % nz;
      const int o = owner[static_cast<std::size_t>(z)];
      if (o == me) sends_.push_back({q, s, z - g.z_begin()});
      else if (q == me) receives_.push_back({o, s, -1});
    }
}

void ZHalo::exchange(const double* field, std::vector<double>& halo) const {
  halo.resize(2 * static_cast<std::size_t>(width_) * plane_size_);
  const int me = g_.rank(), n = static_cast<int>(plane_size_);
  std::vector<MPI_Request> requests;
  requests.reserve(sends_.size() + receives_.size());
  // One message per (rank, ghost slot), tagged with the slot: unique between two ranks.
  for (const auto& r : receives_) {
    requests.emplace_back();
    MPI_Irecv(halo.data() + static_cast<std::size_t>(r.slot) * plane_size_, n, MPI_DOUBLE, r.peer, r.slot, g_.comm(),
              &requests.back());
  }
  for (const auto& s : sends_) {
    const double* source = field + static_cast<std::size_t>(s.local) * plane_size_;
    if (s.peer == me) {
      std::copy(source, source + plane_size_, halo.data() + static_cast<std::size_t>(s.slot) * plane_size_);
    } else {
      requests.emplace_back();
      MPI_Isend(source, n, MPI_DOUBLE, s.peer, s.slot, g_.comm(), &requests.back());
    }
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}

}  // namespace wingbeat::scalar

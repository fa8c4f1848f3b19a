#include "post/frame_resample.hpp"

#include <mpi.h>

#include <cmath>
#include <vector>

namespace wingbeat::post {

namespace {

/// The rank's planes z_begin .. z_begin + z_count, then the next rank's first plane (the upper
/// neighbours of the last local plane), each ny rows of nx values without the r2c padding.
std::vector<double> planes_with_ghost(const grid::Grid& g, const fft::Field& f) {
  const int nx = g.n(grid::X), ny = g.n(grid::Y), nz_local = g.z_count();
  const std::size_t plane = static_cast<std::size_t>(nx) * ny;
  std::vector<double> v((nz_local + 1) * plane);
  for (int z = 0; z < nz_local; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) v[z * plane + static_cast<std::size_t>(y) * nx + x] = f.real()[g.physical_index(z, y, x)];
  // Ranks in z order: my first plane goes down to the previous rank, the next rank's comes up.
  const int up = (g.rank() + 1) % g.ranks(), down = (g.rank() + g.ranks() - 1) % g.ranks();
  MPI_Sendrecv(v.data(), static_cast<int>(plane), MPI_DOUBLE, down, 71, v.data() + nz_local * plane,
               static_cast<int>(plane), MPI_DOUBLE, up, 71, g.comm(), MPI_STATUS_IGNORE);
  return v;
}

}  // namespace

void resample_to_frame(const grid::Grid& g, const fft::Field& f, const Frame& frame, const grid::Grid& target,
                       fft::Field& out) {
  const std::vector<double> local = planes_with_ghost(g, f);
  const int nx = g.n(grid::X), ny = g.n(grid::Y), nz = g.n(grid::Z), z0 = g.z_begin(), zc = g.z_count();
  const int n[3] = {nx, ny, nz};
  const std::size_t plane = static_cast<std::size_t>(nx) * ny;
  const double L[3] = {g.length(grid::X), g.length(grid::Y), g.length(grid::Z)};
  const double h[3] = {L[0] / nx, L[1] / ny, L[2] / nz};
  const int mx = target.n(grid::X), my = target.n(grid::Y);
  const double Lt[3] = {target.length(grid::X), target.length(grid::Y), target.length(grid::Z)};
  const double ht[3] = {Lt[0] / mx, Lt[1] / my, Lt[2] / target.n(grid::Z)};
  const rigidbody::Mat3 back = frame.to_frame.transpose();  // frame → global
  // The output slabs of every rank, assembled one after the other.
  const int ranks = target.ranks();
  std::vector<int> begins(ranks), counts(ranks);
  int mine[2] = {target.z_begin(), target.z_count()};
  std::vector<int> all(2 * ranks);
  MPI_Allgather(mine, 2, MPI_INT, all.data(), 2, MPI_INT, target.comm());
  for (int r = 0; r < ranks; ++r) begins[r] = all[2 * r], counts[r] = all[2 * r + 1];
  std::vector<double> slab;
  for (int r = 0; r < ranks; ++r) {
    slab.assign(static_cast<std::size_t>(counts[r]) * my * mx, 0.0);
#pragma omp parallel for collapse(2) schedule(static)
    for (int k = 0; k < counts[r]; ++k)
      for (int j = 0; j < my; ++j)
        for (int i = 0; i < mx; ++i) {
          const rigidbody::Vec3 xf((i * ht[0]) - 0.5 * Lt[0], (j * ht[1]) - 0.5 * Lt[1], ((begins[r] + k) * ht[2]) - 0.5 * Lt[2]);
          const rigidbody::Vec3 xg = frame.origin + back * xf;
          double s[3];
          int i0[3];
          for (int a = 0; a < 3; ++a) {
            const double q = std::fmod(xg[a] / h[a], static_cast<double>(n[a]));  // periodic
            s[a] = q < 0 ? q + n[a] : q;
            i0[a] = static_cast<int>(std::floor(s[a]));
            s[a] -= i0[a];
            if (i0[a] >= n[a]) i0[a] = 0;  // q + n rounded up to n
          }
          const int zl = i0[2] - z0;  // the lower plane must be one of mine; the upper may be the ghost
          if (zl < 0 || zl >= zc) continue;
          const int x1 = (i0[0] + 1) % nx, y1 = (i0[1] + 1) % ny;
          auto at = [&](int z, int y, int x) { return local[z * plane + static_cast<std::size_t>(y) * nx + x]; };
          double v = 0;
          for (int dz = 0; dz < 2; ++dz) {
            const double wz = dz ? s[2] : 1 - s[2];
            v += wz * ((1 - s[1]) * ((1 - s[0]) * at(zl + dz, i0[1], i0[0]) + s[0] * at(zl + dz, i0[1], x1)) +
                       s[1] * ((1 - s[0]) * at(zl + dz, y1, i0[0]) + s[0] * at(zl + dz, y1, x1)));
          }
          slab[(static_cast<std::size_t>(k) * my + j) * mx + i] = v;
        }
    // Each point was computed by the one rank holding its lower plane: a sum assembles it.
    if (target.rank() != r) {
      MPI_Reduce(slab.data(), nullptr, static_cast<int>(slab.size()), MPI_DOUBLE, MPI_SUM, r, target.comm());
      continue;
    }
    MPI_Reduce(MPI_IN_PLACE, slab.data(), static_cast<int>(slab.size()), MPI_DOUBLE, MPI_SUM, r, target.comm());
    for (int k = 0; k < counts[r]; ++k)
      for (int j = 0; j < my; ++j)
        for (int i = 0; i < mx; ++i) out.real()[target.physical_index(k, j, i)] = slab[(static_cast<std::size_t>(k) * my + j) * mx + i];
  }
}

}  // namespace wingbeat::post

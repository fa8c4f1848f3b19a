#include "inflow/resample.hpp"

#include <mpi.h>

#include <complex>
#include <cstdint>
#include <vector>

#include "operators/spectral_loop.hpp"

namespace wingbeat::inflow {

namespace {

struct Mode {
  std::uint64_t index;  // the destination's local spectral index
  double re, im;
};

/// Whether the integer mode number m is a mode of an axis of n points other than its Nyquist.
bool representable(int m, int n) { return m > -n / 2 && m < n / 2; }

/// Index along an axis of n points of mode number m.
int index_of(int m, int n) { return m >= 0 ? m : m + n; }

}  // namespace

double resample_spectrum(const grid::Grid& from, const fft::Field& from_hat, const grid::Grid& to, fft::Field& to_hat) {
  const int ranks = from.ranks();
  // Where each rank's spectral slab of `to` starts along its distributed spectral dimension.
  std::vector<int> begin(ranks), count(ranks);
  const int mine[2] = {to.s0_begin(), to.s0_count()};
  std::vector<int> all(2 * ranks);
  MPI_Allgather(mine, 2, MPI_INT, all.data(), 2, MPI_INT, to.comm());
  for (int r = 0; r < ranks; ++r) begin[r] = all[2 * r], count[r] = all[2 * r + 1];
  const bool to_y_first = to.order() == grid::SpectralOrder::transposed;  // spectral dims (y, z) or (z, y)
  const int nx = from.n(grid::X), tnx = to.n(grid::X), tny = to.n(grid::Y), tnz = to.n(grid::Z);

  std::vector<std::vector<Mode>> out(ranks);
  double nyquist = 0.0;
  for (int a = 0; a < from.s0_count(); ++a)
    for (int b = 0; b < from.s1_count(); ++b) {
      const ops::SpectralRow r = ops::spectral_row(from, a, b);
      const bool row_nyquist = !representable(r.my, from.n(grid::Y)) || !representable(r.mz, from.n(grid::Z));
      for (int i = 0; i < from.nkx(); ++i) {
        const std::complex<double> c = from_hat.spectral()[r.offset + i];
        if (row_nyquist || 2 * i == nx) {
          nyquist += 0.5 * ops::half_spectrum_weight(i, nx) * std::norm(c);
          continue;
        }
        if (!representable(i, tnx) || !representable(r.my, tny) || !representable(r.mz, tnz)) continue;
        const int jy = index_of(r.my, tny), jz = index_of(r.mz, tnz);
        const int j0 = to_y_first ? jy : jz, j1 = to_y_first ? jz : jy;
        int dest = 0;
        while (dest + 1 < ranks && j0 >= begin[dest] + count[dest]) ++dest;
        const std::uint64_t index =
            (static_cast<std::uint64_t>(j0 - begin[dest]) * to.s1_count() + j1) * to.nkx() + i;
        out[dest].push_back({index, c.real(), c.imag()});
      }
    }
  std::vector<int> send_bytes(ranks), recv_bytes(ranks), send_at(ranks), recv_at(ranks);
  for (int r = 0; r < ranks; ++r) send_bytes[r] = static_cast<int>(out[r].size() * sizeof(Mode));
  MPI_Alltoall(send_bytes.data(), 1, MPI_INT, recv_bytes.data(), 1, MPI_INT, to.comm());
  std::vector<Mode> send, recv;
  for (int r = 0, s = 0, q = 0; r < ranks; ++r) {
    send_at[r] = s, recv_at[r] = q;
    s += send_bytes[r], q += recv_bytes[r];
    send.insert(send.end(), out[r].begin(), out[r].end());
  }
  recv.resize((recv_at[ranks - 1] + recv_bytes[ranks - 1]) / sizeof(Mode));
  MPI_Alltoallv(send.data(), send_bytes.data(), send_at.data(), MPI_BYTE, recv.data(), recv_bytes.data(),
                recv_at.data(), MPI_BYTE, to.comm());
  to_hat.fill_zero();
  for (const Mode& m : recv) to_hat.spectral()[m.index] = {m.re, m.im};
  MPI_Allreduce(MPI_IN_PLACE, &nyquist, 1, MPI_DOUBLE, MPI_SUM, from.comm());
  return nyquist;
}

double spectral_energy(const grid::Grid& g, const fft::Field& f_hat) {
  const int nx = g.n(grid::X), nk = g.nkx();
  double e = ops::sum_over_rows(g, [&](const ops::SpectralRow& r) {
    double row = 0.0;
    for (int i = 0; i < nk; ++i) row += 0.5 * ops::half_spectrum_weight(i, nx) * std::norm(f_hat.spectral()[r.offset + i]);
    return row;
  });
  MPI_Allreduce(MPI_IN_PLACE, &e, 1, MPI_DOUBLE, MPI_SUM, g.comm());
  return e;
}

}  // namespace wingbeat::inflow

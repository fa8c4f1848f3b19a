// The transposes' all-to-all on one node, side by side in one process: NodeExchange through
// shared windows against MPI_Alltoallv of the same blocks (fft/node_exchange.hpp).
// Each timed exchange is what a transform does: pack every block (written at outgoing()), the
// exchange, the receiver reading every block it got, and the release; between exchanges a 64 MB sweep evicts
// the caches, as the rest of a time step does. The modes alternate, best and mean of 40 each.
// Usage: mpirun -np 2 bench_exchange [MB per block...]   (default 1 3 6)
#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "fft/node_exchange.hpp"

using wingbeat::fft::Complex;
using wingbeat::fft::NodeExchange;

namespace {

std::vector<double> sweep(8u << 20, 1.0);  // 64 MB

void evict_caches() {
  for (std::size_t i = 0; i < sweep.size(); i += 8) sweep[i] += 1.0;
}

/// Seconds of one pack + exchange + read of every block.
double one_exchange(NodeExchange& x, std::size_t n, int me, int P, double& sink) {
  evict_caches();
  MPI_Barrier(MPI_COMM_WORLD);
  const double t0 = MPI_Wtime();
  for (int r = 0; r < P; ++r) {
    Complex* out = x.outgoing(0, r);
    for (std::size_t i = 0; i < n; ++i) out[i] = Complex(static_cast<double>(i), me);
  }
  x.exchange(0);
  double s = 0.0;
  for (int r = 0; r < P; ++r) {
    const Complex* in = x.incoming(0, r);
    for (std::size_t i = 0; i < n; ++i) s += in[i].real();
  }
  x.release();
  const double t = MPI_Wtime() - t0;
  sink += s;
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int me = 0, P = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &P);
  std::vector<double> sizes_mb;
  for (int i = 1; i < argc; ++i) sizes_mb.push_back(std::atof(argv[i]));
  if (sizes_mb.empty()) sizes_mb = {1, 3, 6};
  double sink = 0.0;
  if (me == 0) std::printf("%d ranks; per block MB, then ms per exchange (pack + exchange + read + release): best / mean\n", P);
  for (double mb : sizes_mb) {
    const std::size_t n = static_cast<std::size_t>(mb * 1048576.0 / sizeof(Complex));
    NodeExchange::Layout lay{std::vector<std::size_t>(P, n), std::vector<std::size_t>(P, n)};
    NodeExchange shared(MPI_COMM_WORLD, {lay}, NodeExchange::Mode::automatic);
    NodeExchange alltoallv(MPI_COMM_WORLD, {lay}, NodeExchange::Mode::alltoallv);
    double best[2] = {1e30, 1e30}, sum[2] = {0, 0};
    const int reps = 40;
    for (int k = 0; k < reps + 4; ++k)
      for (int m = 0; m < 2; ++m) {
        double t = one_exchange(m == 0 ? shared : alltoallv, n, me, P, sink);
        MPI_Allreduce(MPI_IN_PLACE, &t, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
        if (k < 4) continue;  // warm-up: first touches of the buffers
        best[m] = std::min(best[m], t), sum[m] += t;
      }
    if (me == 0)
      std::printf("%5.1f MB  shared windows%s %.3f / %.3f ms  MPI_Alltoallv %.3f / %.3f ms  ratio of means %.2f\n", mb,
                  shared.shared() ? "" : " (not available: Alltoallv)", 1e3 * best[0], 1e3 * sum[0] / reps,
                  1e3 * best[1], 1e3 * sum[1] / reps, sum[1] / sum[0]);
  }
  if (sink == 42.0) std::printf(" ");  // keeps the reads
  MPI_Finalize();
}

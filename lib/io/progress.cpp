#include "io/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace wingbeat::io {

std::string hms(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char b[48];
  std::snprintf(b, sizeof b, "%ldh%02ldm%02lds", s / 3600, (s / 60) % 60, s % 60);
  return b;
}

std::string progress_line(const ProgressSample& s, double t0, double t_end, long step0, long step_end) {
  double eta = NAN;
  if (s.t > t0) eta = (t_end - s.t) * s.wall / (s.t - t0);
  if (step_end > 0 && s.step > step0) eta = std::min(std::isfinite(eta) ? eta : INFINITY,
                                                     (step_end - s.step) * s.wall / (s.step - step0));
  char b[256];
  std::snprintf(b, sizeof b, "step %8ld  t=%.6f  dt=%.3e  CFL=%.3f  E=%.6e  max|div u|=%.2e  wall=%s  ETA=%s",
                s.step, s.t, s.dt, s.cfl, s.energy, s.max_div, hms(s.wall).c_str(),
                s.step == step0 ? "?" : hms(eta).c_str());
  return b;
}

std::string Timers::report(MPI_Comm comm, double points, long steps, double loop_seconds,
                           int threads_per_rank) const {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  std::string out;
  char b[256];
  int width = 14;
  for (const auto& entry : entries_) width = std::max(width, static_cast<int>(entry.first.size()));
  std::snprintf(b, sizeof b, "%-*s %8s %12s %12s %12s\n", width, "timer", "count", "mean [ms]", "min tot [s]",
                "max tot [s]");
  out += b;
  for (const auto& [name, e] : entries_) {  // every rank holds the same names in the same order
    double mn = e.total, mx = e.total;
    MPI_Allreduce(MPI_IN_PLACE, &mn, 1, MPI_DOUBLE, MPI_MIN, comm);
    MPI_Allreduce(MPI_IN_PLACE, &mx, 1, MPI_DOUBLE, MPI_MAX, comm);
    std::snprintf(b, sizeof b, "%-*s %8ld %12.3f %12.3f %12.3f\n", width, name.c_str(), e.count,
                  e.count ? 1e3 * e.total / e.count : 0.0, mn, mx);
    out += b;
  }
  const double core_seconds = loop_seconds * ranks * threads_per_rank;
  std::snprintf(b, sizeof b, "throughput: %.3e grid points x steps / core-second (%d ranks x %d threads, %ld steps)\n",
                core_seconds > 0 ? points * steps / core_seconds : 0.0, ranks, threads_per_rank, steps);
  out += b;
  return rank == 0 ? out : "";
}

double peak_rss_bytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  double kb = 0.0;
  while (status >> key)
    if (key == "VmHWM:") {
      status >> kb;
      break;
    }
  return kb * 1024.0;
}

std::string peak_memory_line(MPI_Comm comm, double points_per_rank) {
  const double bytes = peak_rss_bytes();
  double mine[2] = {bytes, bytes / std::max(points_per_rank, 1.0)};
  MPI_Allreduce(MPI_IN_PLACE, mine, 2, MPI_DOUBLE, MPI_MAX, comm);
  char b[160];
  std::snprintf(b, sizeof b, "peak resident memory: %.1f MB on the largest rank, %.1f B per grid point of its slab",
                mine[0] / 1e6, mine[1]);
  return b;
}

}  // namespace wingbeat::io

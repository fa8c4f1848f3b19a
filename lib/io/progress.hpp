#pragma once
/// \file progress.hpp
/// The rank-0 progress line (plain text, fine for batch logs) and the end-of-run timer table.

#include <map>
#include <string>
#include <vector>

#include <mpi.h>

namespace wingbeat::io {

struct ProgressSample {
  long step;
  double t, dt, cfl, energy, max_div;
  double wall;  ///< seconds since the loop started
};

/// "step 120  t=0.1200  dt=1.0e-03  CFL=0.231  E=1.2345e-01  max|div u|=3.1e-15  wall=0h00m12s
/// ETA=0h03m10s". ETA = (t_end − t)·wall/(t − t0) (FLUSI's estimate), or by steps when the step
/// limit comes first.
std::string progress_line(const ProgressSample& s, double t0, double t_end, long step0, long step_end);

/// "1h02m03s".
std::string hms(double seconds);

/// Named timers accumulated per rank; the report shows count, mean per call and the min/max
/// over ranks of each rank's total, plus a throughput figure.
class Timers {
 public:
  void add(const std::string& name, double seconds) {
    auto& e = entries_[name];
    e.total += seconds;
    ++e.count;
  }
  /// Collective: the table, rank 0 gets the text (others get "").
  std::string report(MPI_Comm comm, double points, long steps, double loop_seconds,
                     int threads_per_rank) const;

 private:
  struct Entry {
    double total = 0.0;
    long count = 0;
  };
  std::map<std::string, Entry> entries_;
};

/// Peak resident memory of this process in bytes (VmHWM of /proc/self/status; 0 if unknown).
double peak_rss_bytes();

/// "peak resident memory: ..." — the largest peak RSS (VmHWM) of the ranks, in MB and in bytes
/// per grid point of that rank's slab (the memory budget's unit). Collective over comm.
std::string peak_memory_line(MPI_Comm comm, double points_per_rank);

}  // namespace wingbeat::io

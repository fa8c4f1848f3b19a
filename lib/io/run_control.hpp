#pragma once
/// \file run_control.hpp
/// When to stop a run early, cleanly (checkpoint, then exit 0): SIGTERM or SIGUSR1 (what batch
/// schedulers send before the kill), the wall-time limit `wtimemax`, and FLUSI's
/// `runtime_control` file containing `runtime_control=save_stop;`. Every rank agrees.

#include <mpi.h>

#include <string>

namespace wingbeat::io {

enum class StopReason { none, signal, wall_time, control_file };

class RunControl {
 public:
  /// Installs the signal handlers. wall_limit_hours <= 0: no limit.
  RunControl(MPI_Comm comm, double wall_limit_hours, std::string control_file = "runtime_control");

  /// Collective: a reason to stop now, or none. Polls the control file at most every
  /// `poll_seconds` of wall time (rank 0 reads it).
  StopReason poll(double poll_seconds = 1.0);
  double elapsed_seconds() const;

  static std::string describe(StopReason r);
  /// After a save_stop was obeyed: rank 0 rewrites the control file to `nothing`, so the next
  /// (restarted) run does not stop at once.
  void acknowledge_control_file();

 private:
  MPI_Comm comm_;
  double start_, wall_limit_s_, last_poll_ = -1e30;
  std::string control_file_;
};

}  // namespace wingbeat::io

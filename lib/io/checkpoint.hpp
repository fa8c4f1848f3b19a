#pragma once
/// \file checkpoint.hpp
/// One self-describing HDF5 checkpoint holds everything an exact continuation needs: û and the
/// AB2 history N̂ⁿ⁻¹ (spectral, double, the global spectral array written slab by slab), t,
/// step, the last dt, the output schedule, the effective parameters, and a group `layers` where
/// later layers (rigid bodies, inflow) keep their state. Files are written under a temporary
/// name and renamed, so a crash mid-write never spoils an existing checkpoint; two names
/// alternate (runtime_backup0.h5, runtime_backup1.h5: FLUSI's names for its backups).

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "solver/navier_stokes.hpp"

namespace wingbeat::io {

/// Run bookkeeping that must survive a restart.
struct RunSchedule {
  double next_snapshot = 0.0;  ///< time of the next field snapshot
  double next_series = 0.0;    ///< time of the next .t row
  long snapshots = 0;          ///< snapshots written so far
  std::vector<double> snapshot_times;    ///< their times and file numbers (to rebuild the
  std::vector<double> snapshot_numbers;  ///< series .xmf after a restart)
};

struct CheckpointContent {
  RunSchedule schedule;
  std::string params;  ///< effective parameter file text
  std::map<std::string, std::vector<double>> layers;  ///< state of later layers, by name
};

/// A physical field a later layer keeps in the checkpoint, too big for the `layers` attributes
/// (a passive scalar and its last right-hand side): dataset `fields/NAME`, the global (nz, ny,
/// nx) array in double precision.
using CheckpointField = std::pair<std::string, fft::Field*>;

/// Writes `path` (collective): first `path`.tmp, then an atomic rename. `work` is a field of
/// the grid the solver's compactly stored history is expanded in, one component at a time.
/// `fields` are only read.
void write_checkpoint(const std::string& path, const solver::NavierStokes& ns, const CheckpointContent& c,
                      fft::Field& work, const std::vector<CheckpointField>& fields = {});

/// Reads a checkpoint into ns (whose grid must match) and `fields`, and returns the rest
/// (collective). Throws InputError naming the file when it is unreadable, incomplete, of another
/// grid, or lacks one of the fields.
CheckpointContent read_checkpoint(const std::string& path, solver::NavierStokes& ns,
                                  const std::vector<CheckpointField>& fields = {});

/// Of the given checkpoint files, the one with the largest step that reads as complete;
/// "" if none. Used by `--restart auto`. skipped (if given) receives a line for each candidate
/// passed over (unreadable, incomplete) and each leftover temporary file of an interrupted write.
std::string newest_checkpoint(const std::vector<std::string>& candidates, MPI_Comm comm,
                              std::vector<std::string>* skipped = nullptr);

/// Fault injection for the crash test: if the environment variable
/// WINGBEAT_TEST_KILL_IN_CHECKPOINT=N is set, the N-th checkpoint write of this process is
/// killed with SIGKILL after its temporary file is partly written; with
/// WINGBEAT_TEST_FULL_DISK_AFTER_CHECKPOINT=N, after the N-th checkpoint the process limits
/// every file it writes to 4 KiB (RLIMIT_FSIZE), as a full disk or a quota would.
void set_checkpoint_kill_from_environment();

}  // namespace wingbeat::io

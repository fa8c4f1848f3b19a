#pragma once
/// \file run_folder.hpp
/// One run per output folder. A run writes into its working folder (FLUSI's convention), so
/// two runs started in the same folder — a resubmitted job whose first copy still runs, an
/// orphaned rank of a killed job — would overwrite each other's .t files and checkpoints
/// without a word. The claim makes the second one stop at start-up instead, and checks that the
/// folder can be written at all, before any work is done.

#include <mpi.h>

#include <stdexcept>
#include <string>

namespace wingbeat::io {

/// The folder cannot be used (not writable, or another run holds it). Thrown on every rank.
class RunFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RunFolderClaim {
 public:
  /// Collective. Rank 0 takes an exclusive, non-blocking flock(2) on the folder itself: nothing
  /// is written into it, and the kernel frees the lock the moment the holder dies, even by
  /// SIGKILL, so a killed run never leaves a stale lock behind. Throws RunFolderError on every
  /// rank, naming the folder, when it is not writable or is held by another process. Where the
  /// file system has no flock (some cluster mounts), warning() says so and the run goes on.
  explicit RunFolderClaim(MPI_Comm comm, const std::string& folder = ".");
  ~RunFolderClaim();
  RunFolderClaim(const RunFolderClaim&) = delete;
  RunFolderClaim& operator=(const RunFolderClaim&) = delete;

  /// Empty, or why the folder could not be locked (the run is then not protected).
  const std::string& warning() const { return warning_; }

 private:
  int fd_ = -1;
  std::string warning_;
};

}  // namespace wingbeat::io

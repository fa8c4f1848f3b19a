#include "io/run_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

namespace wingbeat::io {

namespace {

std::string absolute(const std::string& folder) {
  char buffer[PATH_MAX];
  return realpath(folder.c_str(), buffer) ? std::string(buffer) : folder;
}

/// Rank 0's part: "" on success, else the error; the warning where locking is not available.
std::string claim(const std::string& folder, int& fd, std::string& warning) {
  const std::string name = absolute(folder);
  // AT_EACCESS: the effective ids decide, as they do for the files the run will create.
  if (faccessat(AT_FDCWD, folder.c_str(), W_OK | X_OK, AT_EACCESS) != 0)
    return "output folder '" + name + "' is not writable (" + std::strerror(errno) +
           "): run from a folder you can write to";
  fd = open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return "cannot open output folder '" + name + "' (" + std::strerror(errno) + ")";
  if (flock(fd, LOCK_EX | LOCK_NB) == 0) return "";
  const int e = errno;
  if (e == EWOULDBLOCK)
    return "another process holds output folder '" + name +
           "' (a wingbeat run, or a rank of one that was killed and has not ended yet): two runs in "
           "one folder would overwrite each other's files; wait for it to end or run in another folder";
  warning = "output folder '" + name + "' cannot be locked (" + std::strerror(e) +
            "): nothing stops a second run from writing into it";
  return "";
}

}  // namespace

RunFolderClaim::RunFolderClaim(MPI_Comm comm, const std::string& folder) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string error;
  if (rank == 0) error = claim(folder, fd_, warning_);
  int length = static_cast<int>(error.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, comm);
  error.resize(static_cast<std::size_t>(length));
  MPI_Bcast(error.data(), length, MPI_CHAR, 0, comm);
  if (!error.empty()) {
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
    throw RunFolderError(error);
  }
}

RunFolderClaim::~RunFolderClaim() {
  if (fd_ >= 0) close(fd_);  // closing the last descriptor of the open folder frees the lock
}

}  // namespace wingbeat::io

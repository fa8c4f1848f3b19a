#pragma once
/// \file root_print.hpp
/// Printing from the verification programs: rank 0 of MPI_COMM_WORLD speaks, flushed at once
/// so that progress shows in CTest's log while a study runs.

#include <mpi.h>

#include <cstdio>

namespace wingbeat::verification {

inline int world_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

template <class... Args>
void say(const char* fmt, Args... args) {
  if (world_rank() == 0) {
    std::printf(fmt, args...);
    std::fflush(stdout);
  }
}

}  // namespace wingbeat::verification

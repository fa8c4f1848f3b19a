#pragma once
/// \file command_line.hpp
/// What the commands of the wingbeat program share: which rank prints, and numbers from the
/// command line (a bad one is std::invalid_argument naming the option).
#include <mpi.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace wingbeat::app {

inline bool root() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r == 0;
}

inline double number(const std::string& key, const std::string& value) {
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0') throw std::invalid_argument(key + " " + value + ": not a number");
  return v;
}

}  // namespace wingbeat::app

#pragma once
/// \file post.hpp
/// `wingbeat post ...`: post-processing commands on a run's output files (serial, rank 0).

#include <string>
#include <vector>

namespace wingbeat::app {

/// args: everything after "post". Returns the exit code (2 for bad usage or input).
int post(const std::vector<std::string>& args);

}  // namespace wingbeat::app

#pragma once
/// \file post.hpp
/// `wingbeat post cycle-average` and `post bee-units`: serial post commands on text files and
/// numbers (rank 0). Their options are their rows of the post table (post_commands.cpp).

#include <string>
#include <vector>

namespace wingbeat::app {

/// args[0] is the command's name. Each returns the exit code (2 for bad usage or input).
int post_cycle_average(const std::vector<std::string>& args);
int post_bee_units(const std::vector<std::string>& args);

}  // namespace wingbeat::app

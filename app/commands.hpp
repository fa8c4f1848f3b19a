#pragma once
/// \file commands.hpp
/// The commands of the wingbeat program as functions of their arguments (argv[1..]), so that
/// the command table in main.cpp and FLUSI's command line (flusi_command_line.hpp) reach the
/// same code.
#include <string>
#include <vector>

namespace wingbeat::app {

/// `run PARAMS.ini [...]` and `check PARAMS.ini [...]` (args[0] is "run" or "check").
int run_command(const std::vector<std::string>& args);
/// `post CMD ...`: post_args[0] is the post command.
int post_command(const std::vector<std::string>& post_args);

}  // namespace wingbeat::app

#pragma once
/// \file post_run.hpp
/// `wingbeat post pressure | to-body-frame PARAMS.ini ...`: the post commands that rebuild the
/// run from its parameter file — the pressure of a saved state with the run's right-hand side
/// (MODEL.md §6.8), and a field seen from an insect's body frame. Collective.

#include <string>
#include <vector>

namespace wingbeat::app {

/// True if args[0] names one of these commands.
bool is_run_post(const std::vector<std::string>& args);
/// Collective. Returns the exit code (2 for bad usage or input).
int post_run(const std::vector<std::string>& args);

}  // namespace wingbeat::app

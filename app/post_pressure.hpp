#pragma once
/// \file post_pressure.hpp
/// `wingbeat post pressure PARAMS.ini (UX.h5 | --checkpoint FILE)`: the pressure of a saved
/// state with the run's right-hand side (MODEL.md §6.8). Collective.

#include <string>
#include <vector>

namespace wingbeat::app {

/// Collective. Returns the exit code (2 for bad usage or input).
int post_pressure(const std::vector<std::string>& args);

}  // namespace wingbeat::app

#pragma once
/// \file post_turbulence.hpp
/// `wingbeat post hit-plan | turbulence | upsample`: the turbulence chain's post commands (the
/// precursor planner, statistics of saved fields, rescaling and spectral upsampling). They run
/// on every rank (field files are read and written collectively).

#include <string>
#include <vector>

namespace wingbeat::app {

/// True if args[0] names one of these commands.
bool is_turbulence_post(const std::vector<std::string>& args);
/// Collective. Returns the exit code (2 for bad usage or input).
int post_turbulence(const std::vector<std::string>& args);

}  // namespace wingbeat::app

#pragma once
/// \file post_fields.hpp
/// `wingbeat post vorticity | vorabs | q-criterion | divergence | stats | difference |
/// time-average | spectrum | keyvalues | compare-keys | compare-timeseries`: fields derived
/// from saved ones, their statistics and spectra, and FLUSI's regression checks. Collective:
/// field files are read and written by every rank.

#include <string>
#include <vector>

namespace wingbeat::app {

/// True if args[0] names one of these commands.
bool is_field_post(const std::vector<std::string>& args);
/// Collective. Returns the exit code (1 for a comparison that fails, 2 for bad usage or input).
int post_fields(const std::vector<std::string>& args);

}  // namespace wingbeat::app

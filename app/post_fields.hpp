#pragma once
/// \file post_fields.hpp
/// The field post commands: fields derived from a saved velocity, statistics, differences and
/// averages of fields, spectra, and FLUSI's regression checks. Collective: field files are read
/// and written by every rank. args[0] is the command's name; its options are its row of the
/// post table (post_commands.cpp). Bad usage is std::invalid_argument, bad input io::InputError
/// (run_collective makes them exit 2).
#include <string>
#include <vector>

namespace wingbeat::app {

/// vorticity, vorabs, q-criterion, divergence (by args[0]).
int post_velocity_derived(const std::vector<std::string>& args);
int post_stats(const std::vector<std::string>& args);
int post_difference(const std::vector<std::string>& args);
int post_time_average(const std::vector<std::string>& args);
int post_spectrum(const std::vector<std::string>& args);
int post_keyvalues(const std::vector<std::string>& args);
/// These two return 1 for files that differ by FLUSI's rule.
int post_compare_keys(const std::vector<std::string>& args);
int post_compare_timeseries(const std::vector<std::string>& args);

}  // namespace wingbeat::app

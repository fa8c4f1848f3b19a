#pragma once
/// \file post_campaign_free.hpp
/// The free-flight part of `wingbeat post campaign-stats` (the paper's Fig. 9): from each
/// realization's body.t, |Ω_b|(t) and its components on a common time grid with the ensemble
/// mean ± σ per state, the last cycles' means per component as box statistics, |u_b|/u∞, and
/// the body angles' ensemble mean and σ at the end.

#include <filesystem>
#include <string>
#include <vector>

namespace wingbeat::app {

struct CampaignGroup {
  std::string name, series;  ///< the state's folder ("laminar" for the reference); A, B or -
  double intensity = 0, integral = 0;
  std::vector<std::filesystem::path> runs;
};

/// Writes free_flight_omega.csv, free_flight_realizations.csv, free_flight_states.csv,
/// free_flight_end.csv and free_flight.md into `out`; returns false (writing nothing) when no
/// run has a body.t. Runs whose body.t is missing or ends before beat `last` are left out and named.
bool free_flight_tables(const std::vector<CampaignGroup>& groups, int first, int last, double period,
                        const std::filesystem::path& out);

}  // namespace wingbeat::app

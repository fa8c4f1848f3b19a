#pragma once
/// \file post_campaign.hpp
/// `wingbeat post campaign-stats DIR`: ensemble statistics of a campaign folder (docs/guide/campaigns.md).
/// Runs on one process (rank 0): it reads text files only.

#include <string>
#include <vector>

namespace wingbeat::app {

/// Returns the exit code (2 for bad usage or input, 1 for a table that cannot be written).
int post_campaign(const std::vector<std::string>& args);

}  // namespace wingbeat::app

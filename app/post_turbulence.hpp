#pragma once
/// \file post_turbulence.hpp
/// `wingbeat post hit-plan | turbulence | upsample`: the turbulence chain's post commands (the
/// precursor planner, statistics of saved fields, rescaling and spectral upsampling). They run
/// on every rank (field files are read and written collectively); args[0] is the command's
/// name, its options its row of the post table (post_commands.cpp).
#include <string>
#include <vector>

namespace wingbeat::app {

int post_hit_plan(const std::vector<std::string>& args);
int post_turbulence_stats(const std::vector<std::string>& args);
int post_upsample(const std::vector<std::string>& args);

}  // namespace wingbeat::app

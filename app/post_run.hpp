#pragma once
/// \file post_run.hpp
/// `wingbeat post pressure | to-body-frame PARAMS.ini ...`: the post commands that rebuild the
/// run from its parameter file — the pressure of a saved state with the run's right-hand side
/// (MODEL.md §6.8), and a field seen from an insect's body frame. Collective; args[0] is the
/// command's name, its options its row of the post table (post_commands.cpp).
#include <string>
#include <vector>

namespace wingbeat::app {

int post_pressure(const std::vector<std::string>& args);
int post_to_body_frame(const std::vector<std::string>& args);

}  // namespace wingbeat::app

#pragma once
/// \file flusi_post_fields.hpp
/// FLUSI's --postprocess field modes with FLUSI's arguments and file conventions (dataset names,
/// single precision, time attribute): --vorticity, --vor-abs, --divergence, --time-avg.
#include <string>
#include <vector>

namespace wingbeat::app {

struct FlusiFieldMode {
  const char* flusi;      ///< the mode, e.g. "--vor-abs"
  const char* arguments;  ///< FLUSI's arguments after it
  int (*run)(const std::vector<std::string>& args);  ///< args[0] is the mode
};
const std::vector<FlusiFieldMode>& flusi_field_modes();
/// Runs a mode collectively: bad input is exit 2 with the message and FLUSI's usage of the mode.
int run_flusi_field_mode(const FlusiFieldMode& mode, const std::vector<std::string>& args);

}  // namespace wingbeat::app

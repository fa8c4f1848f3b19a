#pragma once
/// \file flusi_command_line.hpp
/// FLUSI's command line (src/flusi.f90), so that a `flusi` link to `wingbeat` runs FLUSI's
/// scripts and job files unchanged:
///   flusi PARAMS.ini                      a run (FLUSI: any first argument containing ".ini")
///   flusi --dry-run PARAMS.ini            the masks only
///   flusi --postprocess --MODE ARGS...    (or -p) FLUSI's post-processing tools that Wingbeat has
/// Each of these writes FLUSI's `return` file at its end (0: done, 1: failed), which FLUSI's
/// test scripts read instead of the exit code.
#include <string>
#include <vector>

namespace wingbeat::app {

/// Runs a FLUSI form; args are argv[1..]. Returns the exit code (also written to `return`).
int flusi_command(const std::vector<std::string>& args);

/// FLUSI's --postprocess modes Wingbeat answers, with the `wingbeat post` command each becomes.
struct FlusiPostMode {
  const char* flusi;
  const char* wingbeat;
  const char* arguments;  ///< FLUSI's arguments after the mode, which Wingbeat's command takes as they are
};
const std::vector<FlusiPostMode>& flusi_post_modes();

}  // namespace wingbeat::app

#pragma once
// The `run` and `check` commands.
#include <string>

namespace wingbeat::app {

struct RunOptions {
  std::string params;
  std::string restart;  ///< "", a checkpoint file, or "auto" (the newest complete one here)
  bool strict = false;
  bool dry_run = false;  ///< draw the solids at the tsave times only (FLUSI --dry-run)
};

/// Exit codes: 0 done (or stopped cleanly with a checkpoint), 2 bad input (nothing written),
/// 3 numerical failure (CFL > 1 or non-finite; last good state checkpointed).
int run(const RunOptions& o);
int check(const RunOptions& o);

}  // namespace wingbeat::app

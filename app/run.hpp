#pragma once
// The `run` and `check` commands.
#include <string>
#include <vector>

#include "io/run_config.hpp"

namespace wingbeat::app {

struct RunOptions {
  std::string params;
  std::string restart;  ///< "", a checkpoint file, or "auto" (the newest complete one here)
  bool strict = false;
  bool dry_run = false;  ///< draw the solids at the tsave times only (FLUSI --dry-run)
  int ranks = 0;  ///< check: the rank count of the memory estimate (0: this launch's)
  bool replace_outputs = false;  ///< a fresh run may replace an earlier run's outputs here (--force; FLUSI's form)
};

/// Exit codes: 0 done (or stopped cleanly with a checkpoint), 2 bad input (nothing written),
/// 3 numerical failure (CFL > 1 or non-finite; last good state checkpointed).
int run(const RunOptions& o);
int check(const RunOptions& o);
/// Comment lines (';') with the memory per rank at each of `ranks` and the step count a case will
/// take (io/run_estimate.hpp): `check` and `case` print them before a run.
std::string estimate_text(const io::RunConfig& c, std::vector<int> ranks);

}  // namespace wingbeat::app

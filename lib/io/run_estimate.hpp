#pragma once
/// \file run_estimate.hpp
/// What a run will cost before it starts: the memory of its largest rank and its steps per
/// wing beat, from measured constants, and the warnings a grid too coarse for its insect
/// deserves. `wingbeat check` and `wingbeat case` print them; docs/results/performance.md
/// holds the measurements the constants come from and the large-grid check of the model.

#include <string>
#include <vector>

#include "io/run_config.hpp"

namespace wingbeat::io {

/// Peak resident memory per rank: bytes per point of the rank's slab plus the process before any
/// field (22 MB). Measured on the coarse tethered bee (192 x 128 x 128, 20 steps, 2026-12-18):
/// 310.4 MB at 1 rank, 185.3 MB per rank at 2 ranks, whose transposes add MPI's buffers. The
/// R/96 bee peaked 5.7 % (1 rank) and 7.8 % (2 ranks) below these (docs/results/performance.md).
inline constexpr double kBytesPerSlabPointOneRank = 92.0, kBytesPerSlabPointRanks = 104.0, kBaseBytesPerRank = 22e6;
inline constexpr double bytes_per_slab_point(int ranks) {
  return ranks > 1 ? kBytesPerSlabPointRanks : kBytesPerSlabPointOneRank;
}
/// The largest velocity a bee run's CFL rule sees, in R f: measured at R/32 (the campaigns'
/// step count uses the same number, campaign::CostModel::run_u_max).
inline constexpr double kBeeMaxVelocity = 7.2;

struct RunEstimate {
  int ranks = 1;
  long points = 0;
  long largest_slab_planes = 0;  ///< z planes of the largest rank (FFTW-MPI's blocks of ceil(nz / ranks))
  double bytes_per_rank = 0.0;   ///< of the largest rank
  double dt = 0.0;               ///< the step at max|u| = u_max, 0 where no rule gives one
  std::string dt_bound;          ///< which rule sets dt: "dt_fixed", "CFL", "CFL_eta C_eta", "dt_max"
  double u_max = 0.0;            ///< the velocity assumed for the CFL rule (0: none assumed)
  double steps = 0.0;            ///< to Tmax at that dt (0 if unknown)
};

/// The estimate at `ranks` ranks. A bee run assumes max|u| = kBeeMaxVelocity, any other run
/// the largest mean-flow component (steps then 0 if there is none and dt is not fixed).
RunEstimate estimate_run(const RunConfig& c, int ranks);

/// One line each for what makes the case's numbers meaningless, although it runs: an insect's
/// wing thicker, or a grid coarser, than the project's coarsest bee case (0.25 R at R/16).
std::vector<std::string> resolution_warnings(const RunConfig& c);

}  // namespace wingbeat::io

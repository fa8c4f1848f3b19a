#pragma once
/// \file campaign_task.hpp
/// One task of a campaign, run by `wingbeat campaign FILE --task ID` (what both launchers
/// start): it prepares its folder (parameter file, inflow fields), starts the run, resuming
/// from the folder's checkpoint where there is one, and leaves a marker saying how it ended.
/// A finished task is never run again.

#include <string>
#include <vector>

#include "campaign/campaign_plan.hpp"

namespace wingbeat::app {

struct TaskStatus {
  bool done = false, failed = false, checkpoint = false;  ///< a checkpoint: an interrupted run resumes
  std::string detail;        ///< the marker's text: how it ended
  double core_hours = 0.0;   ///< measured, once done
};

TaskStatus task_status(const campaign::Task& t);

/// Runs one task (a precursor, a realization, the laminar run); returns its exit status.
int execute_task(const campaign::CampaignConfig& c, const campaign::CampaignPlan& plan, const campaign::Task& t);

/// The statistics and figures of the campaign folder (rerunnable: they read only the folders).
int execute_stats(const campaign::CampaignConfig& c);

/// Writes the Slurm scripts of every unfinished task and, unless dry_run, submits them:
/// a job array per task kind and a statistics job that waits for them all.
int submit_slurm(const campaign::CampaignConfig& c, const campaign::CampaignPlan& plan, bool dry_run);

/// `wingbeat campaign ...`, args[0] = "campaign" (before MPI starts: the campaign's own process
/// starts the runs). Its options are its row of the command table (main.cpp).
int campaign_command(const std::vector<std::string>& args);

}  // namespace wingbeat::app

#pragma once
// What a compare folder holds besides its members' folders — charts/*.png, report.json and
// report.md — made from the members' folders once every member has ended, however they ran
// (in lockstep in one process, or spread over MPI ranks).
#include <filesystem>
#include <string>
#include <vector>

#include "app/compare/plan.h"
#include "app/compare/run.h"

namespace overtop::app {

/// How the members ran and what video the compare made of them.
struct CompareRunInfo {
  double wall_time_s = 0.0;
  int frames = 0;          // frames of compare.mp4 (0: none)
  bool video = true;       // compare.mp4 was asked for and written
  std::string video_note;  // why there is no compare.mp4, when it was asked for
  int ranks = 1;           // MPI ranks the members were spread over (1: one process)
};

/// Writes the charts and the reports into `outcome.folder` from `folders` (one per member, in
/// the plan's order). A chart that cannot be drawn fails the compare (outcome) but not the
/// reports, which say why.
void write_compare_outputs(const ComparePlan& plan, const CompareOptions& options,
                           const std::vector<std::filesystem::path>& folders, const CompareRunInfo& info,
                           CompareOutcome& outcome);

}  // namespace overtop::app

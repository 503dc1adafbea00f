#include "app/cluster/spread_compare.h"

#include <omp.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <mutex>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/cluster/member_dispatch.h"
#include "app/compare/outputs.h"
#include "app/compare/video_grid.h"
#include "app/io/atomic_file.h"
#include "app/run/interrupt.h"
#include "app/run/run_folder.h"

namespace overtop::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kMemberVideo = "video.mp4";

// What a member writes when it runs alone: its run folder as `overtop run` writes it, with the
// base preset's pictures (the plan's members have none: in one process the compare draws them)
// at the size of its tile in compare.mp4, or none when there is no compare.mp4.
Preset member_preset(const ComparePlan& plan, const CompareMember& m, const std::optional<render::FrameGrid>& grid) {
  Preset p = m.preset;
  p.output.video = plan.base.output.video;
  p.output.png = plan.base.output.png;
  p.output.render = compare_render_spec(plan);  // every tile in the one colour range
  p.output.range_given = true;
  if (grid) {
    p.output.width = p.output.render.width = grid->tile_width;
    p.output.height = p.output.render.height = grid->tile_height;
  } else {
    p.output.video = false;
    p.output.png = false;
  }
  p.output.vtk = false;  // VTK stays a per-run output (`overtop run`), as in the one-process compare
  p.output.charts.clear();  // no chart strip in a tile, as in the one-process compare's frames
  // resolved.json says what the member's folder holds.
  nlohmann::json& out = p.resolved["output"];
  out["video"] = p.output.video;
  out["png"] = p.output.png;
  out["width"] = p.output.width;
  out["height"] = p.output.height;
  out["range"] = {p.output.render.range.min, p.output.render.range.max};
  out["charts"] = nlohmann::json::array();
  return p;
}

// A member that threw before writing its summary still gets one, so the report says why.
void write_failure_summary(const fs::path& folder, const std::string& message) {
  if (fs::exists(folder / "summary.json")) return;
  try {
    write_file_atomically(folder / "summary.json",
                          nlohmann::json{{"status", "failed"}, {"message", message}}.dump(2) + "\n");
  } catch (const std::exception&) {  // the folder is unwritable: the report says "not run" then
  }
}

// How a member ended, from its summary.json: the ranks hand results over through the folders.
struct MemberEnd {
  RunStatus status = RunStatus::Interrupted;  // no summary: it never started
  std::string message;
};

MemberEnd member_end(const fs::path& folder) {
  std::ifstream f(folder / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(f, nullptr, false);
  if (!s.is_object()) return {};
  const std::string status = s.value("status", "");
  const RunStatus ended = status == "completed"                        ? RunStatus::Completed
                          : status == "interrupted" || status.empty() ? RunStatus::Interrupted
                                                                      : RunStatus::Failed;
  return {ended, s.value("message", "")};
}

}  // namespace

CompareOutcome run_compare_spread(const ComparePlan& plan, const CompareOptions& options, const MpiSession& mpi) {
  CompareOutcome outcome;
  const auto wall_start = Clock::now();
  const std::size_t n = plan.members.size();

  // The folders, on rank 0 only: a numbered default folder must be claimed once.
  std::vector<fs::path> folders;
  std::string problem;
  if (mpi.is_root()) {
    try {
      outcome.folder = prepare_run_folder(options.base, plan.base.spec.name + "-compare", options.out,
                                          options.overwrite);
      for (const CompareMember& m : plan.members)
        folders.push_back(prepare_run_folder(outcome.folder / "runs", m.slug, std::nullopt, false));
    } catch (const RunFolderError& e) {
      problem = e.what();
    }
  }
  problem = mpi.share_from_root(problem);
  if (!problem.empty()) throw RunFolderError(problem);
  outcome.folder = mpi.share_from_root(outcome.folder.string());
  if (!mpi.is_root())
    for (const CompareMember& m : plan.members) folders.push_back(outcome.folder / "runs" / m.slug);

  const bool pictures = plan.base.output.video || plan.base.output.png;
  const std::optional<render::FrameGrid> grid = pictures ? compare_grid(plan) : std::nullopt;
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  if (!mpi.is_root()) omp_set_num_threads(threads);

  std::mutex print;
  auto run_member = [&](std::size_t k) {
    const CompareMember& m = plan.members[k];
    const auto start = Clock::now();
    RunOptions run_options;
    run_options.out = folders[k];
    run_options.quiet = true;
    run_options.label = m.label;
    RunOutcome r;
    try {
      r = run_case(member_preset(plan, m, grid), run_options);
    } catch (const std::exception& e) {
      r.status = RunStatus::Failed;
      r.message = e.what();
      write_failure_summary(folders[k], r.message);
    }
    if (options.quiet) return;
    std::lock_guard lock(print);
    std::cerr << fmt::format("overtop compare: member {}/{} \"{}\" on rank {}: {}{} ({:.1f} s)\n", k + 1, n, m.label,
                             mpi.rank(), status_name(r.status), r.message.empty() ? "" : ": " + r.message,
                             std::chrono::duration<double>(Clock::now() - start).count());
  };
  const std::vector<int> ran_on = dispatch_members(mpi, n, run_member, interrupt_flag(), threads);

  int status = 0;
  if (mpi.is_root()) {
    // The compare's status is the worst of the members': failed, then interrupted.
    outcome.status = RunStatus::Completed;
    for (std::size_t k = 0; k < n; ++k) {
      const MemberEnd end =
          ran_on[k] < 0 ? MemberEnd{RunStatus::Interrupted, "not started: the compare was stopped"} : member_end(folders[k]);
      const bool worse = (end.status == RunStatus::Failed && outcome.status != RunStatus::Failed) ||
                         (end.status == RunStatus::Interrupted && outcome.status == RunStatus::Completed);
      if (worse) {
        outcome.status = end.status;
        outcome.message = "\"" + plan.members[k].label + "\": " + end.message;
      }
    }
    CompareRunInfo info;
    info.ranks = mpi.size();
    info.video = plan.base.output.video && grid.has_value();
    if (plan.base.output.video && !grid) info.video_note = no_grid_note(plan);
    if (info.video) {
      try {
        info.frames = tile_member_videos(folders, kMemberVideo, *grid, plan.base.output.width,
                                         plan.base.output.height, plan.base.output.fps,
                                         outcome.folder / "compare.mp4");
      } catch (const std::exception& e) {
        info.video = false;
        info.video_note = std::string("compare.mp4 failed: ") + e.what();
        if (outcome.status == RunStatus::Completed) {
          outcome.status = RunStatus::Failed;
          outcome.message = info.video_note;
        }
      }
    }
    outcome.frames = info.frames;
    info.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
    write_compare_outputs(plan, options, folders, info, outcome);
    status = static_cast<int>(outcome.status);
  }
  outcome.status = static_cast<RunStatus>(mpi.share_from_root(status));
  return outcome;
}

}  // namespace overtop::app

#include "app/run/profile_table.h"

#include <algorithm>

#include <fmt/format.h>

namespace overtop::app {

namespace {

// The stages that ran. Output fields run at output instants, outside Simulation::step, so they
// are listed but not part of the sum that the measured step time is set against.
bool in_step(solver::Stage s) { return s != solver::Stage::OutputFields; }

}  // namespace

std::string format_profile_table(const solver::StepProfile& profile) {
  double in_steps = 0.0;
  for (std::size_t k = 0; k < solver::kStageCount; ++k)
    if (in_step(static_cast<solver::Stage>(k))) in_steps += profile.seconds[k];
  const double steps = static_cast<double>(std::max<std::int64_t>(profile.steps, 1));
  std::string out = fmt::format("stage profile ({} steps, wall s)\n", profile.steps);
  out += fmt::format("{:<22}{:>12}{:>9}{:>12}\n", "stage", "seconds", "share", "ms/step");
  for (std::size_t k = 0; k < solver::kStageCount; ++k) {
    if (profile.calls[k] == 0) continue;
    const auto stage = static_cast<solver::Stage>(k);
    const double s = profile.seconds[k];
    const std::string share =
        in_step(stage) && in_steps > 0.0 ? fmt::format("{:.1f} %", 100.0 * s / in_steps) : "";
    out += fmt::format("{:<22}{:>12.3f}{:>9}{:>12.4f}\n", solver::stage_name(stage), s, share, 1e3 * s / steps);
  }
  out += fmt::format("{:<22}{:>12.3f}{:>9}{:>12.4f}\n", "sum of step stages", in_steps, "", 1e3 * in_steps / steps);
  out += fmt::format("{:<22}{:>12.3f}{:>9}{:>12.4f}\n", "whole steps", profile.step_seconds, "",
                     1e3 * profile.step_seconds / steps);
  return out;
}

nlohmann::json stage_seconds_json(const solver::StepProfile& profile) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t k = 0; k < solver::kStageCount; ++k)
    if (profile.calls[k] > 0) j[std::string(solver::kStageNames[k])] = profile.seconds[k];
  return j;
}

}  // namespace overtop::app

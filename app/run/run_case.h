#pragma once
// `overtop run`: one preset into one run folder — resolved.json, CSVs, frames/video/VTK and
// summary.json — with the solver on this thread and the renderer on its own. `CaseRun` is the
// part of that pipeline a run folder needs (simulation, recorder, summary), so that `compare`
// drives several of them in lockstep and writes each member's folder exactly as `run` does.
#include <atomic>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/preset/preset_loader.h"
#include "app/run/run_recorder.h"
#include "render/render_spec.h"
#include "solver/simulation.h"

namespace overtop::app {

struct RunOptions {
  std::filesystem::path base = "out";           // default parent of run folders
  std::optional<std::filesystem::path> out;     // --out
  bool overwrite = false;
  bool quiet = false;
  bool profile = false;                         // --profile: print the stage table at the end
  std::string label;                            // overlay label (compare members)
  std::optional<std::filesystem::path> resume;  // --resume: continue the run in this folder
};

/// The restart file in a run folder (output.checkpoint_every, and at Ctrl-C or SIGTERM).
inline constexpr const char* kRestartFileName = "restart.bin";
/// A completed run's last periodic restart file, kept so that `run --resume DIR --set
/// duration=T` can run it longer.
inline constexpr const char* kLastCheckpointFileName = "last_checkpoint.bin";

enum class RunStatus { Completed, Interrupted, Failed };

struct RunOutcome {
  std::filesystem::path folder;
  RunStatus status = RunStatus::Failed;
  std::string message;  // why it failed or stopped
  int frames = 0;
  solver::StepProfile profile;  // wall s per stage (summary.json's stage_seconds)
};

const char* status_name(RunStatus s);  // "completed" | "interrupted" | "failed" (summary.json)

// The colour range and map a preset's frames use: the preset's, or from physical scales.
render::RenderSpec resolve_render_spec(const Preset& preset);
render::OverlayInfo overlay_info(const Preset& preset, const std::string& label);

/// One simulation writing one run folder: resolved.json when made, a CSV row per output
/// instant, summary.json at the end. Used from one thread at a time (not necessarily the one
/// that made it).
class CaseRun {
 public:
  /// Writes `folder`/resolved.json and sets up the simulation and the CSVs in `folder`.
  CaseRun(const Preset& preset, const std::filesystem::path& folder);
  /// Continues a run in `folder` from a restart file: the simulation from `solver_state`, the
  /// CSVs and averages from `recorder_state` (RunRecorder's part of the file). resolved.json is
  /// left as it is. Throws solver::RestartError when the states do not fit the preset.
  CaseRun(const Preset& preset, const std::filesystem::path& folder, std::string_view solver_state,
          solver::StateReader& recorder_state);
  /// The recorder's part of a restart file (its CSVs' lengths and accumulators).
  void save_recorder_state(solver::StateWriter& w) const { recorder_->save_state(w); }

  /// Steps to the first step at or past `instant` (or until `stop`). False when the run stopped
  /// or failed there; status() and message() say which. Adds the time taken to busy_seconds().
  bool advance_to(double instant, const std::atomic<bool>* stop);
  /// One row in every CSV for the instant just reached; the probe read-outs for the overlay.
  std::vector<solver::ProbeReading> record();
  /// Marks the run as stopped from outside (another compare member failed).
  void stop(RunStatus status, const std::string& message);
  /// summary.json, with `wall_seconds` as the run's wall time.
  void write_summary(int frames, double wall_seconds) const;

  const Preset& preset() const { return preset_; }
  const std::filesystem::path& folder() const { return folder_; }
  solver::Simulation& simulation() { return *sim_; }
  const solver::Simulation& simulation() const { return *sim_; }
  RunStatus status() const { return status_; }
  const std::string& message() const { return message_; }
  /// Stopped inside a step (an ISPH Poisson solve): the state is not one a step ends with.
  bool stopped_mid_step() const { return status_ == RunStatus::Interrupted && !report_.message.empty(); }
  /// Wall time spent constructing, stepping and recording this run, in s.
  double busy_seconds() const { return busy_seconds_; }

 private:
  Preset preset_;
  std::filesystem::path folder_;
  std::unique_ptr<solver::Simulation> sim_;
  std::unique_ptr<RunRecorder> recorder_;
  solver::StepReport report_;
  RunStatus status_ = RunStatus::Completed;
  std::string message_;
  double busy_seconds_ = 0.0;
};

// Throws RunFolderError for an unusable folder or, with options.resume, an unusable restart
// file (bad input); failures after the folder exists are reported in the outcome and in
// summary.json, with everything written so far kept.
RunOutcome run_case(const Preset& preset, const RunOptions& options);

}  // namespace overtop::app

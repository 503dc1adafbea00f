#pragma once
// `overtop run`: one preset into one run folder — resolved.json, CSVs, frames/video/VTK and
// summary.json — with the solver on this thread and the renderer on its own.
#include <filesystem>
#include <optional>
#include <string>

#include "app/preset_loader.h"
#include "render/render_spec.h"

namespace overtop::app {

struct RunOptions {
  std::filesystem::path base = "out";           // default parent of run folders
  std::optional<std::filesystem::path> out;     // --out
  bool overwrite = false;
  bool quiet = false;
  std::string label;                            // overlay label (compare members)
};

enum class RunStatus { Completed, Interrupted, Failed };

struct RunOutcome {
  std::filesystem::path folder;
  RunStatus status = RunStatus::Failed;
  std::string message;  // why it failed or stopped
  int frames = 0;
};

const char* status_name(RunStatus s);  // "completed" | "interrupted" | "failed" (summary.json)

// The colour range and map a preset's frames use: the preset's, or from physical scales.
render::RenderSpec resolve_render_spec(const Preset& preset);
render::OverlayInfo overlay_info(const Preset& preset, const std::string& label);

// Throws RunFolderError for an unusable folder (bad input); failures after the folder exists
// are reported in the outcome and in summary.json, with everything written so far kept.
RunOutcome run_case(const Preset& preset, const RunOptions& options);

}  // namespace overtop::app

#pragma once
// `overtop gui [PRESET]`: the interactive workstation. The main thread is the render/GUI
// thread: it owns the window, the FrameRenderer (OSMesa; particles and recorded overlay in one
// ImGui context, the panels in a second, DESIGN §3) and the video encoder, and is the only
// thread that calls ImGui or GL. The solver runs on GuiSolver's thread and receives the panels'
// edits as GuiCommands. Each window frame: events → (script action) → panels → scene →
// panels over scene → the finished frame to the window, and to the PNG/MP4 when asked.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace overtop::app {

struct GuiOptions {
  std::string preset;              // opened at start when not empty
  std::vector<std::string> sets;   // --set overrides, kept for every restart
  std::optional<std::filesystem::path> script;
  int width = 1280;                // window, pixels (panels included)
  int height = 720;
};

struct GuiOutcome {
  int exit_code = 0;   // 0, 1 (a script action failed: see message), 2 (bad input in the script)
  std::string message;
  int window_frames = 0;
  double seconds = 0.0;  // wall time the window was open
};

/// Runs the window until it is closed, `quit`, or Ctrl-C. Throws NoDisplayError (window.h)
/// when there is no display; bad presets and scripts are refused before the window opens with
/// exit_code 2 and the problems in `message`.
GuiOutcome run_gui(const GuiOptions& options);

}  // namespace overtop::app

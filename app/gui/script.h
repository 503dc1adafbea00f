#pragma once
// `overtop gui --script FILE`: UI actions played one per window frame, as a user would click
// them, for tests and demos. One action a line; `#` starts a comment. The format is in the
// README (section `gui`). The whole file is read and checked before the window opens.
#include <filesystem>
#include <string>
#include <vector>

#include "app/preset/problem.h"

namespace overtop::app {

enum class GuiActionKind {
  Open,              // open PATH
  Set,               // set KEY=VALUE       (a --set override, from the next restart on)
  SurfaceViscosity,  // surface_viscosity on|off|toggle
  NuS,               // nu_s VALUE          (m²/s)
  Scheme,            // scheme wcsph|isph
  Dr0,               // dr0 VALUE           (m)
  Split,             // split on|off
  Field,             // field NAME
  Colormap,          // colormap NAME
  Range,             // range MIN MAX | range auto
  Style,             // style particles|fluid
  Camera,            // camera NAME         (as the View panel's camera list)
  Chart,             // chart PROBE.COLUMN on|off
  ScrollPanels,      // scroll_panels top|bottom
  Play, Pause, Step, Restart,
  Wait,              // wait SECONDS        (simulated time shown)
  WaitFrames,        // wait_frames N       (window frames)
  Screenshot,        // screenshot PATH     (PNG)
  Record,            // record PATH | record stop
  Quit,
};

struct GuiAction {
  GuiActionKind kind = GuiActionKind::Quit;
  std::string text;      // path, key=value, name, on/off/toggle, "auto", "stop"
  double a = 0.0, b = 0.0;
  int line = 0;
};

struct GuiScript {
  std::vector<GuiAction> actions;
  std::vector<Problem> problems;  // one per bad line; the script is not played when any
};

/// Parse `text` (the file's contents); problems name `file` and the line.
GuiScript parse_gui_script(const std::string& text, const std::string& file);
/// Scripts are a few dozen lines; a larger file (a log given by mistake, /dev/zero) is refused
/// before it fills memory. Read in chunks, since a pipe or device has no size to check first.
inline constexpr std::size_t kMaxGuiScriptBytes = 1u << 20;
/// Read and parse `file`; one problem, and no actions, when it is not a readable file of at
/// most `max_bytes`.
GuiScript read_gui_script(const std::filesystem::path& file, std::size_t max_bytes = kMaxGuiScriptBytes);

}  // namespace overtop::app

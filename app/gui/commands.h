#pragma once
// What the GUI asks of its solver thread (STYLE §5): small commands in a queue, applied by the
// solver thread between steps, never while one is in progress. The render thread never
// touches a Simulation; everything it changes in the physics goes through a Restart.
#include <variant>
#include <vector>

#include "app/preset/preset_loader.h"

namespace overtop::app {

/// Advance output instant after output instant until paused (or the preset's duration).
struct GuiPlay {};
/// Stop after the step in progress.
struct GuiPause {};
/// One more output instant, then pause.
struct GuiStep {};
/// Throw the running case(s) away and start these from t = 0: one member, or two side by side
/// (split view: surface viscosity off and on). Scheme, dr0 and ν_S edits arrive this way.
struct GuiRestart {
  std::vector<Preset> members;
  bool play = true;
};
/// End the solver thread.
struct GuiQuit {};

using GuiCommand = std::variant<GuiPlay, GuiPause, GuiStep, GuiRestart, GuiQuit>;

}  // namespace overtop::app

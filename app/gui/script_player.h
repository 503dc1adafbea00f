#pragma once
// `overtop gui --script`: plays a parsed script (script.h) one action per window frame, as a
// user would click, through the same GuiState and GuiRecorder calls the panels and keys make,
// so that a script exercises what a click does. Time in a script is simulated time shown.
#include <cstddef>
#include <string>

#include "app/gui/gui_state.h"
#include "app/gui/recorder.h"
#include "app/gui/script.h"

namespace overtop::app {

class GuiScriptPlayer {
 public:
  /// `file` names the script in the messages of actions that fail.
  GuiScriptPlayer(GuiScript script, std::string file);

  /// Plays the current action, or goes on waiting in it. True when something ran that should be
  /// drawn before the next action (anything but a `wait` still waiting). An action the case
  /// refuses (a preset that does not load, an unknown field) ends the session with exit code 2;
  /// a screenshot or recording that fails is the session's to end, with 1 (take_failure()).
  bool step(GuiState& state, GuiRecorder& recorder);

 private:
  bool wait(GuiState& state, double seconds);  // true when done

  GuiScript script_;
  std::string file_;
  std::size_t at_ = 0;
  bool wait_started_ = false;
  double wait_until_ = 0.0;  // s, simulated
  int waited_frames_ = 0;
  int idle_waits_ = 0;
};

}  // namespace overtop::app

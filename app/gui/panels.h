#pragma once
// The panel column left of the scene — Case, Run, View, Physics, Output, Plots, Keys — and the
// keyboard shortcuts, drawn with ImGui in the panels' context on the render thread. Widgets
// show GuiState and change it only through its mutators (and GuiRecorder's), the calls a
// --script line makes too. The panels own only what ImGui edits in place: the text fields.
#include <array>
#include <cstdint>
#include <vector>

#include "app/gui/gui_state.h"
#include "app/gui/recorder.h"

namespace overtop::app {

constexpr int kPanelWidth = 340;       // px, left of the scene
constexpr float kPanelFontPx = 15.0f;

class GuiPanels {
 public:
  GuiPanels(GuiState& state, GuiRecorder& recorder);

  /// GLFW keys pressed since the last frame, as shortcuts for the panels' buttons; none while
  /// a text field has the keyboard. Within an ImGui frame of the panels' context.
  void apply_keys(const std::vector<int>& keys);
  /// The column, `height` px tall; `fps` is the window's frames per second, shown under Case.
  void draw(int height, double fps);

 private:
  void case_panel(double fps);
  void run_panel();
  void view_panel();
  void physics_panel();
  void output_panel();
  void plots_panel();

  GuiState& state_;
  GuiRecorder& recorder_;
  std::array<char, 1024> preset_path_{}, screenshot_path_{}, record_path_{};
  std::uint64_t opened_ = 0;  // the GuiState::opened() that preset_path_ shows
};

}  // namespace overtop::app

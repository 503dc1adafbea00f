#pragma once
// Mouse, keys, scroll and text from the GLFW window, handed to the panels' ImGui context.
// GLFW calls the callbacks from glfwPollEvents() on the render thread; they only record what
// happened, and feed() puts it into ImGuiIO just before ImGui::NewFrame (the panels' context
// is not current during polling: the overlay's may be). No imgui_impl_glfw: its GL half would
// pull libGL in beside libOSMesa (DESIGN §3), and its platform half reads the current context.
#include <array>
#include <string>
#include <vector>

struct GLFWwindow;
struct ImGuiIO;

namespace overtop::app {

class GuiInput {
 public:
  /// Installs the callbacks on `window` (its user pointer is set to this object).
  explicit GuiInput(GLFWwindow* window);

  /// Everything recorded since the last call, into `io`, with `delta_time` in s.
  void feed(ImGuiIO& io, float delta_time);
  /// GLFW key codes pressed since the last take_presses() (for shortcuts), in order.
  std::vector<int> take_presses();
  /// True when anything arrived since the last call, expose and resize included (the window
  /// needs redrawing).
  bool take_activity();

  // Called by the GLFW callbacks.
  void on_key(int key, int action, int mods);
  void on_char(unsigned codepoint);
  void on_mouse_button(int button, int action);
  void on_cursor(double x, double y);
  void on_scroll(double dx, double dy);
  void on_focus(bool focused);
  void on_damage();

 private:
  GLFWwindow* window_;
  std::array<bool, 512> keys_{};
  std::array<bool, 5> just_pressed_{};
  std::vector<unsigned> chars_;
  std::vector<int> presses_;
  float mouse_x_ = -1e30f, mouse_y_ = -1e30f;  // ImGui's "no mouse"
  float wheel_ = 0.0f, wheel_h_ = 0.0f;
  bool ctrl_ = false, shift_ = false, alt_ = false, super_ = false;
  bool focus_changed_ = false, focused_ = true;
  bool keymap_set_ = false;
  bool activity_ = true;
};

}  // namespace overtop::app

#include "app/gui/input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

namespace overtop::app {

namespace {

GuiInput& input_of(GLFWwindow* w) { return *static_cast<GuiInput*>(glfwGetWindowUserPointer(w)); }

}  // namespace

GuiInput::GuiInput(GLFWwindow* window) : window_(window) {
  glfwSetWindowUserPointer(window, this);
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int mods) {
    input_of(w).on_key(key, action, mods);
  });
  glfwSetCharCallback(window, [](GLFWwindow* w, unsigned c) { input_of(w).on_char(c); });
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int) {
    input_of(w).on_mouse_button(button, action);
  });
  glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) { input_of(w).on_cursor(x, y); });
  glfwSetCursorEnterCallback(window, [](GLFWwindow* w, int entered) {
    if (!entered) input_of(w).on_cursor(-1e30, -1e30);
  });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double dx, double dy) { input_of(w).on_scroll(dx, dy); });
  // Exposed or resized: the frame must be put on screen again.
  glfwSetWindowRefreshCallback(window, [](GLFWwindow* w) { input_of(w).on_damage(); });
  glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int, int) { input_of(w).on_damage(); });
  glfwSetWindowFocusCallback(window, [](GLFWwindow* w, int focused) { input_of(w).on_focus(focused != 0); });
}

void GuiInput::on_key(int key, int action, int mods) {
  activity_ = true;
  if (key >= 0 && key < static_cast<int>(keys_.size())) {
    if (action == GLFW_PRESS) keys_[key] = true;
    if (action == GLFW_RELEASE) keys_[key] = false;
  }
  ctrl_ = (mods & GLFW_MOD_CONTROL) != 0;
  shift_ = (mods & GLFW_MOD_SHIFT) != 0;
  alt_ = (mods & GLFW_MOD_ALT) != 0;
  super_ = (mods & GLFW_MOD_SUPER) != 0;
  if (action == GLFW_PRESS) presses_.push_back(key);
}

void GuiInput::on_char(unsigned codepoint) {
  activity_ = true;
  chars_.push_back(codepoint);
}

void GuiInput::on_mouse_button(int button, int action) {
  activity_ = true;
  // A press and its release can both arrive between two frames: remember the press so that
  // ImGui still sees the button down for one frame (what imgui_impl_glfw does).
  if (action == GLFW_PRESS && button >= 0 && button < static_cast<int>(just_pressed_.size()))
    just_pressed_[button] = true;
}

void GuiInput::on_cursor(double x, double y) {
  activity_ = true;
  mouse_x_ = static_cast<float>(x);
  mouse_y_ = static_cast<float>(y);
}

void GuiInput::on_scroll(double dx, double dy) {
  activity_ = true;
  wheel_h_ += static_cast<float>(dx);
  wheel_ += static_cast<float>(dy);
}

void GuiInput::on_damage() { activity_ = true; }

void GuiInput::on_focus(bool focused) {
  activity_ = true;
  focus_changed_ = true;
  focused_ = focused;
}

void GuiInput::feed(ImGuiIO& io, float delta_time) {
  if (!keymap_set_) {
    // ImGui 1.86 reads keys through io.KeyMap: our indices are GLFW key codes.
    const std::pair<ImGuiKey_, int> map[] = {
        {ImGuiKey_Tab, GLFW_KEY_TAB},         {ImGuiKey_LeftArrow, GLFW_KEY_LEFT},
        {ImGuiKey_RightArrow, GLFW_KEY_RIGHT}, {ImGuiKey_UpArrow, GLFW_KEY_UP},
        {ImGuiKey_DownArrow, GLFW_KEY_DOWN},   {ImGuiKey_PageUp, GLFW_KEY_PAGE_UP},
        {ImGuiKey_PageDown, GLFW_KEY_PAGE_DOWN}, {ImGuiKey_Home, GLFW_KEY_HOME},
        {ImGuiKey_End, GLFW_KEY_END},         {ImGuiKey_Insert, GLFW_KEY_INSERT},
        {ImGuiKey_Delete, GLFW_KEY_DELETE},   {ImGuiKey_Backspace, GLFW_KEY_BACKSPACE},
        {ImGuiKey_Space, GLFW_KEY_SPACE},     {ImGuiKey_Enter, GLFW_KEY_ENTER},
        {ImGuiKey_Escape, GLFW_KEY_ESCAPE},   {ImGuiKey_KeyPadEnter, GLFW_KEY_KP_ENTER},
        {ImGuiKey_A, GLFW_KEY_A},             {ImGuiKey_C, GLFW_KEY_C},
        {ImGuiKey_V, GLFW_KEY_V},             {ImGuiKey_X, GLFW_KEY_X},
        {ImGuiKey_Y, GLFW_KEY_Y},             {ImGuiKey_Z, GLFW_KEY_Z}};
    for (const auto& [imgui_key, glfw_key] : map) io.KeyMap[imgui_key] = glfw_key;
    keymap_set_ = true;
  }
  io.DeltaTime = delta_time > 0.0f ? delta_time : 1.0f / 60.0f;
  for (std::size_t k = 0; k < keys_.size(); ++k) io.KeysDown[k] = keys_[k];
  io.KeyCtrl = ctrl_;
  io.KeyShift = shift_;
  io.KeyAlt = alt_;
  io.KeySuper = super_;
  for (unsigned c : chars_) io.AddInputCharacter(c);
  chars_.clear();
  io.MousePos = ImVec2(mouse_x_, mouse_y_);
  for (std::size_t b = 0; b < just_pressed_.size(); ++b) {
    io.MouseDown[b] = just_pressed_[b] || glfwGetMouseButton(window_, static_cast<int>(b)) == GLFW_PRESS;
    just_pressed_[b] = false;
  }
  io.MouseWheel += wheel_;
  io.MouseWheelH += wheel_h_;
  wheel_ = wheel_h_ = 0.0f;
  if (focus_changed_) io.AddFocusEvent(focused_);
  focus_changed_ = false;
}

std::vector<int> GuiInput::take_presses() {
  std::vector<int> out;
  out.swap(presses_);
  return out;
}

bool GuiInput::take_activity() {
  const bool a = activity_;
  activity_ = false;
  return a;
}

}  // namespace overtop::app

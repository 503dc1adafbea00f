#pragma once
// The interactive window (DESIGN §3, one drawing path): a GLFW window with no GL context of its
// own. Everything in it — particles, overlay and panels — is drawn through OSMesa into a Frame,
// and show() puts that finished frame on screen with plain X11 (XPutImage). The executable never
// links libGL beside libOSMesa, and GLFW never loads it (GLFW_NO_API). So a screenshot or a
// recording of the frame is exactly what the window shows.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/frame.h"

struct GLFWwindow;

namespace overtop::app {

/// No X display to open a window on (no DISPLAY, or GLFW could not initialise).
class NoDisplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class GuiWindow {
 public:
  /// Opens a width×height window. Throws NoDisplayError without a display, std::runtime_error
  /// when the display cannot show 24/32-bit true colour.
  GuiWindow(int width, int height, const std::string& title);
  ~GuiWindow();
  GuiWindow(const GuiWindow&) = delete;
  GuiWindow& operator=(const GuiWindow&) = delete;

  GLFWwindow* handle() const { return window_; }
  /// Size of the window's drawable area in pixels, now.
  int width() const;
  int height() const;
  bool should_close() const;
  void set_title(const std::string& title);
  /// Handle pending events; wait up to `timeout_s` for one when > 0.
  void poll(double timeout_s);
  /// Put `frame` in the window's top-left corner (RGBA8, top-down).
  void show(const render::Frame& frame);

 private:
  GLFWwindow* window_ = nullptr;
  void* display_ = nullptr;       // Display*
  unsigned long x_window_ = 0;    // Window
  void* gc_ = nullptr;            // GC
  void* visual_ = nullptr;        // Visual*
  int depth_ = 24;
  int red_shift_ = 16, green_shift_ = 8, blue_shift_ = 0;
  std::vector<std::uint32_t> pixels_;
};

}  // namespace overtop::app

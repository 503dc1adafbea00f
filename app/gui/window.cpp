#include "app/gui/window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3native.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <cstdlib>

namespace overtop::app {

namespace {

std::string& glfw_error_text() {
  static std::string text;  // written by GLFW's error callback on this (the main) thread only
  return text;
}

int mask_shift(unsigned long mask) {
  int shift = 0;
  while (mask && !(mask & 1)) {
    mask >>= 1;
    ++shift;
  }
  return shift;
}

bool is_8bit_mask(unsigned long mask) { return mask && (mask >> mask_shift(mask)) == 0xff; }

}  // namespace

GuiWindow::GuiWindow(int width, int height, const std::string& title) {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) throw NoDisplayError("no display (DISPLAY is not set)");
  glfwSetErrorCallback([](int, const char* text) { glfw_error_text() = text ? text : ""; });
  if (!glfwInit())
    throw NoDisplayError("cannot open display '" + std::string(display) + "'" +
                         (glfw_error_text().empty() ? "" : " (" + glfw_error_text() + ")"));
  // No GL context in the window: frames come from OSMesa. Without GLFW_NO_API, GLFW would
  // dlopen libGL/libGLX, whose gl* symbols clash with libOSMesa's.
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string why = glfw_error_text();
    glfwTerminate();
    throw NoDisplayError("cannot create a window on '" + std::string(display) + "'" + (why.empty() ? "" : " (" + why + ")"));
  }
  Display* dpy = glfwGetX11Display();
  const Window win = glfwGetX11Window(window_);
  XWindowAttributes attrs;
  XGetWindowAttributes(dpy, win, &attrs);
  Visual* visual = attrs.visual;
  if (attrs.depth < 24 || !is_8bit_mask(visual->red_mask) || !is_8bit_mask(visual->green_mask) ||
      !is_8bit_mask(visual->blue_mask)) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw std::runtime_error("the X display is not 24-bit true colour (depth " + std::to_string(attrs.depth) + ")");
  }
  display_ = dpy;
  x_window_ = win;
  visual_ = visual;
  depth_ = attrs.depth;
  red_shift_ = mask_shift(visual->red_mask);
  green_shift_ = mask_shift(visual->green_mask);
  blue_shift_ = mask_shift(visual->blue_mask);
  gc_ = XCreateGC(dpy, win, 0, nullptr);
}

GuiWindow::~GuiWindow() {
  if (gc_) XFreeGC(static_cast<Display*>(display_), static_cast<GC>(gc_));
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

int GuiWindow::width() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return w;
}

int GuiWindow::height() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return h;
}

bool GuiWindow::should_close() const { return glfwWindowShouldClose(window_); }

void GuiWindow::set_title(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

void GuiWindow::poll(double timeout_s) {
  if (timeout_s > 0.0) glfwWaitEventsTimeout(timeout_s);
  else glfwPollEvents();
}

void GuiWindow::show(const render::Frame& frame) {
  if (frame.width <= 0 || frame.height <= 0) return;
  Display* dpy = static_cast<Display*>(display_);
  pixels_.resize(static_cast<std::size_t>(frame.width) * frame.height);
  const std::uint8_t* src = frame.rgba.data();
  for (std::size_t i = 0; i < pixels_.size(); ++i, src += 4)
    pixels_[i] = (std::uint32_t{src[0]} << red_shift_) | (std::uint32_t{src[1]} << green_shift_) |
                 (std::uint32_t{src[2]} << blue_shift_);
  XImage* image = XCreateImage(dpy, static_cast<Visual*>(visual_), static_cast<unsigned>(depth_), ZPixmap, 0,
                               reinterpret_cast<char*>(pixels_.data()), static_cast<unsigned>(frame.width),
                               static_cast<unsigned>(frame.height), 32, frame.width * 4);
  if (!image) throw std::runtime_error("XCreateImage failed for a " + std::to_string(frame.width) + "x" +
                                       std::to_string(frame.height) + " frame");
  // Pixels were written as native 32-bit words; Xlib swaps if the server wants the other order.
  image->byte_order = LSBFirst;
  image->bitmap_bit_order = LSBFirst;
  XPutImage(dpy, static_cast<Window>(x_window_), static_cast<GC>(gc_), image, 0, 0, 0, 0,
            static_cast<unsigned>(frame.width), static_cast<unsigned>(frame.height));
  image->data = nullptr;  // pixels_ owns the memory
  XDestroyImage(image);
  XFlush(dpy);
}

}  // namespace overtop::app

#pragma once
// RAII OSMesa core-profile context drawing into a memory buffer (DESIGN §3: no display, no
// GPU). One per render thread: GL state is per thread, so the context is tied to the thread
// that created it and every call from another thread is refused.
#include <cstdint>
#include <thread>
#include <vector>

#include "render/frame.h"

struct osmesa_context;

namespace overtop::render {

class GlContext {
 public:
  /// Creates a GL 3.3+ core context with a width×height buffer and makes it current.
  /// Sets LP_NUM_THREADS=1 first unless the environment already sets it (see gl_context.cpp).
  /// Throws std::runtime_error with the reason on failure.
  GlContext(int width, int height);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Draw the next frame at width×height: the viewport is set to it, in the bottom-left corner
  /// of the buffer (bound once at the largest size asked for, grown when needed).
  void make_current(int width, int height);
  /// Finish drawing and copy the frame (top row first) into `out`.
  void read(Frame& out);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void check_thread() const;

  osmesa_context* context_ = nullptr;
  std::vector<std::uint8_t> buffer_;
  int width_ = 0;   // the frame being drawn
  int height_ = 0;
  int bound_width_ = 0;  // the buffer OSMesa draws into
  int bound_height_ = 0;
  std::thread::id owner_;
};

}  // namespace overtop::render

#pragma once
// Puts a CPU-drawn Frame (the splatted particles and walls) into the GL framebuffer: one
// texture upload and one full-viewport quad, under which ImGui then draws the overlay.
#include <memory>

#include "render/frame.h"

namespace overtop::render {

class ShaderProgram;

class FrameTexture {
 public:
  FrameTexture();  ///< needs a current GlContext
  ~FrameTexture();
  FrameTexture(const FrameTexture&) = delete;
  FrameTexture& operator=(const FrameTexture&) = delete;

  /// Upload `image` and draw it over the whole current viewport, pixel for pixel.
  void draw(const Frame& image);

 private:
  std::unique_ptr<ShaderProgram> program_;
  unsigned texture_ = 0;
  unsigned vertex_array_ = 0;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace overtop::render

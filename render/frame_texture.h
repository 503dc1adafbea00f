#pragma once
// Puts a CPU-drawn Frame (the splatted particles and walls) into the GL framebuffer: one
// texture upload and one framebuffer blit, over which the fluid pass and ImGui then draw.

#include "render/frame.h"

namespace overtop::render {

class FrameTexture {
 public:
  FrameTexture();  ///< needs a current GlContext
  ~FrameTexture();
  FrameTexture(const FrameTexture&) = delete;
  FrameTexture& operator=(const FrameTexture&) = delete;

  /// Upload `image` and copy it into the framebuffer's first rows, pixel for pixel.
  void draw(const Frame& image);

 private:
  unsigned texture_ = 0;
  unsigned framebuffer_ = 0;  // reads texture_ for the blit
  int width_ = 0;
  int height_ = 0;
};

}  // namespace overtop::render

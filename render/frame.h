#pragma once
// A finished picture: RGBA8, rows top-down, stride width*4. What the renderer hands to the PNG
// writer, the video encoder and the GUI window.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace overtop::render {

/// RGBA8 image, top-down rows, no padding (stride = width * 4).
struct Frame {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;

  std::size_t stride() const { return static_cast<std::size_t>(width) * 4; }
  /// Resize to w×h (keeps capacity, so a reused frame does not reallocate).
  void resize(int w, int h) {
    width = w;
    height = h;
    rgba.resize(static_cast<std::size_t>(w) * h * 4);
  }
  std::uint8_t* row(int y) { return rgba.data() + static_cast<std::size_t>(y) * stride(); }
  const std::uint8_t* row(int y) const { return rgba.data() + static_cast<std::size_t>(y) * stride(); }
  /// Copy a bottom-up image (OpenGL's row order) into this frame, flipping it once.
  void assign_bottom_up(const std::uint8_t* src, int w, int h) {
    resize(w, h);
    for (int y = 0; y < h; ++y)
      std::memcpy(row(y), src + static_cast<std::size_t>(h - 1 - y) * stride(), stride());
  }
};

}  // namespace overtop::render

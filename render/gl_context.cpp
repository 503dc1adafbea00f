#include "render/gl_api.h"

#include "render/gl_context.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

namespace overtop::render {

namespace {

// llvmpipe starts one rasteriser thread per core by default. On the two-core machines this
// runs on they would compete with the solver's OpenMP threads and the encoder. Particles are
// splatted on the CPU (particle_layer.cpp), so GL only draws one textured quad and the
// overlay: measured the same speed with 1 and 2 threads. A user's own setting wins.
void limit_llvmpipe_threads() { setenv("LP_NUM_THREADS", "1", /*overwrite=*/0); }

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

}  // namespace

GlContext::GlContext(int width, int height) : owner_(std::this_thread::get_id()) {
  if (width <= 0 || height <= 0)
    throw std::runtime_error("GlContext: invalid frame size " + size_text(width, height));
  limit_llvmpipe_threads();
  const int attribs[] = {OSMESA_FORMAT,                OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,            0,
                         OSMESA_STENCIL_BITS,          0,
                         OSMESA_PROFILE,               OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3,
                         0};
  context_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!context_)
    throw std::runtime_error(
        "GlContext: OSMesaCreateContextAttribs failed to create an OpenGL 3.3 core-profile "
        "context (is libosmesa6 with llvmpipe installed?)");
  try {
    make_current(width, height);
  } catch (...) {
    OSMesaDestroyContext(context_);
    throw;
  }
}

GlContext::~GlContext() {
  // Unbinding first keeps OSMesa from flushing into a buffer that is about to be freed.
  if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(context_);
}

void GlContext::check_thread() const {
  if (std::this_thread::get_id() != owner_)
    throw std::logic_error("GlContext used from a thread other than the one that created it");
}

void GlContext::make_current(int width, int height) {
  check_thread();
  if (width <= 0 || height <= 0)
    throw std::runtime_error("GlContext: invalid frame size " + size_text(width, height));
  // Binding OSMesa at another size makes llvmpipe reallocate its framebuffer (measured 8-9 ms
  // at 1280x720), and the GUI draws two sizes every frame (the scene, then the window around
  // it). So the buffer is bound once at the largest size asked for, and a smaller frame is
  // drawn into its bottom-left corner (GL's origin) and read from there.
  const int bound_w = std::max(width, bound_width_), bound_h = std::max(height, bound_height_);
  if (bound_w != bound_width_ || bound_h != bound_height_ || OSMesaGetCurrentContext() != context_) {
    buffer_.resize(static_cast<std::size_t>(bound_w) * bound_h * 4);
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, bound_w, bound_h))
      throw std::runtime_error("GlContext: OSMesaMakeCurrent failed for " + size_text(bound_w, bound_h));
    // Rows top-down in buffer_, as OSMesa holds them: glFinish copies them without flipping
    // and the frame is read with row copies.
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    bound_width_ = bound_w;
    bound_height_ = bound_h;
  }
  width_ = width;
  height_ = height;
  glViewport(0, 0, width, height);
}

void GlContext::read(Frame& out) {
  check_thread();
  // glFinish makes llvmpipe finish and OSMesa copy its colour buffer into buffer_, top row
  // first. The frame is GL's bottom-left width_ × height_, so the last height_ rows.
  glFinish();
  out.resize(width_, height_);
  const std::size_t row_bytes = static_cast<std::size_t>(width_) * 4;
  const std::size_t stride = static_cast<std::size_t>(bound_width_) * 4;
  const std::uint8_t* top = buffer_.data() + static_cast<std::size_t>(bound_height_ - height_) * stride;
  if (row_bytes == stride) {
    std::memcpy(out.rgba.data(), top, row_bytes * height_);
    return;
  }
  for (int y = 0; y < height_; ++y) std::memcpy(out.row(y), top + static_cast<std::size_t>(y) * stride, row_bytes);
}

}  // namespace overtop::render

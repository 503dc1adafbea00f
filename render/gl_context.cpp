#include "render/gl_api.h"

#include "render/gl_context.h"

#include <GL/osmesa.h>

#include <cstdlib>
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
  const std::size_t bytes = static_cast<std::size_t>(width) * height * 4;
  const bool same = width == width_ && height == height_ && OSMesaGetCurrentContext() == context_;
  if (!same) {
    if (buffer_.size() < bytes) buffer_.resize(bytes);
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height))
      throw std::runtime_error("GlContext: OSMesaMakeCurrent failed for " + size_text(width, height));
    width_ = width;
    height_ = height;
  }
  glViewport(0, 0, width, height);
}

void GlContext::read(Frame& out) {
  check_thread();
  // glFinish makes llvmpipe finish and OSMesa copy its colour buffer into buffer_.
  glFinish();
  out.assign_bottom_up(buffer_.data(), width_, height_);
}

}  // namespace overtop::render

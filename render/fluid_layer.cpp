#include "render/gl_api.h"

#include "render/fluid_layer.h"

#include <algorithm>
#include <cmath>

#include "render/shader.h"

namespace overtop::render {

namespace {

// The quad is given in frame pixels (top-down) and covers the field's texels; uv addresses
// the used part of the (larger) texture.
constexpr const char* kVertexShader = R"glsl(#version 330 core
uniform vec4 rect;      // x, y, width, height of the quad in frame pixels
uniform vec2 frame;     // frame width, height
uniform vec2 uv_scale;  // used part of the field texture
out vec2 uv;
void main() {
  vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);
  vec2 pixel = rect.xy + corner * rect.zw;
  uv = corner * uv_scale;
  gl_Position = vec4(2.0 * pixel.x / frame.x - 1.0, 1.0 - 2.0 * pixel.y / frame.y, 0.0, 1.0);
}
)glsl";

// body > 0 inside the water: the larger of the kernel coverage and the drop coverage, both
// with their edge at 0.5. Divided by its screen-space gradient it is the distance to the edge
// in pixels, which gives a one-pixel anti-aliased edge and a line of constant width at any
// zoom.
constexpr const char* kFragmentShader = R"glsl(#version 330 core
in vec2 uv;
uniform sampler2D field;
uniform sampler2D lut;
uniform float line_px;
uniform float line_shade;
uniform float wall_reach;
uniform vec2 uv_min, uv_max;
out vec4 colour;
void main() {
  // Clamped to the used texels' centres: beyond them the (larger) texture holds older frames.
  vec4 f = texture(field, clamp(uv, uv_min, uv_max));
  // Beside a wall the water reaches the wall line: the lattice leaves up to dr0 between the
  // first fluid row and a sloping wall, where the kernel coverage alone would show a seam.
  float body = max(f.r + wall_reach * f.a, f.b) - 0.5;
  float d = body / max(fwidth(body), 1e-5);
  float alpha = clamp(d + 0.5, 0.0, 1.0);
  if (alpha <= 0.0) discard;
  float t = f.r > 0.002 ? clamp(f.g / f.r, 0.0, 1.0) : 0.0;
  vec3 water = texture(lut, vec2((t * 255.0 + 0.5) / 256.0, 0.5)).rgb;
  float line = clamp(line_px + 0.5 - d, 0.0, 1.0) * (1.0 - smoothstep(0.3, 0.6, f.a));
  colour = vec4(mix(water, water * line_shade, line), alpha);
}
)glsl";

}  // namespace

FluidLayer::FluidLayer()
    : program_(std::make_unique<ShaderProgram>("fluid resolve", kVertexShader, kFragmentShader)) {
  // Linear: the shader reads the coverage between texel centres, which makes the edge smooth.
  field_texture_ = make_clamped_texture(GL_LINEAR);
  // Nearest: the same table entry ColormapLut::at picks for the particles style.
  lut_texture_ = make_clamped_texture(GL_NEAREST);
  glGenVertexArrays(1, &vertex_array_);
}

FluidLayer::~FluidLayer() {
  glDeleteVertexArrays(1, &vertex_array_);
  glDeleteTextures(1, &lut_texture_);
  glDeleteTextures(1, &field_texture_);
}

void FluidLayer::draw(const FluidField& field, const ColormapLut& lut, int frame_width, int frame_height,
                      const Viewport& clip, float line_px) {
  if (field.width() <= 0 || field.height() <= 0) return;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, lut_texture_);
  if (lut_ != &lut) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, ColormapLut::kSize, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 lut.entries().data());
    lut_ = &lut;
  }
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, field_texture_);
  // The water's extent changes every frame; reallocating the texture each time would cost more
  // than the upload, so it only grows.
  if (field.width() > capacity_w_ || field.height() > capacity_h_) {
    capacity_w_ = std::max(capacity_w_, field.width());
    capacity_h_ = std::max(capacity_h_, field.height());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, capacity_w_, capacity_h_, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  }
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, field.width(), field.height(), GL_RGBA, GL_UNSIGNED_BYTE,
                  field.rgba().data());

  program_->use();
  glUniform1i(program_->uniform("field"), 0);
  glUniform1i(program_->uniform("lut"), 1);
  glUniform4f(program_->uniform("rect"), field.x0(), field.y0(), field.width() * field.texel_px(),
              field.height() * field.texel_px());
  glUniform2f(program_->uniform("frame"), static_cast<float>(frame_width), static_cast<float>(frame_height));
  glUniform2f(program_->uniform("uv_scale"), static_cast<float>(field.width()) / capacity_w_,
              static_cast<float>(field.height()) / capacity_h_);
  glUniform2f(program_->uniform("uv_min"), 0.5f / capacity_w_, 0.5f / capacity_h_);
  glUniform2f(program_->uniform("uv_max"), (field.width() - 0.5f) / capacity_w_,
              (field.height() - 0.5f) / capacity_h_);
  glUniform1f(program_->uniform("line_px"), line_px);
  glUniform1f(program_->uniform("line_shade"), kSurfaceLineShade);
  glUniform1f(program_->uniform("wall_reach"), kWallReach);

  // Over the canvas: colour blended by alpha, the framebuffer's alpha left opaque.
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  glEnable(GL_SCISSOR_TEST);
  const int sx = static_cast<int>(std::floor(clip.x)), sy = static_cast<int>(std::floor(clip.y));
  const int sw = static_cast<int>(std::ceil(clip.x + clip.width)) - sx;
  const int sh = static_cast<int>(std::ceil(clip.y + clip.height)) - sy;
  glScissor(sx, frame_height - (sy + sh), sw, sh);
  glBindVertexArray(vertex_array_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
}

}  // namespace overtop::render

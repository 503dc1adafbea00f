#include "render/gl_api.h"

#include "render/frame_texture.h"

#include "render/shader.h"

namespace overtop::render {

namespace {

// A full-viewport triangle strip from gl_VertexID, so no vertex buffer is needed. The frame's
// rows are top-down and GL's are bottom-up, hence v = 1 − y.
constexpr const char* kVertexShader = R"glsl(#version 330 core
out vec2 uv;
void main() {
  vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);
  uv = vec2(corner.x, 1.0 - corner.y);
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
)glsl";

constexpr const char* kFragmentShader = R"glsl(#version 330 core
in vec2 uv;
uniform sampler2D image;
out vec4 colour;
void main() { colour = texture(image, uv); }
)glsl";

}  // namespace

FrameTexture::FrameTexture()
    : program_(std::make_unique<ShaderProgram>("frame texture", kVertexShader, kFragmentShader)) {
  // Nearest: the texture is drawn 1:1, any filtering would only blur it.
  texture_ = make_clamped_texture(GL_NEAREST);
  glGenVertexArrays(1, &vertex_array_);  // core profile draws need a bound VAO
}

FrameTexture::~FrameTexture() {
  glDeleteVertexArrays(1, &vertex_array_);
  glDeleteTextures(1, &texture_);
}

void FrameTexture::draw(const Frame& image) {
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  if (image.width != width_ || image.height != height_) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, image.rgba.data());
    width_ = image.width;
    height_ = image.height;
  } else {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE,
                    image.rgba.data());
  }
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  program_->use();
  glUniform1i(program_->uniform("image"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(vertex_array_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
}

}  // namespace overtop::render

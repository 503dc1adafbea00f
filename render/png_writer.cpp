#include "render/png_writer.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb_image_write.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

namespace overtop::render {

namespace {

void append_bytes(void* context, void* data, int size) {
  auto* bytes = static_cast<std::vector<unsigned char>*>(context);
  const auto* p = static_cast<const unsigned char*>(data);
  bytes->insert(bytes->end(), p, p + size);
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

void write_png(const std::string& path, const Frame& frame) {
  auto fail = [&](const std::string& reason) {
    throw std::runtime_error("cannot write PNG '" + path + "': " + reason);
  };
  if (frame.width <= 0 || frame.height <= 0 || frame.rgba.size() != frame.stride() * frame.height)
    fail("frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) + " with " +
         std::to_string(frame.rgba.size()) + " bytes");
  // Encode in memory and write the file ourselves: stb's own file output only says "failed",
  // and the OS reason (no such directory, permission denied, disk full) is what users need.
  std::vector<unsigned char> png;
  if (!stbi_write_png_to_func(append_bytes, &png, frame.width, frame.height, 4, frame.rgba.data(),
                              static_cast<int>(frame.stride())))
    fail("PNG encoding failed");
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
  if (!file) fail(std::strerror(errno));
  if (std::fwrite(png.data(), 1, png.size(), file.get()) != png.size()) fail(std::strerror(errno));
  if (std::fclose(file.release()) != 0) fail(std::strerror(errno));
}

}  // namespace overtop::render

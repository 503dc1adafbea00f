#pragma once
// Frames to PNG files (stb_image_write), with failures reported instead of ignored.
#include <string>

#include "render/frame.h"

namespace overtop::render {

/// Write `frame` as an 8-bit RGBA PNG. Throws std::runtime_error naming the path and the
/// reason (bad frame, encoder failure, or the OS error from opening or writing the file).
void write_png(const std::string& path, const Frame& frame);

}  // namespace overtop::render

#include "golden_image.h"

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#include <stb/stb_image.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "render/png_writer.h"

namespace overtop::render::testing {

namespace {

bool updating_goldens() {
  for (const char* name : {"OVERTOP_UPDATE_GOLDENS", "OVERTOP_UPDATE_GOLDEN"}) {
    const char* v = std::getenv(name);
    if (v && std::string(v) == "1") return true;
  }
  return false;
}

std::string golden_path(const std::string& name) {
  return std::string(OVERTOP_SOURCE_DIR) + "/tests/render/golden/" + name + ".png";
}

}  // namespace

ImageDiff compare_frames(const Frame& a, const Frame& b, Frame* diff) {
  ImageDiff result;
  if (diff) diff->resize(a.width, a.height);
  std::size_t differing = 0;
  const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
  for (std::size_t i = 0; i < pixels; ++i) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) {
      const int d = std::abs(int(a.rgba[4 * i + c]) - int(b.rgba[4 * i + c]));
      worst = std::max(worst, d);
      if (diff && c < 3) diff->rgba[4 * i + c] = static_cast<std::uint8_t>(std::min(255, d * 8));
    }
    if (diff) diff->rgba[4 * i + 3] = 255;
    result.max_channel_diff = std::max(result.max_channel_diff, worst);
    if (worst > kChannelTolerance) ++differing;
  }
  result.differing_fraction = pixels ? double(differing) / double(pixels) : 0.0;
  return result;
}

bool read_png(const std::string& path, Frame& out) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) return false;
  out.resize(w, h);
  std::copy(data, data + out.rgba.size(), out.rgba.begin());
  stbi_image_free(data);
  return true;
}

::testing::AssertionResult matches_golden(const Frame& actual, const std::string& name) {
  const std::string golden = golden_path(name);
  if (updating_goldens()) {
    write_png(golden, actual);
    return ::testing::AssertionSuccess() << "rewrote " << golden;
  }
  const std::filesystem::path out_dir(OVERTOP_TEST_OUTPUT_DIR);
  std::filesystem::create_directories(out_dir);
  const std::string actual_path = (out_dir / (name + ".actual.png")).string();
  const std::string diff_path = (out_dir / (name + ".diff.png")).string();
  Frame expected;
  if (!read_png(golden, expected)) {
    write_png(actual_path, actual);
    return ::testing::AssertionFailure() << "no golden image " << golden << "; actual written to "
                                         << actual_path << " (review it, then OVERTOP_UPDATE_GOLDENS=1)";
  }
  if (expected.width != actual.width || expected.height != actual.height) {
    write_png(actual_path, actual);
    return ::testing::AssertionFailure() << "size " << actual.width << "x" << actual.height << " differs from golden "
                                         << expected.width << "x" << expected.height << " (" << golden
                                         << "); actual written to " << actual_path;
  }
  Frame diff;
  const ImageDiff d = compare_frames(actual, expected, &diff);
  std::ostringstream summary;
  summary << name << ": " << 100.0 * d.differing_fraction << " % of pixels differ by more than "
          << kChannelTolerance << " (limit " << 100.0 * kMaxDifferingFraction << " %), max channel difference "
          << d.max_channel_diff;
  if (d.differing_fraction <= kMaxDifferingFraction) return ::testing::AssertionSuccess() << summary.str();
  write_png(actual_path, actual);
  write_png(diff_path, diff);
  return ::testing::AssertionFailure() << summary.str() << "; actual: " << actual_path << ", diff: " << diff_path
                                       << ", golden: " << golden;
}

}  // namespace overtop::render::testing

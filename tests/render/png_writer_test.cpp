#include "render/png_writer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "golden_image.h"

namespace overtop::render {
namespace {

Frame checker(int w, int h) {
  Frame f;
  f.resize(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = f.row(y) + 4 * x;
      p[0] = static_cast<std::uint8_t>(x * 20);
      p[1] = static_cast<std::uint8_t>(y * 30);
      p[2] = ((x + y) % 2) ? 255 : 0;
      p[3] = 255;
    }
  return f;
}

TEST(PngWriter, RoundTripKeepsPixelsAndRowOrder) {
  const std::filesystem::path dir(OVERTOP_TEST_OUTPUT_DIR);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "png_round_trip.png").string();
  const Frame f = checker(7, 5);
  write_png(path, f);
  Frame back;
  ASSERT_TRUE(testing::read_png(path, back));
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.rgba, f.rgba);
}

TEST(PngWriter, UnwritablePathThrowsWithPathAndReason) {
  const std::string path = "/nonexistent-overtop-dir/sub/frame_000000.png";
  try {
    write_png(path, checker(4, 4));
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  }
}

TEST(PngWriter, InconsistentFrameThrows) {
  Frame f = checker(4, 4);
  f.rgba.resize(10);
  EXPECT_THROW(write_png(std::string(OVERTOP_TEST_OUTPUT_DIR) + "/bad.png", f), std::runtime_error);
}

TEST(Frame, AssignBottomUpFlipsRows) {
  const std::uint8_t bottom_up[] = {1, 1, 1, 1, 2, 2, 2, 2};  // 1×2: row 0 is the bottom
  Frame f;
  f.assign_bottom_up(bottom_up, 1, 2);
  EXPECT_EQ(f.row(0)[0], 2);
  EXPECT_EQ(f.row(1)[0], 1);
}

}  // namespace
}  // namespace overtop::render

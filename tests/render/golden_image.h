#pragma once
// Golden-image comparison for render tests (pbrt's `imgtool diff` idea): a pixel differs when
// any channel differs by more than kChannelTolerance; the test fails when more than
// kMaxDifferingFraction of the pixels differ. On failure the actual and a diff image go to
// OVERTOP_TEST_OUTPUT_DIR and the message says where.
//
// Goldens change only with OVERTOP_UPDATE_GOLDENS=1 (or OVERTOP_UPDATE_GOLDEN=1), which
// rewrites tests/render/golden/<name>.png; review the PNGs in the same commit.
#include <string>

#include <gtest/gtest.h>

#include "render/frame.h"

namespace overtop::render::testing {

// Set before any golden was compared. llvmpipe and the CPU splats are deterministic on one
// machine; the slack only absorbs other Mesa/LLVM builds rounding anti-aliased text and line
// edges differently (a few levels on edge pixels), not a changed picture.
inline constexpr int kChannelTolerance = 8;
inline constexpr double kMaxDifferingFraction = 0.01;

struct ImageDiff {
  int max_channel_diff = 0;
  double differing_fraction = 0.0;
};

/// Compare two frames of equal size; `diff` receives an amplified |a − b| image.
ImageDiff compare_frames(const Frame& a, const Frame& b, Frame* diff);
/// Load an RGBA PNG; false when it cannot be read.
bool read_png(const std::string& path, Frame& out);
/// Compare `actual` with golden/<name>.png (or rewrite it when updating goldens).
::testing::AssertionResult matches_golden(const Frame& actual, const std::string& name);

}  // namespace overtop::render::testing

#pragma once
// Encodes finished RGBA frames into an MP4 file in-process (libavcodec + libavformat +
// libswscale): H.264 yuv420p through libx264, or MPEG-4 part 2 where libx264 is missing.
// The MP4 is fragmented, so even a killed run leaves a file that plays up to its last keyframe.
#include <memory>
#include <string>

#include "render/frame.h"

namespace overtop::render {

/// Encoder settings. The defaults suit two cores shared with the solver and llvmpipe.
struct VideoOptions {
  int crf = 20;                    // x264 constant rate factor (lower is better, 18–23 typical)
  std::string preset = "veryfast"; // x264 speed preset
  int threads = 1;                 // encoder threads, clamped to [1, 2] (DESIGN §3: two cores)
  // Encoder tried first; when libavcodec has no encoder of that name, MPEG-4 part 2 is used and
  // warning() says so. Tests name a missing encoder to exercise that fallback.
  std::string encoder = "libx264";
};

/// One MP4 file being written. RAII; used by one thread (the render thread).
///
/// Sizes must be even (yuv420p halves the chroma planes); odd sizes are rejected rather than
/// padded, so the video is exactly the frame the renderer drew.
class VideoEncoder {
 public:
  /// Opens `path` and writes the header now, so a bad path fails before anything is simulated.
  /// Throws std::runtime_error naming the path and libav's reason.
  VideoEncoder(const std::string& path, int width, int height, double fps,
               const VideoOptions& options = {});
  ~VideoEncoder();  // finish() if not done; never throws
  VideoEncoder(VideoEncoder&&) noexcept;
  VideoEncoder& operator=(VideoEncoder&&) noexcept;
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Converts one RGBA8 top-down frame of the encoder's size to yuv420p and encodes it.
  void push(const Frame& rgba);
  /// Drains the encoder, writes the trailer and closes the file. Idempotent.
  void finish();

  /// Frames accepted by push() so far (all of them are in the file once finish() returns).
  int frames_written() const;
  /// "libx264" or "mpeg4".
  std::string codec_name() const;
  /// Non-empty when libx264 was missing and MPEG-4 part 2 is used instead.
  std::string warning() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace overtop::render

#pragma once
// Decodes a video file frame by frame into RGBA frames (libavformat + libavcodec + libswscale).
// A compare spread over MPI ranks runs each member apart, each into its own video; rank 0 reads
// them back with this to tile them into compare.mp4.
#include <memory>
#include <string>

#include "render/frame.h"

namespace overtop::render {

/// One video file being read, first frame to last. RAII; used by one thread.
class VideoReader {
 public:
  /// Opens `path` and its first video stream. Throws std::runtime_error naming the path and
  /// libav's reason.
  explicit VideoReader(const std::string& path);
  ~VideoReader();
  VideoReader(VideoReader&&) noexcept;
  VideoReader& operator=(VideoReader&&) noexcept;
  VideoReader(const VideoReader&) = delete;
  VideoReader& operator=(const VideoReader&) = delete;

  int width() const;
  int height() const;
  /// The next frame as RGBA8 at the video's size; false once the file has no more. A file cut
  /// short (a killed run) ends at its last whole frame.
  bool next(Frame& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace overtop::render

#pragma once
// Screenshots (PNG) and recordings (MP4) of the window frame: the finished frame that show()
// puts on screen, panels included, so that a picture or a video is exactly what the window
// showed (DESIGN §3). A recording gets one video frame per output instant shown, not per
// window frame, so it plays at the preset's speed however fast the window redraws.
#include <optional>
#include <string>

#include "render/frame.h"
#include "render/video_encoder.h"

namespace overtop::app {

class GuiRecorder {
 public:
  /// Records `window_frame`, which the caller redraws in place every window frame.
  explicit GuiRecorder(const render::Frame& window_frame) : window_frame_(window_frame) {}

  /// Writes the next window frame drawn to `path` (PNG), from write().
  void request_screenshot(const std::string& path) { pending_screenshot_ = path; }
  bool screenshot_pending() const { return pending_screenshot_.has_value(); }
  /// Starts recording at the size of the last window frame drawn, `fps` frames per second.
  /// False when the file cannot be opened: notice() says why.
  bool start(const std::string& path, double fps);
  /// Finishes the recording, if any, so the file plays.
  void stop();
  /// After each window frame is drawn: the pending screenshot, and the frame into the
  /// recording when it shows a new output instant.
  void write(bool new_instant);

  bool recording() const { return encoder_.has_value(); }
  int frames_written() const { return encoder_ ? encoder_->frames_written() : 0; }
  const std::string& path() const { return recording_path_; }
  /// What the last screenshot or recording did, for the Output panel.
  const std::string& notice() const { return notice_; }
  /// A screenshot or a start that failed since the last call (a script session ends on it).
  std::optional<std::string> take_failure();

 private:
  void screenshot(const std::string& path);

  const render::Frame& window_frame_;
  std::optional<std::string> pending_screenshot_;
  std::optional<render::VideoEncoder> encoder_;
  std::string recording_path_;
  int width_ = 0, height_ = 0;
  render::Frame frame_;
  std::string notice_;
  std::optional<std::string> failure_;
};

}  // namespace overtop::app

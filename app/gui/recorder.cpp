#include "app/gui/recorder.h"

#include <cstring>
#include <filesystem>

#include "render/png_writer.h"

namespace overtop::app {

namespace fs = std::filesystem;

namespace {

void create_parent(const std::string& path) {
  if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path());
}

}  // namespace

void GuiRecorder::screenshot(const std::string& path) {
  try {
    create_parent(path);
    render::write_png(path, window_frame_);
    notice_ = "wrote " + path;
  } catch (const std::exception& e) {
    notice_ = std::string("screenshot failed: ") + e.what();
    failure_ = notice_;
  }
}

bool GuiRecorder::start(const std::string& path, double fps) {
  // yuv420p needs even sizes: an odd window loses its last column or row in the video.
  width_ = window_frame_.width & ~1;
  height_ = window_frame_.height & ~1;
  try {
    create_parent(path);
    encoder_.emplace(path, width_, height_, fps);
    recording_path_ = path;
    notice_ = encoder_->warning().empty() ? "recording to " + path : encoder_->warning();
    return true;
  } catch (const std::exception& e) {
    encoder_.reset();
    notice_ = std::string("recording failed: ") + e.what();
    failure_ = notice_;
    return false;
  }
}

void GuiRecorder::stop() {
  if (!encoder_) return;
  try {
    encoder_->finish();
    notice_ = "wrote " + std::to_string(encoder_->frames_written()) + " frames to " + recording_path_;
  } catch (const std::exception& e) {
    notice_ = std::string("recording failed: ") + e.what();
  }
  encoder_.reset();
}

void GuiRecorder::write(bool new_instant) {
  if (pending_screenshot_) {
    screenshot(*pending_screenshot_);
    pending_screenshot_.reset();
  }
  if (!encoder_ || !new_instant) return;
  if (window_frame_.width < width_ || window_frame_.height < height_) {
    stop();
    notice_ += " (stopped: the window was made smaller)";
    return;
  }
  frame_.resize(width_, height_);
  for (int y = 0; y < height_; ++y)
    std::memcpy(frame_.row(y), window_frame_.row(y), static_cast<std::size_t>(width_) * 4);
  encoder_->push(frame_);
}

std::optional<std::string> GuiRecorder::take_failure() {
  std::optional<std::string> f = std::move(failure_);
  failure_.reset();
  return f;
}

}  // namespace overtop::app

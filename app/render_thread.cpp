#include "render_thread.h"

#include <cstdio>
#include <optional>

#include "app/vtk_writer.h"
#include "render/frame.h"
#include "render/frame_renderer.h"
#include "render/png_writer.h"
#include "render/video_encoder.h"

namespace overtop::app {

RenderThread::RenderThread(FrameJob job, SnapshotQueue& queue) : job_(std::move(job)), queue_(queue) {
  thread_ = std::thread([this] { run(); });
  std::unique_lock lock(mutex_);
  opened_cv_.wait(lock, [&] { return opened_ || error_; });
  if (error_) {
    lock.unlock();
    thread_.join();
    std::rethrow_exception(error_);
  }
}

RenderThread::~RenderThread() {
  if (thread_.joinable()) {
    queue_.close();
    thread_.join();
  }
}

void RenderThread::join() {
  if (thread_.joinable()) thread_.join();
  if (error_) std::rethrow_exception(error_);
}

std::string RenderThread::warning() const { return warning_; }

void RenderThread::run() {
  const OutputSpec& out = job_.output;
  const bool frames_wanted = out.video || out.png;
  std::optional<render::FrameRenderer> renderer;
  std::optional<render::VideoEncoder> encoder;
  std::optional<VtkSeriesWriter> vtk;
  try {
    if (frames_wanted) renderer.emplace(out.width, out.height);
    if (out.video) {
      encoder.emplace((job_.run_dir / "video.mp4").string(), out.width, out.height, out.fps);
      warning_ = encoder->warning();
    }
    if (out.png) std::filesystem::create_directories(job_.run_dir / "frames");
    if (out.vtk) vtk.emplace(job_.run_dir);
  } catch (...) {
    std::lock_guard lock(mutex_);
    error_ = std::current_exception();
    opened_cv_.notify_all();
    return;
  }
  {
    std::lock_guard lock(mutex_);
    opened_ = true;
  }
  opened_cv_.notify_all();

  try {
    render::Frame frame;
    while (auto snapshot = queue_.pop()) {
      if (renderer) {
        renderer->draw(*snapshot, job_.render, job_.overlay, frame);
        if (encoder) encoder->push(frame);
        if (out.png) {
          char name[32];
          std::snprintf(name, sizeof name, "frame_%06d.png", frames_);
          render::write_png((job_.run_dir / "frames" / name).string(), frame);
        }
      }
      if (vtk) vtk->write(*snapshot);
      ++frames_;
      queue_.release(std::move(snapshot));
    }
    if (encoder) encoder->finish();
    if (vtk) vtk->finish();
  } catch (...) {
    error_ = std::current_exception();
    queue_.close();  // the solver stops at its next output instant
    encoder.reset();  // its destructor finalises what was encoded, so the file still plays
  }
}

}  // namespace overtop::app

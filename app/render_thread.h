#pragma once
// The render thread: owns the OSMesa and ImGui contexts (through FrameRenderer) and the video
// encoder for its whole life; pops snapshots, draws, writes PNG/MP4/VTK, gives buffers back.
// An error on this thread closes the queue (so the solver stops) and is rethrown by join().
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>

#include "app/output_spec.h"
#include "app/snapshot_queue.h"
#include "render/render_spec.h"

namespace overtop::app {

struct FrameJob {
  std::filesystem::path run_dir;
  OutputSpec output;
  render::RenderSpec render;  // range resolved
  render::OverlayInfo overlay;
};

class RenderThread {
 public:
  // Starts the thread and waits until the renderer and encoder are open, so a video file that
  // cannot be written fails before anything is simulated (rethrown here).
  RenderThread(FrameJob job, SnapshotQueue& queue);
  ~RenderThread();
  RenderThread(const RenderThread&) = delete;
  RenderThread& operator=(const RenderThread&) = delete;

  // Waits for the queue to drain and the video to be finalised; rethrows the thread's error.
  void join();
  int frames() const { return frames_; }
  std::string warning() const;

 private:
  void run();

  FrameJob job_;
  SnapshotQueue& queue_;
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable opened_cv_;
  bool opened_ = false;
  std::exception_ptr error_;
  std::string warning_;
  int frames_ = 0;
};

}  // namespace overtop::app

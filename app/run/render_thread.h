#pragma once
// The render thread: owns the OSMesa and ImGui contexts (through FrameRenderer) and the video
// encoder for its whole life; pops snapshots, draws, writes PNG/MP4/VTK, gives buffers back.
// An error on this thread abandons the queue (so the solver stops) and is rethrown by join().
// `compare` hands it one queue per member: each frame pops one snapshot from every queue and
// draws them side by side, so one GL context and one encoder serve all members.
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/preset/output_spec.h"
#include "app/run/buffer_queue.h"
#include "render/chart_strip.h"
#include "render/frame.h"
#include "render/frame_grid.h"
#include "render/render_spec.h"
#include "solver/snapshot.h"

namespace overtop::render {
class FrameRenderer;
}

namespace overtop::app {

/// The solver thread's snapshots on their way to this thread.
using SnapshotQueue = BufferQueue<solver::Snapshot>;

struct FrameJob {
  std::filesystem::path run_dir;
  OutputSpec output;
  render::RenderSpec render;  // range resolved
  std::vector<render::OverlayInfo> overlays;  // one per queue, in queue order
  std::string video_name = "video.mp4";       // in run_dir
  double duration = 0.0;                      // s, the time axis of the chart strip
  // Set: each queue's snapshot is drawn alone into its tile of this grid (compare members too
  // many to draw side by side); unset: all of them side by side.
  std::optional<render::FrameGrid> grid = std::nullopt;
  // A resumed run (`run --resume`): the frames before are on disk already, so PNG and VTK
  // numbering go on from `first_frame`, the VTK collection lists `earlier_times` (s) first, and
  // the chart strip starts with `earlier_charts` (t and value of each series, in chart order).
  int first_frame = 0;
  std::vector<double> earlier_times = {};
  std::vector<render::StripSeries> earlier_charts = {};
};

/// Adds the read-outs a snapshot at `time` (s) carries to the chart series they feed, as the
/// frames' chart strip does: run_case keeps the same series for a restart file.
void append_chart_samples(const OutputSpec& out, double time, const std::vector<solver::ProbeReading>& readings,
                          std::vector<render::StripSeries>& series);

class RenderThread {
 public:
  // Starts the thread and waits until the renderer and encoder are open, so a video file that
  // cannot be written fails before anything is simulated (rethrown here).
  RenderThread(FrameJob job, SnapshotQueue& queue);
  /// Several queues (compare members), drawn side by side; VTK needs exactly one queue.
  RenderThread(FrameJob job, std::vector<SnapshotQueue*> queues);
  ~RenderThread();
  RenderThread(const RenderThread&) = delete;
  RenderThread& operator=(const RenderThread&) = delete;

  // Waits for the queue to drain and the video to be finalised; rethrows the thread's error.
  void join();
  /// Frames drawn, those of a resumed run's earlier part (first_frame) included.
  int frames() const { return frames_; }
  std::string warning() const;

 private:
  void run();
  void abandon_queues();
  void draw_grid(render::FrameRenderer& renderer, const std::vector<const solver::Snapshot*>& drawn,
                 render::Frame& frame);

  FrameJob job_;
  std::vector<SnapshotQueue*> queues_;
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable opened_cv_;
  bool opened_ = false;
  std::exception_ptr error_;
  std::string warning_;
  int frames_ = 0;
  render::Frame tile_;  // one member's picture before it goes into its grid cell
};

}  // namespace overtop::app

#include "app/run/render_thread.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "app/io/vtk_writer.h"
#include "render/frame.h"
#include "render/frame_renderer.h"
#include "render/png_writer.h"
#include "render/probe_readout.h"
#include "render/video_encoder.h"

namespace overtop::app {

void append_chart_samples(const OutputSpec& out, double time, const std::vector<solver::ProbeReading>& readings,
                          std::vector<render::StripSeries>& series) {
  for (std::size_t k = 0; k < series.size() && k < out.charts.size(); ++k)
    for (const solver::ProbeReading& r : readings)
      if (r.name == out.charts[k].probe && r.label == out.charts[k].column) {
        series[k].t.push_back(time);
        series[k].value.push_back(r.value);
      }
}

RenderThread::RenderThread(FrameJob job, SnapshotQueue& queue) : RenderThread(std::move(job), {&queue}) {}

RenderThread::RenderThread(FrameJob job, std::vector<SnapshotQueue*> queues)
    : job_(std::move(job)), queues_(std::move(queues)), frames_(job_.first_frame) {
  if (queues_.empty() || queues_.size() != job_.overlays.size())
    throw std::invalid_argument("RenderThread: one overlay per queue, at least one queue");
  if (job_.output.vtk && queues_.size() != 1)
    throw std::invalid_argument("RenderThread: VTK output needs exactly one queue");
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
    abandon_queues();
    thread_.join();
  }
}

void RenderThread::join() {
  if (thread_.joinable()) thread_.join();
  if (error_) std::rethrow_exception(error_);
}

std::string RenderThread::warning() const { return warning_; }

void RenderThread::abandon_queues() {
  for (SnapshotQueue* q : queues_) q->abandon();
}

void RenderThread::draw_grid(render::FrameRenderer& renderer, const std::vector<const solver::Snapshot*>& drawn,
                             render::Frame& frame) {
  render::RenderSpec tile_spec = job_.render;
  tile_spec.width = job_.grid->tile_width;
  tile_spec.height = job_.grid->tile_height;
  frame.resize(job_.output.width, job_.output.height);
  std::fill(frame.rgba.begin(), frame.rgba.end(), std::uint8_t{255});
  for (std::size_t k = 0; k < drawn.size(); ++k) {
    renderer.draw(*drawn[k], tile_spec, job_.overlays[k], tile_);
    render::place_tile(*job_.grid, k, tile_, frame);
  }
}

void RenderThread::run() {
  const OutputSpec& out = job_.output;
  const bool frames_wanted = out.video || out.png;
  std::optional<render::FrameRenderer> renderer;
  std::optional<render::VideoEncoder> encoder;
  std::optional<VtkSeriesWriter> vtk;
  try {
    if (frames_wanted) renderer.emplace(out.width, out.height);
    if (out.video) {
      encoder.emplace((job_.run_dir / job_.video_name).string(), out.width, out.height, out.fps);
      warning_ = encoder->warning();
    }
    if (out.png) std::filesystem::create_directories(job_.run_dir / "frames");
    if (out.vtk) vtk.emplace(job_.run_dir, job_.earlier_times);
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
    // The chart strip's series grow by one sample per frame, from the probe read-outs each
    // snapshot carries (single runs; compare frames have none).
    render::ChartStrip strip;
    strip.t_end = job_.duration;
    for (const OutputSpec::ChartSeries& c : out.charts)
      strip.series.push_back({fmt::format("{}: {} [{}]", c.probe, render::column_symbol(c.probe, c.column),
                                          render::typeset_unit(c.unit)),
                              {}, {}});
    for (std::size_t k = 0; k < strip.series.size() && k < job_.earlier_charts.size(); ++k) {
      strip.series[k].t = job_.earlier_charts[k].t;
      strip.series[k].value = job_.earlier_charts[k].value;
    }
    std::vector<std::unique_ptr<solver::Snapshot>> taken(queues_.size());
    std::vector<const solver::Snapshot*> drawn(queues_.size());
    auto give_back = [&] {
      for (std::size_t k = 0; k < taken.size(); ++k)
        if (taken[k]) queues_[k]->release(std::move(taken[k]));
    };
    while (true) {
      // One snapshot from every queue makes a frame; members push in lockstep, so a queue
      // that is drained ends the video for all of them.
      bool complete = true;
      for (std::size_t k = 0; k < queues_.size() && complete; ++k) {
        taken[k] = queues_[k]->pop();
        drawn[k] = taken[k].get();
        complete = taken[k] != nullptr;
      }
      if (!complete) {
        give_back();
        break;
      }
      if (renderer) {
        append_chart_samples(out, drawn[0]->time, drawn[0]->probes, strip.series);
        if (job_.grid) draw_grid(*renderer, drawn, frame);
        else if (drawn.size() == 1)
          renderer->draw(*drawn[0], job_.render, job_.overlays[0], frame, strip.series.empty() ? nullptr : &strip);
        else renderer->draw_side_by_side(drawn, job_.render, job_.overlays, frame);
        if (encoder) encoder->push(frame);
        if (out.png) {
          render::write_png((job_.run_dir / "frames" / fmt::format("frame_{:06d}.png", frames_)).string(), frame);
        }
      }
      if (vtk) vtk->write(*drawn[0]);
      ++frames_;
      give_back();
    }
    if (encoder) encoder->finish();
    if (vtk) vtk->finish();
  } catch (...) {
    error_ = std::current_exception();
    abandon_queues();  // the solver stops at its next output instant
    encoder.reset();  // its destructor finalises what was encoded, so the file still plays
  }
}

}  // namespace overtop::app

// Draw + encode: frames per second at 1280×720 for a real 20 000-particle dam-break snapshot,
// through FrameRenderer and VideoEncoder as `overtop run` uses them, in the particles style
// (argument 0) and the fluid style (1) (issue 28 target: ≥ 60 fps in either).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "app/preset/preset_loader.h"
#include "render/default_range.h"
#include "render/frame.h"
#include "render/frame_renderer.h"
#include "render/video_encoder.h"
#include "solver/simulation.h"

namespace {

overtop::solver::Snapshot dam_break_snapshot() {
  auto loaded = overtop::app::load_preset(std::string(OVERTOP_SOURCE_DIR) + "/cases/dam_break_1m.json", {});
  overtop::solver::Simulation sim(loaded.preset->spec);
  for (int i = 0; i < 50; ++i) sim.step();
  overtop::solver::Snapshot s;
  sim.fill_snapshot(s);
  return s;
}

void BM_DrawAndEncode720p(benchmark::State& state) {
  const overtop::solver::Snapshot snap = dam_break_snapshot();
  overtop::render::RenderSpec spec;
  spec.field = overtop::solver::Field::Pressure;
  spec.style = state.range(0) == 0 ? overtop::render::DrawStyle::Particles : overtop::render::DrawStyle::Fluid;
  spec.range = overtop::render::default_range(spec.field, {1000.0, 9.81, 2.0, 0.0, 1e-6, 0.01});
  overtop::render::OverlayInfo info{"dam_break_1m", "WCSPH", false, "", "", ""};
  overtop::render::FrameRenderer renderer(spec.width, spec.height);
  const auto path = std::filesystem::temp_directory_path() / "overtop_bench.mp4";
  overtop::render::VideoEncoder encoder(path.string(), spec.width, spec.height, 30.0);
  overtop::render::Frame frame;
  for (auto _ : state) {
    renderer.draw(snap, spec, info, frame);
    encoder.push(frame);
  }
  encoder.finish();
  std::filesystem::remove(path);
  state.counters["particles"] = static_cast<double>(snap.size());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// Process CPU time (all threads: llvmpipe's rasteriser and x264's too) beside the real time, so that
// a figure taken on a loaded machine still says what a frame costs.
BENCHMARK(BM_DrawAndEncode720p)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->MinTime(3.0);

}  // namespace

// Draw time per frame at 1280×720 in both styles (DESIGN §3; issue 5 target: 20 000 particles
// in ≤ 20 ms).
// Hand-made dam-break snapshots: a 2H × H column (H = 0.6 m) in a 5.4H × 3H tank, three wall
// layers, overlay on. The particle count sets dr0, so particles fill the same area on screen.
#include <benchmark/benchmark.h>

#include <cmath>

#include "render/default_range.h"
#include "render/fluid_field.h"
#include "render/frame_renderer.h"
#include "render/view_transform.h"

namespace {

using overtop::solver::Field;
using overtop::solver::ParticleKind;
using overtop::solver::Snapshot;

Snapshot dam_break(int fluid_particles) {
  const float H = 0.6f;
  const int ny = static_cast<int>(std::lround(std::sqrt(fluid_particles / 2.0)));
  const int nx = fluid_particles / ny;
  Snapshot s;
  s.time = 0.5;
  s.dr0 = H / ny;
  s.domain_min = {-0.05f, -0.05f};
  s.domain_max = {5.4f * H + 0.05f, 3.0f * H};
  auto add = [&](float x, float y, ParticleKind kind) {
    const std::size_t i = s.size();
    s.resize(i + 1);
    s.x[i] = x;
    s.y[i] = y;
    s.kind[i] = kind;
    s.field(Field::Pressure)[i] = 1000.0f * 9.81f * std::max(0.0f, H - y) * (1.0f + 0.05f * std::sin(37.0f * x));
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) add((i + 0.5f) * s.dr0, (j + 0.5f) * s.dr0, ParticleKind::Fluid);
  const int bed = static_cast<int>(5.4f * H / s.dr0), wall = static_cast<int>(3.0f * H / s.dr0);
  for (int layer = 0; layer < 3; ++layer) {
    const float off = (layer + 0.5f) * s.dr0;
    for (int i = 0; i < bed; ++i) add((i + 0.5f) * s.dr0, -off, ParticleKind::Wall);
    for (int j = 0; j < wall; ++j) add(-off, (j + 0.5f) * s.dr0, ParticleKind::Wall);
    for (int j = 0; j < wall; ++j) add(5.4f * H + off, (j + 0.5f) * s.dr0, ParticleKind::Wall);
  }
  s.walls = {{{0.0f, 3.0f * H}, {0.0f, 0.0f}, {5.4f * H, 0.0f}, {5.4f * H, 3.0f * H}}};
  s.probes = {{"front", "front x", "m", 1.234}, {"column", "column height", "m", 0.456}};
  return s;
}

void BM_DrawFrame(benchmark::State& state) {
  const Snapshot snapshot = dam_break(static_cast<int>(state.range(0)));
  overtop::render::RenderSpec spec;  // 1280×720, pressure, overlay on
  spec.style = state.range(1) == 0 ? overtop::render::DrawStyle::Particles : overtop::render::DrawStyle::Fluid;
  overtop::render::PhysicalScales scales;
  scales.height = 0.6;
  scales.dr0 = snapshot.dr0;
  spec.range = overtop::render::default_range(Field::Pressure, scales);
  const overtop::render::OverlayInfo info{"dam break", "WCSPH", true, "", "", ""};
  overtop::render::FrameRenderer renderer(spec.width, spec.height);
  overtop::render::Frame frame;
  renderer.draw(snapshot, spec, info, frame);  // warm-up: font atlas, texture allocation
  for (auto _ : state) {
    renderer.draw(snapshot, spec, info, frame);
    benchmark::DoNotOptimize(frame.rgba.data());
  }
  state.counters["particles"] = static_cast<double>(snapshot.size());
  state.SetItemsProcessed(state.iterations());
}
// The fluid style's CPU part alone (no GL): the splat of the 20k dam break into its texel grid,
// at the scale the 1280×720 frame draws it. Single-threaded, so its CPU time is its real time
// on an idle core; run with --benchmark_repetitions to see the spread on a shared machine.
void BM_FluidSplat(benchmark::State& state) {
  const Snapshot snapshot = dam_break(static_cast<int>(state.range(0)));
  overtop::render::PhysicalScales scales;
  scales.height = 0.6;
  scales.dr0 = snapshot.dr0;
  const overtop::render::ValueRange range = overtop::render::default_range(Field::Pressure, scales);
  const overtop::render::ViewTransform view(snapshot.domain_min, snapshot.domain_max, {20, 60, 1240, 560});
  overtop::render::FluidField field;
  for (auto _ : state) {
    field.splat(snapshot, Field::Pressure, range, view);
    benchmark::DoNotOptimize(field.rgba().data());
  }
  state.counters["texels"] = static_cast<double>(field.width()) * field.height();
}
BENCHMARK(BM_FluidSplat)->Arg(20000)->Unit(benchmark::kMillisecond);

// Arguments: fluid particles, style (0 particles, 1 fluid).
BENCHMARK(BM_DrawFrame)->ArgsProduct({{20000, 200000}, {0, 1}})->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace

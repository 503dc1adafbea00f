#include "app/run/run_case.h"

#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>

#include "app/io/atomic_file.h"
#include "app/run/interrupt.h"
#include "app/report/overtopping_report.h"
#include "app/run/profile_table.h"
#include "app/run/progress.h"
#include "app/run/render_thread.h"
#include "app/run/run_folder.h"
#include "render/colormap.h"
#include "render/default_range.h"
#include "solver/enum_names.h"
#include "solver/simulation.h"

namespace overtop::app {

namespace fs = std::filesystem;

const char* status_name(RunStatus s) {
  switch (s) {
    case RunStatus::Completed: return "completed";
    case RunStatus::Interrupted: return "interrupted";
    case RunStatus::Failed: return "failed";
  }
  return "failed";
}

render::RenderSpec resolve_render_spec(const Preset& preset) {
  render::RenderSpec spec = preset.output.render;
  if (!preset.output.range_given) {
    render::PhysicalScales scales;
    scales.rho0 = preset.spec.solver.rho0;
    scales.g = preset.spec.gravity.norm();
    scales.height = solver::fluid_height(preset.spec);
    scales.nu_s = solver::resolved_surface_viscosity(preset.spec);
    scales.nu_w = preset.spec.solver.nu_water;
    scales.dr0 = preset.spec.dr0;
    const bool log = spec.range.log;
    spec.range = render::default_range(spec.field, scales);
    spec.range.log = spec.range.log || log;
  }
  return spec;
}

render::OverlayInfo overlay_info(const Preset& preset, const std::string& label) {
  render::OverlayInfo info;
  info.case_name = preset.spec.name;
  info.scheme = solver::label_of(solver::kSchemeNames, preset.spec.solver.scheme);
  info.surface_viscosity = preset.spec.surface_viscosity.enabled;
  info.label = label;
  info.title = preset.output.title;
  info.caption = preset.output.caption;
  return info;
}

namespace {

void write_json(const fs::path& path, const nlohmann::json& j) { write_file_atomically(path, j.dump(2) + "\n"); }

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

CaseRun::CaseRun(const Preset& preset, const fs::path& folder) : preset_(preset), folder_(folder) {
  write_json(folder_ / "resolved.json", preset_.resolved);
  const auto start = Clock::now();
  sim_ = std::make_unique<solver::Simulation>(preset_.spec);
  recorder_ = std::make_unique<RunRecorder>(folder_, *sim_);
  busy_seconds_ += seconds_since(start);
}

bool CaseRun::advance_to(double instant, const std::atomic<bool>* stop) {
  const auto start = Clock::now();
  report_ = sim_->advance_to(instant, stop);
  busy_seconds_ += seconds_since(start);
  if (report_.status == solver::StepStatus::Stopped) {
    status_ = RunStatus::Interrupted;
    message_ = "interrupted at t = " + std::to_string(sim_->state().time) + " s";
    return false;
  }
  if (!report_.ok()) {
    status_ = RunStatus::Failed;
    message_ = report_.message;
    return false;
  }
  return true;
}

std::vector<solver::ProbeReading> CaseRun::record() {
  const auto start = Clock::now();
  std::vector<solver::ProbeReading> readings = recorder_->record(*sim_, report_);
  busy_seconds_ += seconds_since(start);
  return readings;
}

void CaseRun::stop(RunStatus status, const std::string& message) {
  status_ = status;
  message_ = message;
}

void CaseRun::write_summary(int frames, double wall) const {
  const solver::CaseSpec& spec = preset_.spec;
  const solver::State& state = sim_->state();
  const std::size_t fluid = state.fluid_count();
  nlohmann::json summary;
  summary["case"] = spec.name;
  summary["scheme"] = solver::name_of(solver::kSchemeNames, spec.solver.scheme);
  summary["particles"] = {{"fluid", fluid}, {"wall", state.particles.size() - fluid}};
  summary["steps"] = state.step;
  summary["sim_time_s"] = state.time;
  summary["wall_time_s"] = wall;
  summary["particle_steps_per_s"] =
      wall > 0.0 ? static_cast<double>(state.particles.size()) * static_cast<double>(state.step) / wall : 0.0;
  summary["status"] = status_name(status_);
  if (!message_.empty()) summary["message"] = message_;
  summary["surface_viscosity"] = {{"enabled", spec.surface_viscosity.enabled},
                                  {"nu_s_m2_per_s", sim_->surface_viscosity()}};
  summary["sound_speed_m_per_s"] = sim_->context().eos.c0();
  summary["frames"] = frames;
  summary["stage_seconds"] = stage_seconds_json(sim_->profile());
  nlohmann::json metrics = recorder_->metrics();
  // Overtopping gates: measured q and volume per wave beside the empirical formulas; the first
  // gate's two numbers also go into metrics, where compare's tables and charts read them.
  const std::vector<OvertoppingReport> overtopping = run_overtopping_reports(
      spec, recorder_->gate_records(), metrics, state.time, preset_.formulas.weggel);
  if (!overtopping.empty()) {
    summary["overtopping"] = overtopping_json(overtopping.front());
    if (overtopping.size() > 1) {
      nlohmann::json all = nlohmann::json::array();
      for (const OvertoppingReport& r : overtopping) all.push_back(overtopping_json(r));
      summary["overtopping_gates"] = all;
    }
    metrics["mean_q_m3_per_s_per_m"] = overtopping.front().mean_q;
    metrics["volume_per_wave_m3_per_m"] = overtopping.front().volume_per_wave;
    write_file_atomically(folder_ / "overtopping.md", overtopping_markdown(overtopping, spec.name));
  }
  summary["metrics"] = metrics;
  write_json(folder_ / "summary.json", summary);
}

RunOutcome run_case(const Preset& preset, const RunOptions& options) {
  const solver::CaseSpec& spec = preset.spec;
  RunOutcome outcome;
  outcome.folder = prepare_run_folder(options.base, spec.name, options.out, options.overwrite);

  const auto wall_start = Clock::now();
  CaseRun run(preset, outcome.folder);
  const solver::Simulation& sim = run.simulation();

  // Three buffers: one being filled, one being drawn, one waiting — enough to overlap the two
  // threads without holding many particle sets in memory.
  SnapshotQueue queue(3);
  std::unique_ptr<RenderThread> renderer;
  const OutputSpec& out = preset.output;
  if (out.video || out.png || out.vtk)
    renderer = std::make_unique<RenderThread>(
        FrameJob{outcome.folder, out, resolve_render_spec(preset), {overlay_info(preset, options.label)}, "video.mp4",
                 spec.duration},
        queue);

  Progress progress(spec.duration, !options.quiet);
  const double interval = out.interval();
  const long instants = output_instant_count(interval, spec.duration);
  for (long k = 0; k < instants; ++k) {
    const double instant = output_instant(k, interval, spec.duration);
    if (!run.advance_to(instant, &interrupt_flag())) break;
    std::vector<solver::ProbeReading> readings;
    try {
      readings = run.record();
    } catch (const std::exception& e) {  // a failed CSV write (full disk …): stop, say where and why
      run.stop(RunStatus::Failed, e.what());
      break;
    }
    if (renderer) {
      std::unique_ptr<solver::Snapshot> snapshot = queue.acquire();
      if (!snapshot) break;  // the render thread failed: join() below says why
      sim.fill_snapshot(*snapshot);
      snapshot->probes = std::move(readings);
      queue.push(std::move(snapshot));
    }
    progress.update(sim.state().time, sim.state().particles.size(), sim.state().last_dt);
  }
  progress.done();

  queue.close();
  if (renderer) {
    try {
      renderer->join();
      outcome.frames = renderer->frames();
    } catch (const std::exception& e) {
      run.stop(RunStatus::Failed, std::string("rendering failed: ") + e.what());
    }
  }
  outcome.status = run.status();
  outcome.message = run.message();
  outcome.profile = sim.profile();
  run.write_summary(outcome.frames, seconds_since(wall_start));
  return outcome;
}

}  // namespace overtop::app

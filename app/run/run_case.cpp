#include "app/run/run_case.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>

#include "app/io/atomic_file.h"
#include "app/run/interrupt.h"
#include "app/report/overtopping_charts.h"
#include "app/report/overtopping_report.h"
#include "app/run/profile_table.h"
#include "app/run/progress.h"
#include "app/run/render_thread.h"
#include "app/run/run_folder.h"
#include "render/colormap.h"
#include "render/default_range.h"
#include "render/frame_renderer.h"
#include "render/png_writer.h"
#include "solver/enum_names.h"
#include "solver/restart_file.h"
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

CaseRun::CaseRun(const Preset& preset, const fs::path& folder, std::string_view solver_state,
                 solver::StateReader& recorder_state)
    : preset_(preset), folder_(folder) {
  const auto start = Clock::now();
  sim_ = std::make_unique<solver::Simulation>(preset_.spec);
  sim_->restore_state(solver_state);
  recorder_ = std::make_unique<RunRecorder>(folder_, *sim_, &recorder_state);
  busy_seconds_ += seconds_since(start);
}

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
    message_ = fmt::format("interrupted at t = {:.6g} s, step {}", sim_->state().time, sim_->state().step);
    if (!report_.message.empty()) message_ += " (" + report_.message + ")";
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
  summary["state_fnv1a64"] = fmt::format("{:016x}", sim_->state_digest());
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
  const std::optional<coastal::ReflectionReport> separation = recorder_->reflection_report();
  std::vector<OvertoppingReport> overtopping =
      run_overtopping_reports(spec, recorder_->gate_records(), metrics, state.time, preset_.formulas.weggel,
                              separation ? &*separation : nullptr, recorder_->toe_record());
  // Each report's window: the mean level at the toe and the paddle's mean position over it
  // (overtopping.md shows them; summary.json's overtopping block below).
  for (OvertoppingReport& r : overtopping) {
    r.toe_mean_level = recorder_->toe_mean_level(r.window_start, r.window_end);
    r.paddle_mean_position = recorder_->paddle_mean_position(r.window_start, r.window_end);
  }
  if (!overtopping.empty()) {
    // The report's charts, drawn here because every caller has joined its render thread by now
    // (ImGui's context is global). A chart that cannot be drawn is said in the summary, not fatal:
    // the numbers are the report.
    std::string chart_problem;
    try {
      const std::vector<OvertoppingChart> charts = overtopping_charts(
          spec, overtopping, recorder_->gate_records(), separation ? &*separation : nullptr);
      if (!charts.empty()) {
        fs::create_directories(folder_ / "charts");
        render::FrameRenderer chart_renderer(kOvertoppingChartWidth, kOvertoppingChartHeight);
        render::Frame frame;
        for (const OvertoppingChart& c : charts) {
          chart_renderer.draw_chart(c.spec, kOvertoppingChartWidth, kOvertoppingChartHeight, frame);
          render::write_png((folder_ / c.file).string(), frame);
          for (OvertoppingReport& r : overtopping)
            if (c.file.find("overtopping_" + r.gate + "_") != std::string::npos || c.file == "charts/incident_spectrum.png")
              r.charts.push_back(c.file);
        }
      }
    } catch (const std::exception& e) {
      chart_problem = std::string("overtopping charts failed: ") + e.what();
    }
    summary["overtopping"] = overtopping_json(overtopping.front());
    if (!chart_problem.empty()) summary["overtopping"]["charts_problem"] = chart_problem;
    // Issue 25: the level at the toe and the paddle's drift over the report's window (null where
    // the case has no toe gauge or paddle), and what the return pump put back.
    nlohmann::json& ot = summary["overtopping"];
    const OvertoppingReport& first = overtopping.front();
    ot["toe_level_gauge"] = recorder_->toe_gauge().empty() ? nlohmann::json(nullptr) : nlohmann::json(recorder_->toe_gauge());
    ot["toe_mean_level_m"] = first.toe_mean_level ? nlohmann::json(*first.toe_mean_level) : nlohmann::json(nullptr);
    ot["paddle_mean_position_m"] = first.paddle_mean_position ? nlohmann::json(*first.paddle_mean_position) : nlohmann::json(nullptr);
    ot["return_pump"] = sim_->return_pump() != nullptr;
    ot["returned_volume_m3_per_m"] = sim_->return_pump() ? sim_->return_pump()->returned_volume() : 0.0;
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

namespace {

// Where a run stands between output instants, beyond what the simulation and the recorder hold:
// the app's part of a restart file (before the recorder's).
struct RunSchedule {
  long next_instant = 0;          // the first output instant not yet recorded
  double next_checkpoint = 0.0;   // s, the simulated time at or past which the next restart file is due
  int video_part = 1;             // video.mp4 is part 1, a resumed run writes video_2.mp4, ...
  double wall_seconds = 0.0;      // wall s of the earlier parts, for summary.json
  std::vector<double> frame_times;                 // s, each recorded instant's (the VTK collection)
  std::vector<render::StripSeries> chart_history;  // the video's chart strip so far
};

std::uint64_t preset_hash(const Preset& preset) { return solver::fnv1a_64(preset.resolved.dump()); }

void save_schedule(solver::StateWriter& w, const RunSchedule& s) {
  w.put_tag("RUNC");
  w.put<std::int64_t>(s.next_instant);
  w.put(s.next_checkpoint);
  w.put<std::int32_t>(s.video_part);
  w.put(s.wall_seconds);
  w.put_vector(s.frame_times);
  w.put<std::uint64_t>(s.chart_history.size());
  for (const render::StripSeries& c : s.chart_history) {
    w.put_vector(c.t);
    w.put_vector(c.value);
  }
}

RunSchedule restore_schedule(solver::StateReader& r, std::size_t charts) {
  RunSchedule s;
  r.expect_tag("RUNC", "run schedule");
  s.next_instant = static_cast<long>(r.get<std::int64_t>());
  r.get(s.next_checkpoint);
  s.video_part = r.get<std::int32_t>();
  r.get(s.wall_seconds);
  r.get_vector(s.frame_times);
  if (s.next_instant < 0 || s.video_part < 1 || s.video_part > 100000) r.fail("an output schedule out of range");
  if (r.get<std::uint64_t>() != charts) r.fail("another number of video charts than the preset draws");
  s.chart_history.resize(charts);
  for (render::StripSeries& c : s.chart_history) {
    r.get_vector(c.t);
    r.get_vector(c.value);
  }
  return s;
}

// The restart file, written atomically (a kill mid-write leaves the previous one).
void write_restart(const fs::path& folder, const Preset& preset, const CaseRun& run, const RunSchedule& schedule) {
  solver::StateWriter app;
  save_schedule(app, schedule);
  run.save_recorder_state(app);
  app.put_tag("END.");
  write_file_atomically(folder / kRestartFileName,
                        solver::encode_restart(preset_hash(preset), run.simulation().save_state(), app.bytes()));
}

// The first restart instant past t: the next multiple of `every`.
double checkpoint_after(double t, double every) { return (std::floor(t / every + 1e-9) + 1.0) * every; }

std::string read_whole_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The restart file --resume goes on from, decoded and checked against the preset: restart.bin,
// made by this very preset, or — with a longer `duration` than the folder's own resolved.json
// (the only key that may differ) — restart.bin or a completed run's last_checkpoint.bin.
// Duration moves no step and no output instant before the old end, so the longer run is the one
// the longer preset would have made from t = 0.
struct ResumePoint {
  fs::path file;
  solver::RestartContents contents;
  bool longer = false;
};

ResumePoint locate_restart(const fs::path& folder, const Preset& preset) {
  const double duration = preset.spec.duration;
  std::optional<double> old_duration;
  nlohmann::json old_resolved;
  try {
    old_resolved = nlohmann::json::parse(read_whole_file(folder / "resolved.json"));
    if (old_resolved.contains("duration") && old_resolved["duration"].is_number())
      old_duration = old_resolved["duration"].get<double>();
  } catch (const nlohmann::json::exception&) {
  }
  const bool longer = old_duration && duration > *old_duration;
  const bool completed = read_whole_file(folder / "summary.json").find("\"completed\"") != std::string::npos;
  std::error_code ec;
  ResumePoint point{folder / kRestartFileName, {}, longer};
  if (!fs::is_regular_file(point.file, ec)) {
    const fs::path last = folder / kLastCheckpointFileName;
    const bool kept = fs::is_regular_file(last, ec);
    if (completed && kept && longer) {
      point.file = last;
    } else if (completed && kept) {
      throw RunFolderError(point.file.string() +
                           fmt::format(": no restart file (the run there completed its {} s; to run it longer from its "
                                       "last checkpoint, give a longer one: --set duration=T)",
                                       old_duration.value_or(0.0)));
    } else {
      throw RunFolderError(point.file.string() + ": no restart file" +
                           (completed ? " (the run there completed; nothing to resume)"
                                      : " (written by output.checkpoint_every, or when a run is stopped with Ctrl-C or SIGTERM)"));
    }
  }
  const std::string bytes = read_whole_file(point.file);
  std::uint64_t accepted = preset_hash(preset);
  if (longer) {  // the restart file's preset is this one with the folder's duration
    nlohmann::json as_before = preset.resolved;
    as_before["duration"] = old_resolved["duration"];
    accepted = solver::fnv1a_64(as_before.dump());
  }
  try {
    point.contents = solver::decode_restart(bytes, accepted);
  } catch (const solver::RestartError& e) {
    throw RunFolderError(point.file.string() + ": " + e.what() +
                         (longer ? " (or with a longer --set duration and nothing else)" : ""));
  }
  return point;
}

}  // namespace

RunOutcome run_case(const Preset& preset, const RunOptions& options) {
  const solver::CaseSpec& spec = preset.spec;
  const OutputSpec& out = preset.output;
  RunOutcome outcome;
  RunSchedule schedule;
  schedule.chart_history.resize(out.charts.size());
  schedule.next_checkpoint = out.checkpoint_every > 0.0 ? out.checkpoint_every : 0.0;
  std::unique_ptr<CaseRun> run_owner;
  const auto wall_start = Clock::now();
  if (options.resume) {
    outcome.folder = *options.resume;
    const ResumePoint from = locate_restart(outcome.folder, preset);
    try {
      solver::StateReader app(from.contents.app_state);
      schedule = restore_schedule(app, out.charts.size());
      ++schedule.video_part;
      run_owner = std::make_unique<CaseRun>(preset, outcome.folder, from.contents.solver_state, app);
      app.expect_tag("END.", "end of run state");
      if (!app.at_end()) app.fail("bytes after the end of the run state");
    } catch (const solver::RestartError& e) {
      throw RunFolderError(from.file.string() + ": " + e.what());
    } catch (const std::exception& e) {  // a CSV that cannot be continued
      throw RunFolderError(from.file.string() + ": cannot resume: " + e.what());
    }
    // Run longer: the folder now belongs to the longer preset, and so does its restart file
    // (the same state under this preset's hash, as restart.bin: a run in progress), so that a
    // later --resume needs no --set.
    if (from.longer) {
      write_file_atomically(outcome.folder / kRestartFileName,
                            solver::encode_restart(preset_hash(preset), from.contents.solver_state, from.contents.app_state));
      write_json(outcome.folder / "resolved.json", preset.resolved);
      std::error_code ec;
      if (from.file != outcome.folder / kRestartFileName) fs::remove(from.file, ec);
    }
  } else {
    outcome.folder = prepare_run_folder(options.base, spec.name, options.out, options.overwrite);
    run_owner = std::make_unique<CaseRun>(preset, outcome.folder);
  }
  CaseRun& run = *run_owner;
  const solver::Simulation& sim = run.simulation();

  // Three buffers: one being filled, one being drawn, one waiting — enough to overlap the two
  // threads without holding many particle sets in memory.
  SnapshotQueue queue(3);
  std::unique_ptr<RenderThread> renderer;
  if (out.video || out.png || out.vtk) {
    FrameJob job{outcome.folder, out, resolve_render_spec(preset), {overlay_info(preset, options.label)},
                 schedule.video_part == 1 ? std::string("video.mp4") : fmt::format("video_{}.mp4", schedule.video_part),
                 spec.duration};
    job.first_frame = static_cast<int>(schedule.next_instant);
    job.earlier_times = schedule.frame_times;
    job.earlier_charts = schedule.chart_history;
    renderer = std::make_unique<RenderThread>(std::move(job), queue);
  }

  Progress progress(spec.duration, !options.quiet);
  const double interval = out.interval();
  const long instants = output_instant_count(interval, spec.duration);
  const auto checkpoint = [&] {
    schedule.wall_seconds += seconds_since(wall_start);
    try {
      write_restart(outcome.folder, preset, run, schedule);
    } catch (const std::exception& e) {
      run.stop(RunStatus::Failed, e.what());
    }
    schedule.wall_seconds -= seconds_since(wall_start);
  };
  for (long k = schedule.next_instant; k < instants; ++k) {
    const double instant = output_instant(k, interval, spec.duration);
    if (!run.advance_to(instant, &interrupt_flag())) break;
    std::vector<solver::ProbeReading> readings;
    try {
      readings = run.record();
    } catch (const std::exception& e) {  // a failed CSV write (full disk …): stop, say where and why
      run.stop(RunStatus::Failed, e.what());
      break;
    }
    schedule.next_instant = k + 1;
    schedule.frame_times.push_back(sim.state().time);
    append_chart_samples(out, sim.state().time, readings, schedule.chart_history);
    if (renderer) {
      std::unique_ptr<solver::Snapshot> snapshot = queue.acquire();
      if (!snapshot) break;  // the render thread failed: join() below says why
      sim.fill_snapshot(*snapshot);
      snapshot->probes = std::move(readings);
      queue.push(std::move(snapshot));
    }
    progress.update(sim.state().time, sim.state().particles.size(), sim.state().last_dt);
    if (out.checkpoint_every > 0.0 && sim.state().time >= schedule.next_checkpoint && k + 1 < instants) {
      // The frames pushed so far are drawn first, so that a run killed after this file keeps
      // every frame it lists.
      if (renderer && !queue.wait_until_consumed()) break;
      schedule.next_checkpoint = checkpoint_after(sim.state().time, out.checkpoint_every);
      checkpoint();
      if (run.status() == RunStatus::Failed) break;
    }
  }
  progress.done();
  // Stopped by Ctrl-C or SIGTERM: the state where it stopped, so that --resume goes on from there.
  // Not when stopped inside an ISPH Poisson solve: that state is the step's start with its
  // scratch half-done, which a resumed run is not shown to continue bit for bit (the last
  // periodic restart file, if any, stays).
  if (run.status() == RunStatus::Interrupted && !run.stopped_mid_step()) checkpoint();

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
  if (outcome.status == RunStatus::Interrupted)
    outcome.message += "; continue with overtop run --resume " + outcome.folder.string();
  outcome.profile = sim.profile();
  run.write_summary(outcome.frames, schedule.wall_seconds + seconds_since(wall_start));
  // A completed run needs no restart file (a resume of it would repeat its end); its last one
  // (periodic, or the Ctrl-C one it went on from) stays as last_checkpoint.bin, from which a
  // longer duration can go on.
  if (outcome.status == RunStatus::Completed) {
    std::error_code ec;
    if (fs::is_regular_file(outcome.folder / kRestartFileName, ec))
      fs::rename(outcome.folder / kRestartFileName, outcome.folder / kLastCheckpointFileName, ec);
  }
  return outcome;
}

}  // namespace overtop::app

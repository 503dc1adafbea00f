#include "app/gui/solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "solver/simulation.h"
#include "solver/spec.h"

namespace overtop::app {

const char* phase_name(GuiRunPhase phase) {
  switch (phase) {
    case GuiRunPhase::Empty: return "no case open";
    case GuiRunPhase::Building: return "building";
    case GuiRunPhase::Playing: return "playing";
    case GuiRunPhase::Paused: return "paused";
    case GuiRunPhase::Finished: return "finished";
    case GuiRunPhase::Failed: return "failed";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

// The noise metrics as `overtop run` measures them (run_recorder.cpp), so the plots read the
// same numbers as diagnostics.csv.
solver::NoiseSettings noise_settings(const solver::CaseSpec& spec) {
  solver::NoiseSettings s;
  s.reference_depth = spec.surface_viscosity.reference_depth > 0.0 ? spec.surface_viscosity.reference_depth
                                                                   : solver::fluid_height(spec);
  s.pressure_on_first_interior_layer = spec.solver.scheme == solver::SchemeKind::Isph;
  return s;
}

}  // namespace

// Solver-thread state; lives in run() only.
struct GuiSolver::Members {
  std::vector<std::unique_ptr<solver::Simulation>> sims;
  std::vector<solver::NoiseSettings> noise;
  double interval = 0.04;  // s between output instants
  double duration = 0.0;
  long next = 0;           // index of the next output instant
  bool playing = false;
  bool step_once = false;
  bool finished = false;
  bool failed = false;
  std::uint64_t generation = 0;
  double stepping_seconds = 0.0;
  bool active() const { return !sims.empty() && !finished && !failed && (playing || step_once); }
};

GuiSolver::GuiSolver(std::size_t frames) : frames_(std::max<std::size_t>(frames, 2)) {
  thread_ = std::thread([this] { run(); });
}

GuiSolver::~GuiSolver() {
  post(GuiQuit{});
  if (thread_.joinable()) thread_.join();
}

void GuiSolver::post(GuiCommand command) {
  {
    std::lock_guard lock(mutex_);
    if (std::holds_alternative<GuiRestart>(command)) {
      ++posted_restarts_;
      status_.phase = GuiRunPhase::Building;
    }
    commands_.push_back(std::move(command));
    command_pending_ = true;
  }
  changed_.notify_all();
  frames_.wake();
}

std::unique_ptr<GuiFrame> GuiSolver::try_take() { return frames_.try_pop(); }

void GuiSolver::give_back(std::unique_ptr<GuiFrame> frame) { frames_.release(std::move(frame)); }

GuiSolverStatus GuiSolver::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

std::uint64_t GuiSolver::generation() const {
  std::lock_guard lock(mutex_);
  return posted_restarts_;
}

void GuiSolver::set_phase(GuiRunPhase phase, const std::string& message) {
  std::lock_guard lock(mutex_);
  // A Restart posted but not yet applied keeps showing "building".
  if (status_.generation == posted_restarts_ || phase == GuiRunPhase::Building) status_.phase = phase;
  status_.message = message;
}

void GuiSolver::restart(Members& m, GuiRestart& r) {
  // Frames of the old case that the render thread has not taken yet are dropped here.
  frames_.recycle_filled();
  m = Members{};
  {
    std::lock_guard lock(mutex_);
    m.generation = ++status_.generation;
    status_.time = 0.0;
    status_.steps = 0;
    status_.wall_seconds_stepping = 0.0;
    status_.message.clear();
    status_.phase = GuiRunPhase::Building;
  }
  if (r.members.empty()) {
    set_phase(GuiRunPhase::Empty);
    return;
  }
  try {
    for (const Preset& p : r.members) {
      m.sims.push_back(std::make_unique<solver::Simulation>(p.spec));
      m.noise.push_back(noise_settings(p.spec));
    }
  } catch (const std::exception& e) {
    m.sims.clear();
    m.failed = true;
    set_phase(GuiRunPhase::Failed, std::string("could not build the case: ") + e.what());
    return;
  }
  m.interval = r.members.front().output.interval();
  m.duration = r.members.front().spec.duration;
  m.playing = r.play;
  {
    std::lock_guard lock(mutex_);
    status_.duration = m.duration;
  }
  set_phase(m.playing ? GuiRunPhase::Playing : GuiRunPhase::Paused);
}

// Steps every member to the next output instant. False when a command interrupted it (the
// steps taken are kept: the next call carries on) or a member failed.
bool GuiSolver::advance(Members& m) {
  const double instant = output_instant(m.next, m.interval, m.duration);
  const auto start = Clock::now();
  bool reached = true;
  for (std::size_t k = 0; k < m.sims.size() && reached; ++k) {
    const solver::StepReport report = m.sims[k]->advance_to(instant, &command_pending_);
    if (report.status == solver::StepStatus::Stopped) {
      reached = false;
    } else if (!report.ok()) {
      m.failed = true;
      reached = false;
      set_phase(GuiRunPhase::Failed, (m.sims.size() > 1 ? "member " + std::to_string(k + 1) + ": " : std::string()) +
                                         report.message);
    }
  }
  m.stepping_seconds += std::chrono::duration<double>(Clock::now() - start).count();
  std::lock_guard lock(mutex_);
  status_.time = m.sims.front()->state().time;
  status_.steps = m.sims.front()->state().step;
  status_.wall_seconds_stepping = m.stepping_seconds;
  return reached;
}

void GuiSolver::publish(Members& m, std::unique_ptr<GuiFrame>& frame) {
  const std::size_t n = m.sims.size();
  frame->generation = m.generation;
  frame->snapshots.resize(n);
  frame->samples.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    solver::Simulation& sim = *m.sims[k];
    if (!frame->snapshots[k]) frame->snapshots[k] = std::make_unique<solver::Snapshot>();
    solver::Snapshot& snap = *frame->snapshots[k];
    sim.fill_snapshot(snap);
    // Probes are sampled once per output instant, as a run does (some accumulate).
    snap.probes.clear();
    const auto rows = sim.sample_probes();
    for (std::size_t p = 0; p < rows.size(); ++p) {
      const auto columns = sim.probes()[p]->columns();
      for (std::size_t c = 0; c < columns.size() && c < rows[p].size(); ++c)
        snap.probes.push_back({sim.probes()[p]->name(), columns[c].name, columns[c].unit, rows[p][c]});
    }
    const solver::FlowDiagnostics d = sim.diagnostics();
    GuiSample& s = frame->samples[k];
    s.time = sim.state().time;
    s.kinetic_energy = d.kinetic_energy;
    s.dt = d.dt;
    s.fluid_particles = d.fluid_particles;
    s.noise = solver::measure_noise(sim.state(), sim.context(), m.noise[k]);
  }
  frames_.push(std::move(frame));
}

void GuiSolver::run() {
  Members m;
  for (;;) {
    std::deque<GuiCommand> todo;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return !commands_.empty() || m.active(); });
      todo.swap(commands_);
      command_pending_ = false;
    }
    for (GuiCommand& c : todo) {
      if (std::holds_alternative<GuiQuit>(c)) return;
      if (auto* r = std::get_if<GuiRestart>(&c)) {
        restart(m, *r);
      } else if (std::holds_alternative<GuiPlay>(c)) {
        if (m.finished || m.failed || m.sims.empty()) continue;
        m.playing = true;
        set_phase(GuiRunPhase::Playing);
      } else if (std::holds_alternative<GuiPause>(c)) {
        m.playing = false;
        m.step_once = false;
        if (!m.sims.empty() && !m.finished && !m.failed) set_phase(GuiRunPhase::Paused);
      } else if (std::holds_alternative<GuiStep>(c)) {
        if (m.finished || m.failed || m.sims.empty()) continue;
        m.playing = false;
        m.step_once = true;
      }
    }
    if (!m.active()) continue;

    // A frame to fill first, then the steps: sampling the probes twice for one instant would
    // count an accumulating probe twice. Waiting for a frame gives way to a new command.
    std::unique_ptr<GuiFrame> frame = frames_.acquire(&command_pending_);
    if (!frame) continue;
    // A throw from the solver (or out of memory in a snapshot) fails this case only: the
    // window stays, says why, and another preset can be opened.
    try {
      if (!advance(m)) {
        give_back(std::move(frame));
        continue;
      }
      publish(m, frame);
    } catch (const std::exception& e) {
      if (frame) give_back(std::move(frame));
      m.failed = true;
      set_phase(GuiRunPhase::Failed, e.what());
      continue;
    }
    ++m.next;
    if (m.step_once) {
      m.step_once = false;
      set_phase(GuiRunPhase::Paused);
    }
    if (m.next >= output_instant_count(m.interval, m.duration)) {
      m.finished = true;
      set_phase(GuiRunPhase::Finished);
    }
  }
}

}  // namespace overtop::app

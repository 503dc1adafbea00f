#pragma once
// The GUI's solver thread: owns the running case(s) — one, or two side by side for the split
// view — and turns GuiCommands into steps. At each output instant it fills a GuiFrame (one
// snapshot per member plus the numbers the live plots show) taken from a small pool, and
// queues it for the render thread.
//
// Threading (STYLE §5): commands go in under the mutex and raise `command_pending_`, which is
// also the stop token of Simulation::advance_to and the give-way flag of the frame queue, so a
// command is applied at the next step boundary rather than the next output instant, even while
// the solver waits for a frame. The render thread only calls post(), try_take(), give_back() and
// status(); it never sees a Simulation. Nothing is dropped: when every frame of the pool is
// queued or on screen, the solver waits (so a recording gets every output instant the window
// showed).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/gui/commands.h"
#include "app/run/buffer_queue.h"
#include "solver/probes/noise_diagnostics.h"
#include "solver/snapshot.h"

namespace overtop::app {

/// One member's numbers at one output instant, for the live plots.
struct GuiSample {
  double time = 0.0;            // s
  double kinetic_energy = 0.0;  // J/m
  double dt = 0.0;              // s, last step
  std::size_t fluid_particles = 0;
  solver::NoiseMetrics noise;
};

/// One output instant of every member.
struct GuiFrame {
  std::uint64_t generation = 0;  // the Restart it belongs to (1, 2, …)
  std::vector<std::unique_ptr<solver::Snapshot>> snapshots;  // one per member
  std::vector<GuiSample> samples;                           // one per member
};

enum class GuiRunPhase { Empty, Building, Playing, Paused, Finished, Failed };

struct GuiSolverStatus {
  std::uint64_t generation = 0;
  GuiRunPhase phase = GuiRunPhase::Empty;
  std::string message;  // why it failed
  double time = 0.0;    // s, simulated time reached by the first member
  double duration = 0.0;
  std::int64_t steps = 0;
  double wall_seconds_stepping = 0.0;  // since the last restart
};

const char* phase_name(GuiRunPhase phase);  // "no case", "building", "playing", …

class GuiSolver {
 public:
  /// Starts the thread with `frames` pooled frames (≥ 2: one on screen, one being filled).
  explicit GuiSolver(std::size_t frames = 3);
  ~GuiSolver();  // posts GuiQuit and joins
  GuiSolver(const GuiSolver&) = delete;
  GuiSolver& operator=(const GuiSolver&) = delete;

  void post(GuiCommand command);
  /// The next queued frame, or null. A Restart drops the frames queued before it.
  std::unique_ptr<GuiFrame> try_take();
  void give_back(std::unique_ptr<GuiFrame> frame);
  GuiSolverStatus status() const;
  /// The generation the next Restart will get (what post(GuiRestart) is about to start).
  std::uint64_t generation() const;

 private:
  struct Members;
  void run();
  void restart(Members& m, GuiRestart& r);
  bool advance(Members& m);
  void publish(Members& m, std::unique_ptr<GuiFrame>& frame);  // queues it; left alone on a throw
  void set_phase(GuiRunPhase phase, const std::string& message = {});

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<GuiCommand> commands_;
  std::atomic<bool> command_pending_{false};
  BufferQueue<GuiFrame> frames_;
  GuiSolverStatus status_;
  std::uint64_t posted_restarts_ = 0;
  std::thread thread_;
};

}  // namespace overtop::app

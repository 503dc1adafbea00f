#include "app/compare/run.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "app/compare/outputs.h"
#include "app/compare/video_grid.h"
#include "app/run/interrupt.h"
#include "app/run/progress.h"
#include "app/run/render_thread.h"
#include "app/run/run_folder.h"
#include "solver/spec.h"

namespace overtop::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Threads that advance members, each with its own OpenMP team.
//
// Why persistent threads rather than one std::thread per member per instant: libgomp keeps a
// thread pool per calling thread, so a new calling thread at every instant would start new
// OpenMP workers every instant. Each worker sets its team size once (omp_set_num_threads is
// per calling thread). Members are taken in order from a shared counter, so any worker may
// advance any member; that changes nothing in a member's numbers, because the solver's
// results do not depend on which thread or how many threads run it (DESIGN §2).
class MemberWorkers {
 public:
  MemberWorkers(int workers, int omp_threads) : omp_threads_(omp_threads) {
    if (workers <= 1) {
      omp_set_num_threads(omp_threads);
      return;
    }
    for (int w = 0; w < workers; ++w) threads_.emplace_back([this] { work(); });
  }
  ~MemberWorkers() {
    {
      std::lock_guard lock(mutex_);
      quit_ = true;
    }
    start_cv_.notify_all();
    for (std::thread& t : threads_) t.join();
  }
  MemberWorkers(const MemberWorkers&) = delete;
  MemberWorkers& operator=(const MemberWorkers&) = delete;

  // fn(k) for k = 0 … count-1; returns when all are done, rethrowing the first error.
  void run(std::size_t count, const std::function<void(std::size_t)>& fn) {
    if (threads_.empty()) {
      for (std::size_t k = 0; k < count; ++k) fn(k);
      return;
    }
    {
      std::unique_lock lock(mutex_);
      fn_ = &fn;
      count_ = count;
      next_ = 0;
      busy_ = threads_.size();
      error_ = nullptr;
      ++generation_;
    }
    start_cv_.notify_all();
    std::unique_lock lock(mutex_);
    done_cv_.wait(lock, [&] { return busy_ == 0; });
    fn_ = nullptr;
    if (error_) std::rethrow_exception(error_);
  }

 private:
  void work() {
    omp_set_num_threads(omp_threads_);
    std::uint64_t seen = 0;
    while (true) {
      std::unique_lock lock(mutex_);
      start_cv_.wait(lock, [&] { return quit_ || generation_ != seen; });
      if (quit_) return;
      seen = generation_;
      while (next_ < count_) {
        const std::size_t k = next_++;
        const auto* fn = fn_;
        lock.unlock();
        try {
          (*fn)(k);
        } catch (...) {
          lock.lock();
          if (!error_) error_ = std::current_exception();
          continue;
        }
        lock.lock();
      }
      if (--busy_ == 0) done_cv_.notify_all();
    }
  }

  int omp_threads_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable start_cv_, done_cv_;
  const std::function<void(std::size_t)>* fn_ = nullptr;
  std::size_t count_ = 0, next_ = 0, busy_ = 0;
  std::uint64_t generation_ = 0;
  bool quit_ = false;
  std::exception_ptr error_;
};

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// How many members advance at the same time. Measured on the 2-core machine this was written
// on (still water, 2 members, dr0 = 0.01, 1 s, 320x180 video, machine shared and loaded): both
// members at once with one OpenMP thread each took 88 s and 105 s, one at a time with two
// threads each 132 s and 139 s — each member's loops are too short to keep two OpenMP threads
// busy between barriers, while two members keep both cores busy with no barrier between them.
int members_in_parallel(const CompareOptions& options, int threads, std::size_t members) {
  const int wanted = options.parallel > 0 ? options.parallel : threads;
  return std::clamp(wanted, 1, static_cast<int>(members));
}

}  // namespace

CompareOutcome run_compare(const ComparePlan& plan, const CompareOptions& options) {
  CompareOutcome outcome;
  const Preset& base = plan.base;
  outcome.folder = prepare_run_folder(options.base, base.spec.name + "-compare", options.out, options.overwrite);
  const fs::path runs = outcome.folder / "runs";
  const auto wall_start = Clock::now();

  // Members' folders first, all of them, so a problem with one shows before anything runs.
  const std::size_t n = plan.members.size();
  std::vector<fs::path> folders;
  for (const CompareMember& m : plan.members)
    folders.push_back(prepare_run_folder(runs, m.slug, std::nullopt, false));

  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  const int parallel = members_in_parallel(options, threads, n);
  MemberWorkers workers(parallel, std::max(1, threads / parallel));

  std::vector<std::unique_ptr<CaseRun>> members(n);
  workers.run(n, [&](std::size_t k) { members[k] = std::make_unique<CaseRun>(plan.members[k].preset, folders[k]); });

  // One queue per member, one render thread for all: a frame takes one snapshot from each.
  std::vector<std::unique_ptr<SnapshotQueue>> queues;
  std::vector<SnapshotQueue*> queue_ptrs;
  std::vector<render::OverlayInfo> overlays;
  for (std::size_t k = 0; k < n; ++k) {
    queues.push_back(std::make_unique<SnapshotQueue>(3));
    queue_ptrs.push_back(queues.back().get());
    overlays.push_back(overlay_info(plan.members[k].preset, plan.members[k].label));
  }
  OutputSpec video_output = base.output;
  video_output.vtk = false;  // VTK stays a per-run output (`overtop run`)
  std::unique_ptr<RenderThread> renderer;
  std::string video_note;
  if (video_output.video || video_output.png) {
    FrameJob job{outcome.folder, video_output, compare_render_spec(plan), overlays, "compare.mp4"};
    if (n > kMaxSideBySide) job.grid = compare_grid(plan);
    if (n <= kMaxSideBySide || job.grid) renderer = std::make_unique<RenderThread>(std::move(job), queue_ptrs);
    else video_note = no_grid_note(plan);
  }

  Progress progress(base.spec.duration, !options.quiet);
  const double interval = base.output.interval();
  bool render_failed = false;
  std::atomic<bool> render_closed{false};
  std::string stop_message;
  const long instants = output_instant_count(interval, base.spec.duration);
  for (long step = 0; step < instants; ++step) {
    const double instant = output_instant(step, interval, base.spec.duration);
    std::vector<char> ok(n, 0);
    workers.run(n, [&](std::size_t k) { ok[k] = members[k]->advance_to(instant, &interrupt_flag()); });
    if (std::find(ok.begin(), ok.end(), 0) != ok.end()) {
      // One member stopped or failed: the others stop here too, so that every member's CSVs
      // and the video cover the same instants.
      for (std::size_t k = 0; k < n; ++k)
        if (ok[k] && members[k]->status() == RunStatus::Completed) {
          for (std::size_t j = 0; j < n; ++j)
            if (!ok[j]) {
              stop_message = "stopped with the compare: \"" + plan.members[j].label + "\" " +
                             status_name(members[j]->status()) + " (" + members[j]->message() + ")";
              break;
            }
          members[k]->stop(RunStatus::Interrupted, stop_message);
        }
      break;
    }
    std::atomic<bool> write_failed{false};
    workers.run(n, [&](std::size_t k) {
      std::vector<solver::ProbeReading> readings;
      try {
        readings = members[k]->record();
      } catch (const std::exception& e) {  // a failed CSV write (full disk …): that member fails, with why
        members[k]->stop(RunStatus::Failed, e.what());
        write_failed = true;
        return;
      }
      if (!renderer) return;
      std::unique_ptr<solver::Snapshot> snapshot = queues[k]->acquire();
      if (!snapshot) {  // the render thread failed: join() below says why
        render_closed = true;
        return;
      }
      members[k]->simulation().fill_snapshot(*snapshot);
      snapshot->probes = std::move(readings);
      queues[k]->push(std::move(snapshot));
    });
    if (write_failed) {
      for (auto& m : members)
        if (m->status() == RunStatus::Completed) m->stop(RunStatus::Interrupted, "stopped with the compare: a member's write failed");
      break;
    }
    if (render_closed) break;
    double t_min = members[0]->simulation().state().time;
    std::size_t particles = 0;
    for (const auto& m : members) {
      t_min = std::min(t_min, m->simulation().state().time);
      particles += m->simulation().state().particles.size();
    }
    progress.update(t_min, particles, members[0]->simulation().state().last_dt);
  }
  progress.done();

  for (auto& q : queues) q->close();
  if (renderer) {
    try {
      renderer->join();
      outcome.frames = renderer->frames();
    } catch (const std::exception& e) {
      render_failed = true;
      outcome.message = std::string("rendering failed: ") + e.what();
      for (auto& m : members)
        if (m->status() == RunStatus::Completed) m->stop(RunStatus::Failed, outcome.message);
    }
  }

  // The compare's status is the worst of the members': failed, then interrupted.
  outcome.status = RunStatus::Completed;
  for (std::size_t k = 0; k < n; ++k) {
    const CaseRun& m = *members[k];
    m.write_summary(outcome.frames, m.busy_seconds());
    if (m.status() == RunStatus::Failed && outcome.status != RunStatus::Failed) {
      outcome.status = RunStatus::Failed;
      if (!render_failed) outcome.message = "\"" + plan.members[k].label + "\": " + m.message();
    } else if (m.status() == RunStatus::Interrupted && outcome.status == RunStatus::Completed) {
      outcome.status = RunStatus::Interrupted;
      outcome.message = m.message();
    }
  }
  members.clear();  // frees the particle sets before the charts are drawn
  renderer.reset();

  CompareRunInfo info;
  info.wall_time_s = seconds_since(wall_start);
  info.frames = outcome.frames;
  info.video = video_output.video && video_note.empty();
  info.video_note = video_note;
  write_compare_outputs(plan, options, folders, info, outcome);
  return outcome;
}

}  // namespace overtop::app

#pragma once
// The hand-off between the solver thread and the render thread: a bounded queue of snapshots
// drawn from a small pool of reusable buffers. Nothing is dropped: when every buffer is in
// flight the solver waits. Closing wakes both sides.
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "solver/snapshot.h"

namespace overtop::app {

class SnapshotQueue {
 public:
  explicit SnapshotQueue(std::size_t capacity) {
    for (std::size_t i = 0; i < capacity; ++i) free_.push_back(std::make_unique<solver::Snapshot>());
  }

  // Solver side: a buffer to fill (waits while all are in flight), or null once closed.
  std::unique_ptr<solver::Snapshot> acquire() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return closed_ || !free_.empty(); });
    if (closed_) return nullptr;
    auto s = std::move(free_.back());
    free_.pop_back();
    return s;
  }
  void push(std::unique_ptr<solver::Snapshot> s) {
    {
      std::lock_guard lock(mutex_);
      ready_.push_back(std::move(s));
    }
    changed_.notify_all();
  }

  // Render side: the next filled snapshot, or null when closed and drained.
  std::unique_ptr<solver::Snapshot> pop() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return finished_ || closed_ || !ready_.empty(); });
    if (ready_.empty() || closed_) return nullptr;
    auto s = std::move(ready_.front());
    ready_.pop_front();
    return s;
  }
  void release(std::unique_ptr<solver::Snapshot> s) {
    {
      std::lock_guard lock(mutex_);
      free_.push_back(std::move(s));
    }
    changed_.notify_all();
  }

  // No more snapshots will come; the render side drains what is queued.
  void finish() {
    {
      std::lock_guard lock(mutex_);
      finished_ = true;
    }
    changed_.notify_all();
  }
  // Abandon: both sides return null at once (a thread failed).
  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    changed_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::unique_ptr<solver::Snapshot>> free_;
  std::deque<std::unique_ptr<solver::Snapshot>> ready_;
  bool finished_ = false;
  bool closed_ = false;
};

}  // namespace overtop::app

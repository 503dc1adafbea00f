#pragma once
// The hand-off from a producer thread to a consumer thread (STYLE §5): a fixed pool of reusable
// buffers and a FIFO of filled ones. Nothing is dropped: when every buffer is in flight the
// producer waits, so a slow consumer slows the producer down instead of losing output instants.
// `overtop run` and `compare` pass snapshots through it, the GUI whole frames.
//
// One mutex and one condition variable serve both sides: the waits are rare (the producer runs
// ahead only by the pool's size) and every change may matter to either side. Buffers go round,
// so what one holds keeps its capacity between uses: no allocation per instant after warm-up.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <vector>

namespace overtop::app {

template <class T>
class BufferQueue {
 public:
  /// A pool of `capacity` default-constructed buffers.
  explicit BufferQueue(std::size_t capacity) : capacity_(capacity) {
    for (std::size_t i = 0; i < capacity; ++i) free_.push_back(std::make_unique<T>());
  }
  BufferQueue(const BufferQueue&) = delete;
  BufferQueue& operator=(const BufferQueue&) = delete;

  /// Producer: a buffer to fill, waiting while all are in flight; null once closed or abandoned,
  /// or when `give_way` is raised (its raiser calls wake(), so that a GUI command is not held up
  /// behind a full queue).
  std::unique_ptr<T> acquire(const std::atomic<bool>* give_way = nullptr) {
    std::unique_lock lock(mutex_);
    const auto yield = [&] { return give_way && give_way->load(); };
    changed_.wait(lock, [&] { return closed_ || abandoned_ || yield() || !free_.empty(); });
    if (closed_ || abandoned_ || yield()) return nullptr;
    std::unique_ptr<T> buffer = std::move(free_.back());
    free_.pop_back();
    return buffer;
  }
  /// Producer: `buffer`, filled, to the back of the queue.
  void push(std::unique_ptr<T> buffer) {
    {
      std::lock_guard lock(mutex_);
      filled_.push_back(std::move(buffer));
    }
    changed_.notify_all();
  }

  /// Consumer: the oldest filled buffer, waiting for one; null once closed and drained, or
  /// abandoned.
  std::unique_ptr<T> pop() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return closed_ || abandoned_ || !filled_.empty(); });
    return take_front();
  }
  /// Consumer: the oldest filled buffer if there is one now, else null (a window that must keep
  /// drawing while it waits).
  std::unique_ptr<T> try_pop() {
    std::lock_guard lock(mutex_);
    return take_front();
  }
  /// Consumer: `buffer` back to the pool once it is drawn. Null is ignored.
  void release(std::unique_ptr<T> buffer) {
    if (!buffer) return;
    {
      std::lock_guard lock(mutex_);
      free_.push_back(std::move(buffer));
    }
    changed_.notify_all();
  }

  /// No more buffers will be pushed: wakes both sides; the consumer still gets every buffer
  /// queued before pop() returns null, so a video ends with the last instant simulated.
  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    changed_.notify_all();
  }
  /// A thread failed: both sides return null at once and what is queued is not delivered.
  void abandon() {
    {
      std::lock_guard lock(mutex_);
      abandoned_ = true;
    }
    changed_.notify_all();
  }
  /// Every filled buffer not yet popped goes back to the pool undelivered (the GUI restarts a
  /// case: frames of the old one are not worth showing).
  void recycle_filled() {
    {
      std::lock_guard lock(mutex_);
      while (!filled_.empty()) {
        free_.push_back(std::move(filled_.front()));
        filled_.pop_front();
      }
    }
    changed_.notify_all();
  }
  /// Producer: waits until the consumer has given back every buffer pushed (a restart file
  /// written now then matches the frames on disk). False when abandoned.
  bool wait_until_consumed() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return abandoned_ || free_.size() == capacity_; });
    return !abandoned_;
  }
  /// Wakes a producer waiting in acquire() to look at its `give_way` flag again. Taking the
  /// mutex first orders this after the flag was raised, so the wake-up cannot be missed.
  void wake() {
    { std::lock_guard lock(mutex_); }
    changed_.notify_all();
  }

 private:
  std::unique_ptr<T> take_front() {
    if (abandoned_ || filled_.empty()) return nullptr;
    std::unique_ptr<T> buffer = std::move(filled_.front());
    filled_.pop_front();
    return buffer;
  }

  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::unique_ptr<T>> free_;
  std::deque<std::unique_ptr<T>> filled_;
  bool closed_ = false;
  bool abandoned_ = false;
};

}  // namespace overtop::app

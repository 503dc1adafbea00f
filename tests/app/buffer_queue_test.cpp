// BufferQueue, the solver → render hand-off (STYLE §5): the producer waits when every buffer
// is in flight, close() and abandon() wake whoever waits, and no item is lost or delivered twice.
// Blocking is checked with timed waits on a future: "still blocked after 100 ms" cannot fail on
// a slow machine when the queue is right, and "woken within 10 s" leaves a loaded one room.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <set>
#include <thread>

#include "app/run/buffer_queue.h"

using namespace overtop::app;
using namespace std::chrono_literals;

namespace {

struct Item {
  long seq = -1;
};

constexpr auto kStillBlocked = 100ms;
constexpr auto kWoken = 10s;

// True when `waiter` returns within kWoken. Else the queue is abandoned, so that a broken wake-up
// fails the test instead of hanging it in the future's destructor.
template <class R>
bool woken(std::future<R>& waiter, BufferQueue<Item>& q) {
  if (waiter.wait_for(kWoken) == std::future_status::ready) return true;
  q.abandon();
  return false;
}

}  // namespace

TEST(BufferQueue, ProducerBlocksWhileEveryBufferIsInFlightUntilOneIsReleased) {
  BufferQueue<Item> q(2);
  auto a = q.acquire();
  auto b = q.acquire();
  ASSERT_TRUE(a && b);
  q.push(std::move(a));
  auto drawn = q.pop();  // on screen: still in flight
  ASSERT_TRUE(drawn);
  std::promise<void> started;
  auto got = std::async(std::launch::async, [&] {
    started.set_value();
    return q.acquire() != nullptr;
  });
  started.get_future().wait();
  EXPECT_EQ(got.wait_for(kStillBlocked), std::future_status::timeout) << "acquire() did not wait for a free buffer";
  q.release(std::move(drawn));
  ASSERT_TRUE(woken(got, q)) << "release() did not wake the producer";
  EXPECT_TRUE(got.get());
}

TEST(BufferQueue, CloseWakesAWaitingProducerWithNull) {
  BufferQueue<Item> q(1);
  auto only = q.acquire();
  ASSERT_TRUE(only);
  auto got = std::async(std::launch::async, [&] { return q.acquire() == nullptr; });
  EXPECT_EQ(got.wait_for(kStillBlocked), std::future_status::timeout);
  q.close();
  ASSERT_TRUE(woken(got, q)) << "close() did not wake the producer";
  EXPECT_TRUE(got.get());
}

TEST(BufferQueue, CloseWakesAWaitingConsumerWithNull) {
  BufferQueue<Item> q(2);
  auto got = std::async(std::launch::async, [&] { return q.pop() == nullptr; });
  EXPECT_EQ(got.wait_for(kStillBlocked), std::future_status::timeout) << "pop() returned with nothing queued";
  q.close();
  ASSERT_TRUE(woken(got, q)) << "close() did not wake the consumer";
  EXPECT_TRUE(got.get());
}

TEST(BufferQueue, AbandonWakesBothSidesAndDeliversNothingQueued) {
  BufferQueue<Item> q(2);
  auto a = q.acquire();
  auto b = q.acquire();
  q.push(std::move(a));
  auto producer = std::async(std::launch::async, [&] { return q.acquire() == nullptr; });
  EXPECT_EQ(producer.wait_for(kStillBlocked), std::future_status::timeout);
  q.abandon();
  ASSERT_TRUE(woken(producer, q)) << "abandon() did not wake the producer";
  EXPECT_TRUE(producer.get());
  EXPECT_EQ(q.pop(), nullptr) << "an abandoned queue delivered what was queued";
}

TEST(BufferQueue, RaisedGiveWayFlagAndWakeReleaseAWaitingProducer) {
  BufferQueue<Item> q(1);
  auto only = q.acquire();
  std::atomic<bool> command{false};
  auto got = std::async(std::launch::async, [&] { return q.acquire(&command) == nullptr; });
  EXPECT_EQ(got.wait_for(kStillBlocked), std::future_status::timeout);
  command = true;
  q.wake();
  ASSERT_TRUE(woken(got, q)) << "wake() did not make acquire() give way";
  EXPECT_TRUE(got.get());
  // Lowered again, the flag no longer stands in the way of a free buffer.
  command = false;
  q.release(std::move(only));
  EXPECT_NE(q.acquire(&command), nullptr);
}

TEST(BufferQueue, EveryItemArrivesOnceAndInOrderAcrossTwoThreads) {
  constexpr long kItems = 20000;
  BufferQueue<Item> q(3);
  std::thread producer([&] {
    for (long i = 0; i < kItems; ++i) {
      auto item = q.acquire();
      if (!item) return;
      item->seq = i;
      q.push(std::move(item));
    }
    q.close();
  });
  std::vector<long> seen;
  seen.reserve(kItems);
  std::set<const Item*> buffers;
  while (auto item = q.pop()) {
    seen.push_back(item->seq);
    buffers.insert(item.get());
    item->seq = -1;  // a buffer delivered again without being refilled would show -1
    q.release(std::move(item));
  }
  producer.join();
  ASSERT_EQ(static_cast<long>(seen.size()), kItems);
  for (long i = 0; i < kItems; ++i) ASSERT_EQ(seen[static_cast<std::size_t>(i)], i) << "at position " << i;
  EXPECT_LE(buffers.size(), 3u) << "buffers were allocated beyond the pool";
}

TEST(BufferQueue, PopAfterCloseDrainsWhatWasPushedThenReturnsNull) {
  BufferQueue<Item> q(3);
  for (long i = 0; i < 3; ++i) {
    auto item = q.acquire();
    item->seq = i;
    q.push(std::move(item));
  }
  q.close();
  EXPECT_EQ(q.acquire(), nullptr) << "a closed queue still hands out buffers to fill";
  for (long i = 0; i < 3; ++i) {
    auto item = q.pop();
    ASSERT_TRUE(item) << "item " << i << " lost at close";
    EXPECT_EQ(item->seq, i);
  }
  EXPECT_EQ(q.pop(), nullptr);
  EXPECT_EQ(q.try_pop(), nullptr);
}

TEST(BufferQueue, TryPopDoesNotWaitAndRecycledItemsReturnToThePool) {
  BufferQueue<Item> q(2);
  EXPECT_EQ(q.try_pop(), nullptr);
  q.push(q.acquire());
  q.push(q.acquire());
  q.recycle_filled();
  EXPECT_EQ(q.try_pop(), nullptr) << "recycled items were still delivered";
  // Both buffers are free again: two acquires that do not block.
  auto got = std::async(std::launch::async, [&] { return q.acquire() && q.acquire(); });
  ASSERT_TRUE(woken(got, q)) << "recycled buffers did not return to the pool";
  EXPECT_TRUE(got.get());
}

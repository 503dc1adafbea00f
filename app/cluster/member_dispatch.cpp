#include "app/cluster/member_dispatch.h"

#include <mpi.h>
#include <omp.h>

#include <chrono>
#include <mutex>
#include <thread>

namespace overtop::app {
namespace {

constexpr int kTagFree = 1;    // rank → 0: "I am free" (payload 1: "and I was stopped")
constexpr int kTagMember = 2;  // 0 → rank: the member to run, or -1: no more

// Waits for `request` without spinning: a blocking MPI call polls a core at 100 %, and on a
// workstation the ranks' solvers need every core.
void wait_gently(MPI_Request& request, MPI_Status* status) {
  int done = 0;
  while (true) {
    MPI_Test(&request, &done, status);
    if (done) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::vector<int> serve(const MpiSession& mpi, std::size_t count, const std::function<void(std::size_t)>& run,
                       std::atomic<bool>& stop, int local_threads) {
  std::mutex mutex;
  std::size_t next = 0;
  std::vector<int> ran_on(count, -1);
  auto take = [&](int rank) -> long {
    std::lock_guard lock(mutex);
    if (stop.load() || next >= count) return -1;
    ran_on[next] = rank;
    return static_cast<long>(next++);
  };
  std::thread local([&] {
    omp_set_num_threads(local_threads);
    for (long k; (k = take(0)) >= 0;) run(static_cast<std::size_t>(k));
  });
  for (int busy = mpi.size() - 1; busy > 0;) {
    int stopped = 0;
    MPI_Request request;
    MPI_Status status;
    MPI_Irecv(&stopped, 1, MPI_INT, MPI_ANY_SOURCE, kTagFree, MPI_COMM_WORLD, &request);
    wait_gently(request, &status);
    if (stopped) stop.store(true);
    int member = static_cast<int>(take(status.MPI_SOURCE));
    MPI_Send(&member, 1, MPI_INT, status.MPI_SOURCE, kTagMember, MPI_COMM_WORLD);
    if (member < 0) --busy;
  }
  local.join();
  return ran_on;
}

void work(const std::function<void(std::size_t)>& run, const std::atomic<bool>& stop) {
  while (true) {
    int stopped = stop.load() ? 1 : 0;
    MPI_Send(&stopped, 1, MPI_INT, 0, kTagFree, MPI_COMM_WORLD);
    int member = -1;
    MPI_Request request;
    MPI_Irecv(&member, 1, MPI_INT, 0, kTagMember, MPI_COMM_WORLD, &request);
    wait_gently(request, MPI_STATUS_IGNORE);
    if (member < 0) return;
    run(static_cast<std::size_t>(member));
  }
}

}  // namespace

std::vector<int> dispatch_members(const MpiSession& mpi, std::size_t count,
                                  const std::function<void(std::size_t)>& run, std::atomic<bool>& stop,
                                  int local_threads) {
  if (mpi.is_root()) return serve(mpi, count, run, stop, local_threads);
  work(run, stop);
  return {};
}

}  // namespace overtop::app

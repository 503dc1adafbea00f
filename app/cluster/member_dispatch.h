#pragma once
// A study's members spread over MPI ranks, each member whole on one rank, handed out one at a
// time as ranks become free: rank 0 keeps the queue, so a long member holds up only its own
// rank. Rank 0 runs members too, on a second thread, while its main thread serves the others
// (the only thread that calls MPI). The members' results travel by the shared file system
// (each writes its own run folder), not by MPI.
#include <atomic>
#include <cstddef>
#include <functional>
#include <vector>

#include "app/cluster/mpi_session.h"

namespace overtop::app {

/// Calls `run(k)` once for each k = 0 … count-1 somewhere among the ranks; a collective call.
/// `run` must not throw. Once `stop` is set on any rank (Ctrl-C, SIGTERM) no rank starts
/// another member, and rank 0 sets its own `stop` so that its member ends at its next step too.
/// Returns, on rank 0, the rank each member ran on (-1: not started); elsewhere, nothing.
/// `local_threads` is the OpenMP team of rank 0's member thread.
std::vector<int> dispatch_members(const MpiSession& mpi, std::size_t count,
                                  const std::function<void(std::size_t)>& run, std::atomic<bool>& stop,
                                  int local_threads);

}  // namespace overtop::app

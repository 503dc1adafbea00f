#pragma once
// Open MPI for a process that mpirun or srun started; nothing for one started by hand, which
// then behaves exactly as a build without MPI (no MPI_Init, no MPI library call at all).
#include <string>

namespace overtop::app {

/// True when a launcher (mpirun, srun) started this process: it left its rank in the
/// environment (OMPI_COMM_WORLD_RANK, PMIX_RANK or PMI_RANK).
bool launched_by_mpi();

/// MPI_Init_thread (MPI_THREAD_FUNNELED: only the main thread calls MPI) in the constructor
/// when launched_by_mpi(), MPI_Finalize in the destructor. One per process.
class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }
  /// More than one rank: the work is spread.
  bool spread() const { return size_ > 1; }

  /// Rank 0's `value` on every rank (a collective call: every rank must make it).
  int share_from_root(int value) const;
  std::string share_from_root(const std::string& value) const;

 private:
  bool initialised_ = false;
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace overtop::app

#pragma once
// `mpirun -np N overtop compare …`: the compare's members spread over MPI ranks (DESIGN §4).
// Rank 0 makes the compare folder and every member's folder; each member then runs whole on
// one rank as `overtop run` runs it, into its folder, with its own video at the size of its
// tile; rank 0 tiles those videos into compare.mp4 and writes the charts and reports from the
// members' folders. Each member's numbers are those of the one-process compare: the solver's
// results do not depend on where or on how many threads it runs.
#include "app/cluster/mpi_session.h"
#include "app/compare/plan.h"
#include "app/compare/run.h"

namespace overtop::app {

/// A collective call. Throws RunFolderError on every rank when rank 0 cannot make the folders
/// (nothing run). The outcome is rank 0's; other ranks return the same status.
CompareOutcome run_compare_spread(const ComparePlan& plan, const CompareOptions& options, const MpiSession& mpi);

}  // namespace overtop::app

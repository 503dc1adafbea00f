#include "kernel_sum.h"

#include "neighbour_sums.h"

namespace overtop::solver {

void compute_kernel_sum(Particles& p, const NeighborGrid& grid, const SphContext& ctx) {
  compute_neighbour_sums<true, false>(p, grid, ctx, SpsModel{});
}

}  // namespace overtop::solver

#include "kernel_sum.h"

namespace overtop::solver {

void compute_kernel_sum(Particles& p, const NeighborGrid& grid, const SphContext& ctx) {
  const Index n = static_cast<Index>(p.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(p.kind[ui])) {
      store_wall_kernel_sum(p, ui);
      continue;
    }
    KernelSumSums s = start_kernel_sum(p, ui, ctx.kernel);
    for_each_neighbour(p, grid, ctx, i, [&](Index j, const Vec2& rij, Real r) {
      const auto uj = static_cast<std::size_t>(j);
      s.add(p.mass[uj] / p.density[uj], rij, r, ctx.kernel.gradient_factor(r), ctx.kernel);
    });
    store_kernel_sum(p, ui, s);
  }
}

}  // namespace overtop::solver

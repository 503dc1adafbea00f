#include "kernel_sum.h"

namespace overtop::solver {

void compute_kernel_sum(Particles& p, const NeighborGrid& grid, const SphContext& ctx) {
  const Index n = static_cast<Index>(p.size());
  const Real w0 = ctx.kernel.value(0.0);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(p.kind[ui])) {
      p.kernel_sum[ui] = 1.0;
      p.position_divergence[ui] = 2.0;
      continue;
    }
    Real lambda = w0 * p.mass[ui] / p.density[ui];
    Real div = 0.0;
    Index count = 0;
    for_each_neighbour(p, grid, ctx, i, [&](Index j, const Vec2& rij, Real r) {
      const auto uj = static_cast<std::size_t>(j);
      const Real vj = p.mass[uj] / p.density[uj];
      lambda += vj * ctx.kernel.value(r);
      div -= vj * rij.squaredNorm() * ctx.kernel.gradient_factor(r);
      ++count;
    });
    p.kernel_sum[ui] = lambda;
    p.position_divergence[ui] = div;
    p.neighbour_count[ui] = count;
  }
}

}  // namespace overtop::solver

#include "wall_boundary.h"

#include <algorithm>

namespace overtop::solver {

void extrapolate_wall_state(Particles& p, const NeighborGrid& grid, const SphContext& ctx) {
  const Index n = static_cast<Index>(p.size());
#pragma omp parallel for schedule(dynamic, kNeighbourChunk)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (is_fluid(p.kind[ui])) continue;
    Real w_sum = 0.0, p_sum = 0.0;
    Vec2 u_sum = Vec2::Zero(), rho_r_sum = Vec2::Zero();
    for_each_neighbour(p, grid, ctx, i, [&](Index j, const Vec2& rij, Real r) {
      const auto uj = static_cast<std::size_t>(j);
      if (!is_fluid(p.kind[uj])) return;
      const Real w = ctx.kernel.value(r);
      w_sum += w;
      p_sum += p.pressure[uj] * w;
      u_sum += p.velocity[uj] * w;
      rho_r_sum += p.density[uj] * rij * w;
    });
    const Vec2 uw = p.prescribed_velocity[ui];
    if (w_sum <= 0.0) {
      p.pressure[ui] = 0.0;
      p.density[ui] = ctx.eos.rho0();
      p.wall_velocity[ui] = uw;
      continue;
    }
    const Vec2 g_rel = ctx.gravity - p.prescribed_acceleration[ui];
    // Never below zero: a wall particle above the water line would otherwise get the hydrostatic
    // term's suction (g·r_wf < 0) and pull the fluid up the wall, which makes water climb and
    // stick to vertical walls and sets a still tank sloshing from its sides.
    p.pressure[ui] = std::max(0.0, (p_sum + g_rel.dot(rho_r_sum)) / w_sum);
    p.density[ui] = ctx.eos.density(p.pressure[ui]);
    p.wall_velocity[ui] = 2.0 * uw - u_sum / w_sum;  // mirrors the fluid velocity: no slip
  }
}

}  // namespace overtop::solver

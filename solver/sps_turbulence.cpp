#include "sps_turbulence.h"

#include <cmath>

namespace overtop::solver {

void store_sps_turbulence(Particles& p, std::size_t i, const VelocityGradientSum& s, Real l2) {
  const auto& g = s.grad;
  const Real sxx = g(0, 0), syy = g(1, 1), sxy = 0.5 * (g(0, 1) + g(1, 0));
  const Real strain = std::sqrt(2.0 * (sxx * sxx + syy * syy + 2.0 * sxy * sxy));
  p.nu_turbulent[i] = l2 * strain;
  p.vorticity[i] = static_cast<float>(g(1, 0) - g(0, 1));
}

void compute_sps_turbulence(Particles& p, const NeighborGrid& grid, const SphContext& ctx, Real cs) {
  const Index n = static_cast<Index>(p.size());
  const Real l2 = (cs * ctx.dr0) * (cs * ctx.dr0);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(p.kind[ui])) continue;
    VelocityGradientSum s;
    const Vec2 vi = p.velocity[ui];
    for_each_neighbour(p, grid, ctx, i, [&](Index j, const Vec2& rij, Real r) {
      const auto uj = static_cast<std::size_t>(j);
      s.add(p.mass[uj] / p.density[uj], viscous_velocity(p, uj) - vi, rij, ctx.kernel.gradient_factor(r));
    });
    store_sps_turbulence(p, ui, s, l2);
  }
}

}  // namespace overtop::solver

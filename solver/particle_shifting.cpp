#include "particle_shifting.h"

namespace overtop::solver {

void compute_particle_shift(const Particles& p, const NeighborGrid& grid, const SphContext& ctx,
                            Real coefficient, Real dt, const std::vector<char>& free_surface,
                            std::vector<Vec2>& shift) {
  const Index n = static_cast<Index>(p.size());
  const Real h = ctx.kernel.h();
  shift.assign(p.size(), Vec2::Zero());
#pragma omp parallel for schedule(dynamic, kNeighbourChunk)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(p.kind[ui])) continue;
    const Real diffusivity = coefficient * h * p.velocity[ui].norm() * dt;  // m²
    if (diffusivity <= 0.0) continue;
    Vec2 grad_c = Vec2::Zero();       // 1/m
    Vec2 grad_lambda = Vec2::Zero();  // 1/m
    const Real lambda_i = p.kernel_sum[ui];
    for_each_neighbour(p, grid, ctx, i, [&](Index j, const Vec2& rij, Real r) {
      const auto uj = static_cast<std::size_t>(j);
      const Vec2 grad_w = rij * ctx.kernel.gradient_factor(r);
      const Real vj = p.mass[uj] / p.density[uj];
      grad_c += vj * grad_w;
      grad_lambda += vj * (p.kernel_sum[uj] - lambda_i) * grad_w;
    });
    Vec2 dr = -diffusivity * grad_c;
    if (free_surface[ui]) {
      const Real norm = grad_lambda.norm();
      if (norm > 0.0) {
        const Vec2 normal = -grad_lambda / norm;
        dr -= dr.dot(normal) * normal;
      } else {
        dr = Vec2::Zero();  // no direction to trust
      }
    }
    shift[ui] = dr;
  }
}

}  // namespace overtop::solver

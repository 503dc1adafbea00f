#include "wall_boundary.h"

#include <algorithm>

#include "wall_extrapolation_simd.h"

namespace overtop::solver {

namespace {

// The wall particle's state from its sums over fluid neighbours.
void store_wall_state(Particles& p, std::size_t i, const WallSums& s, const SphContext& ctx) {
  const Vec2 uw = p.prescribed_velocity[i];
  if (s.w <= 0.0) {
    p.pressure[i] = 0.0;
    p.density[i] = ctx.eos.rho0();
    p.wall_velocity[i] = uw;
    return;
  }
  const Vec2 g_rel = ctx.gravity - p.prescribed_acceleration[i];
  // Never below zero: a wall particle above the water line would otherwise get the hydrostatic
  // term's suction (g·r_wf < 0) and pull the fluid up the wall, which makes water climb and
  // stick to vertical walls and sets a still tank sloshing from its sides.
  p.pressure[i] = std::max(0.0, (s.p + g_rel.dot(Vec2(s.rho_rx, s.rho_ry))) / s.w);
  p.density[i] = ctx.eos.density(p.pressure[i]);
  p.wall_velocity[i] = 2.0 * uw - Vec2(s.ux, s.uy) / s.w;  // mirrors the fluid velocity: no slip
}

void extrapolate_in_simd(Particles& p, const NeighborGrid& grid, const SphContext& ctx) {
  const Index n = static_cast<Index>(p.size());
  WallSumsInput in;
  in.position = p.position.data()->data();
  in.velocity = p.velocity.data()->data();
  in.pressure = p.pressure.data();
  in.density = p.density.data();
  in.kind = p.kind.data();
  in.grid = &grid;
  in.count = n;
  in.support2 = ctx.support2;
  in.inv_h = ctx.kernel.inv_h();
  in.norm = ctx.kernel.value(0.0);
  in.wendland = ctx.kernel.kind() == KernelKind::WendlandC2;
  const Index chunks = (n + kNeighbourChunk - 1) / kNeighbourChunk;
  // Each wall particle reads fluid neighbours only and writes only itself: no order between chunks.
#pragma omp parallel for schedule(dynamic, 1)
  for (Index c = 0; c < chunks; ++c) {
    const Index first = c * kNeighbourChunk, last = std::min<Index>(n, first + kNeighbourChunk);
    WallSums out[kNeighbourChunk];
    compute_wall_sums_simd(in, first, last, out);
    for (Index i = first; i < last; ++i)
      if (!is_fluid(p.kind[static_cast<std::size_t>(i)])) store_wall_state(p, static_cast<std::size_t>(i), out[i - first], ctx);
  }
}

}  // namespace

void extrapolate_wall_state(Particles& p, const NeighborGrid& grid, const SphContext& ctx, bool simd) {
  if (simd) return extrapolate_in_simd(p, grid, ctx);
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
    store_wall_state(p, ui, WallSums{w_sum, p_sum, u_sum[0], u_sum[1], rho_r_sum[0], rho_r_sum[1]}, ctx);
  }
}

}  // namespace overtop::solver

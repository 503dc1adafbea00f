#include "wave_gauge.h"

#include <algorithm>
#include <limits>

namespace overtop::solver {

WaveGauge::WaveGauge(std::string name, Real x, Real still_level)
    : Probe(std::move(name)), x_(x), still_level_(still_level) {}

std::vector<ProbeColumn> WaveGauge::columns() const { return {{"eta", "m"}, {"surface_y", "m"}}; }

Real still_water_level(const CaseSpec& spec) {
  Real level = std::numeric_limits<Real>::lowest();
  for (const FluidSpec& f : spec.fluid) {
    if (f.box) level = std::max(level, f.box->max[1]);
    for (const Vec2& q : f.polygon) level = std::max(level, q[1]);
  }
  return level;
}

Real surface_height_at(const Particles& p, const SphContext& ctx, Real x, Real floor) {
  const Real support = ctx.kernel.support();
  std::vector<std::size_t> near;
  Real top = floor;
  for (std::size_t j = 0; j < p.size(); ++j)
    if (is_fluid(p.kind[j]) && std::abs(p.position[j][0] - x) < support) top = std::max(top, p.position[j][1]);
  // Wall particles count only up to the local water top: the bed under a thin film must count
  // (or a wet slope reads as dry), but a dry wall or the paddle standing above the water would
  // hold λ above 0.5 beside it and read as water up to its top.
  for (std::size_t j = 0; j < p.size(); ++j) {
    if (std::abs(p.position[j][0] - x) >= support) continue;
    if (is_fluid(p.kind[j]) || p.position[j][1] <= top) near.push_back(j);
  }
  auto lambda = [&](Real y) {
    Real sum = 0.0;
    for (std::size_t j : near) {
      const Real r2 = (p.position[j] - Vec2(x, y)).squaredNorm();
      if (r2 < ctx.support2) sum += p.mass[j] / p.density[j] * ctx.kernel.value(std::sqrt(r2));
    }
    return sum;
  };
  // Walk down from above the highest particle in steps of dr0/8 to the first λ ≥ 0.5, then
  // interpolate linearly inside that step.
  const Real step = ctx.dr0 / 8.0;
  Real y_prev = top + support, l_prev = lambda(y_prev);
  for (Real y = y_prev - step; y >= floor; y -= step) {
    const Real l = lambda(y);
    if (l >= 0.5) return y + (y_prev - y) * (l - 0.5) / (l - l_prev);
    y_prev = y;
    l_prev = l;
  }
  return floor;
}

std::vector<Real> WaveGauge::sample(const State& state, const SphContext& ctx) {
  const Real y = surface_height_at(state.particles, ctx, x_, still_level_ - 100.0 * ctx.dr0);
  return {y - still_level_, y};
}

}  // namespace overtop::solver

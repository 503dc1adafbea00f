#include "wave_breaking.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace overtop::solver {

void BreakingDetector::observe(const State& state, const SphContext& ctx) {
  if (record_.detected) return;
  const Particles& p = state.particles;
  const Real dr0 = ctx.dr0;
  // Water columns one spacing wide: lowest and highest fluid particle.
  std::map<long long, std::pair<Real, Real>> columns;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!is_fluid(p.kind[i])) continue;
    const long long c = std::llround(std::floor(p.position[i][0] / dr0));
    auto [it, fresh] = columns.try_emplace(c, p.position[i][1], p.position[i][1]);
    if (!fresh) {
      it->second.first = std::min(it->second.first, p.position[i][1]);
      it->second.second = std::max(it->second.second, p.position[i][1]);
    }
  }
  const Real g = ctx.gravity.norm();
  Real best = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!is_fluid(p.kind[i]) || p.surface_weight[i] < 0.5) continue;
    const auto& col = columns[std::llround(std::floor(p.position[i][0] / dr0))];
    // Top of its column only: spray and the overturning jet's underside are not the crest.
    if (p.position[i][1] < col.second - 1.5 * dr0) continue;
    const Real D = col.second - col.first + dr0;
    const Real c = std::sqrt(g * D);
    const Real ratio = p.velocity[i][0] / c;
    if (ratio >= 1.0 && ratio > best) {
      best = ratio;
      record_.detected = true;
      record_.t = state.time;
      record_.x = p.position[i][0];
      record_.depth = still_level_ - (col.first - 0.5 * dr0);
      record_.speed = p.velocity[i][0];
      record_.celerity = c;
    }
  }
}

}  // namespace overtop::solver

#include "damping_zone.h"

#include <algorithm>

namespace overtop::solver {

void apply_damping_zone(Particles& p, const DampingZoneSpec& zone, Real dt) {
  if (!zone.enabled || zone.to_x == zone.from_x || !(dt > 0.0)) return;
  const Real inv_width = 1.0 / (zone.to_x - zone.from_x);
  const Index n = static_cast<Index>(p.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(p.kind[ui])) continue;
    const Real s = (p.position[ui][0] - zone.from_x) * inv_width;
    if (s <= 0.0) continue;
    const Real w = std::min(s, 1.0);
    p.velocity[ui] *= std::max(0.0, 1.0 - dt * zone.strength * w * w);
  }
}

}  // namespace overtop::solver

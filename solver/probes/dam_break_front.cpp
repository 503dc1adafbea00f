#include "dam_break_front.h"

#include <algorithm>
#include <cmath>

namespace overtop::solver {

DamBreakFront::DamBreakFront(std::string name, Vec2 back_wall_foot, Real direction)
    : Probe(std::move(name)), foot_(back_wall_foot), direction_(direction >= 0.0 ? 1.0 : -1.0) {}

std::vector<ProbeColumn> DamBreakFront::columns() const {
  return {{"front_x", "m"}, {"column_height", "m"}};
}

namespace {

// End of the run of occupied bins that starts at bin 0, bridging gaps of up to `max_gap` bins.
Real occupied_run_end(const std::vector<char>& bins, int max_gap, Real bin_width) {
  int last = -1, gap = 0;
  for (std::size_t b = 0; b < bins.size(); ++b) {
    if (bins[b]) {
      last = static_cast<int>(b);
      gap = 0;
    } else if (++gap > max_gap) {
      break;
    }
  }
  return (last + 1) * bin_width;
}

}  // namespace

std::vector<Real> DamBreakFront::sample(const State& state, const SphContext& ctx) {
  const Particles& p = state.particles;
  const Real dr0 = ctx.dr0;
  // Front: fluid within a few spacings of the bed. Height: fluid within a few spacings of the wall.
  const Real band = 4.0 * dr0;
  std::vector<char> along, up;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!is_fluid(p.kind[i])) continue;
    const Real s = (p.position[i][0] - foot_[0]) * direction_;
    const Real z = p.position[i][1] - foot_[1];
    if (s < 0.0 || z < 0.0) continue;
    if (z < band) {
      const auto b = static_cast<std::size_t>(s / dr0);
      if (b >= along.size()) along.resize(b + 1, 0);
      along[b] = 1;
    }
    if (s < band) {
      const auto b = static_cast<std::size_t>(z / dr0);
      if (b >= up.size()) up.resize(b + 1, 0);
      up[b] = 1;
    }
  }
  return {occupied_run_end(along, 2, dr0), occupied_run_end(up, 2, dr0)};
}

}  // namespace overtop::solver

#include "return_pump.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "probes/wave_gauge.h"

namespace overtop::solver {

ReturnPump::ReturnPump(const CaseSpec& spec, const SphContext& ctx, Real gate_x) : dr0_(spec.dr0) {
  const Real d = spec.waves.depth > 0.0 ? spec.waves.depth : fluid_height(spec);
  const Real paddle = spec.waves.type != WaveType::None ? spec.waves.paddle_x : spec.domain.min[0];
  x_from_ = spec.return_pump.x_from;
  x_to_ = spec.return_pump.x_to;
  if (x_from_ == 0.0 && x_to_ == 0.0) {
    x_from_ = paddle + 0.5 * d;
    x_to_ = paddle + 1.5 * d;
  }
  slots_ = std::max(1, static_cast<int>(std::floor((x_to_ - x_from_) / dr0_)));
  const Real support = ctx.kernel.support();
  const Real level = spec.structure ? spec.structure->still_water_level : still_water_level(spec);
  const Real crest = spec.structure ? level + spec.structure->crest_height : level;
  collect_x_ = gate_x + support;
  collect_below_ = crest - support;
  floor_ = level - d - support;
}

std::vector<Index> ReturnPump::run(Particles& p, const SphContext& ctx) {
  std::vector<std::pair<Index, std::size_t>> basin;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (is_fluid(p.kind[i]) && p.position[i][0] > collect_x_ && p.position[i][1] < collect_below_)
      basin.emplace_back(p.id[i], i);
  std::vector<Index> moved;
  if (basin.empty()) return moved;
  std::sort(basin.begin(), basin.end());
  if (basin.size() > static_cast<std::size_t>(slots_)) basin.resize(static_cast<std::size_t>(slots_));
  for (const auto& [id, i] : basin) {
    const Real x = x_from_ + (static_cast<Real>(next_slot_ % slots_) + 0.5) * dr0_;
    ++next_slot_;
    const Real surface = surface_height_at(p, ctx, x, floor_);
    // The water under the landing point: the highest fluid particle within a spacing of it.
    std::size_t under = i;
    Real top = -std::numeric_limits<Real>::infinity();
    for (std::size_t j = 0; j < p.size(); ++j)
      if (j != i && is_fluid(p.kind[j]) && std::abs(p.position[j][0] - x) < dr0_ && p.position[j][1] > top) {
        top = p.position[j][1];
        under = j;
      }
    returned_volume_ += p.mass[i] / p.density[i];
    ++returned_particles_;
    p.position[i] = Vec2(x, surface + 0.5 * dr0_);
    p.velocity[i] = under != i ? p.velocity[under] : Vec2::Zero();
    p.density[i] = p.density[under];
    p.pressure[i] = p.pressure[under];
    if (i < p.position0.size()) p.position0[i] = p.position[i];
    if (i < p.velocity0.size()) p.velocity0[i] = p.velocity[i];
    if (i < p.density0.size()) p.density0[i] = p.density[i];
    moved.push_back(id);
  }
  return moved;
}

void ReturnPump::save_state(StateWriter& w) const {
  w.put_tag("PUMP");
  w.put(next_slot_);
  w.put(returned_volume_);
  w.put(returned_particles_);
}

void ReturnPump::restore_state(StateReader& r) {
  r.expect_tag("PUMP", "return pump");
  r.get(next_slot_);
  r.get(returned_volume_);
  r.get(returned_particles_);
}

}  // namespace overtop::solver

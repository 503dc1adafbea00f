#include "overtopping_gate.h"

#include <algorithm>
#include <cmath>

namespace overtop::solver {

OvertoppingGate::OvertoppingGate(std::string name, Real x) : Probe(std::move(name)), x_(x) {}

std::vector<ProbeColumn> OvertoppingGate::columns() const { return {{"volume", "m3/m"}, {"discharge", "m2/s"}}; }

void OvertoppingGate::observe(const State& state) {
  const Particles& p = state.particles;
  // Serial on purpose: one compare per particle per step is cheap beside the step, and a
  // particle's credit depends only on its own state, so the order here does not matter.
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!is_fluid(p.kind[i])) continue;
    const std::size_t id = static_cast<std::size_t>(p.id[i]);
    if (id >= side_.size()) {  // the first observe: ids are fixed when the case is built
      side_.resize(id + 1, -1);
      start_side_.resize(id + 1, -1);
      credited_.resize(id + 1, 0.0);
      banked_.resize(id + 1, 0.0);
    }
    const signed char now = p.position[i][0] > x_ ? 1 : 0;
    if (side_[id] < 0) {
      side_[id] = start_side_[id] = now;
      continue;
    }
    if (now == side_[id]) continue;
    side_[id] = now;
    const Real v = p.mass[i] / p.density[i];
    if (now == start_side_[id]) credited_[id] = 0.0;  // back where it started: it brought nothing
    else credited_[id] = now == 1 ? v : -v;
  }
}

Real OvertoppingGate::volume() const {
  Real total = 0.0;
  for (std::size_t id = 0; id < credited_.size(); ++id) total += credited_[id] + banked_[id];
  return total;
}

void OvertoppingGate::returned(const std::vector<Index>& ids) {
  for (Index raw : ids) {
    const std::size_t id = static_cast<std::size_t>(raw);
    if (id >= side_.size()) continue;
    banked_[id] += credited_[id];
    credited_[id] = 0.0;
    side_[id] = start_side_[id] = 0;
  }
}

std::vector<Real> OvertoppingGate::sample(const State& state, const SphContext& /*ctx*/) {
  const Real v = volume();
  const Real dt = state.time - last_time_;
  const Real q = dt > 0.0 ? (v - last_volume_) / dt : 0.0;
  last_time_ = state.time;
  last_volume_ = v;
  return {v, q};
}

void OvertoppingGate::save_state(StateWriter& w) const {
  w.put_tag("GATE");
  w.put_vector(side_);
  w.put_vector(start_side_);
  w.put_vector(credited_);
  w.put_vector(banked_);
  w.put(last_time_);
  w.put(last_volume_);
}

void OvertoppingGate::restore_state(StateReader& r) {
  r.expect_tag("GATE", "overtopping gate " + name());
  r.get_vector(side_);
  r.get_vector(start_side_);
  r.get_vector(credited_);
  r.get_vector(banked_);
  r.get(last_time_);
  r.get(last_volume_);
  if (start_side_.size() != side_.size() || credited_.size() != side_.size() || banked_.size() != side_.size()) r.fail("gate arrays of different lengths");
}

}  // namespace overtop::solver

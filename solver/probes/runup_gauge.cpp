#include "runup_gauge.h"

#include <algorithm>

#include "solver/geometry.h"

namespace overtop::solver {

RunupGauge::RunupGauge(std::string name, Vec2 toe, Vec2 top, Real still_level, Real dr0)
    : Probe(std::move(name)), toe_(toe), top_(top), still_level_(still_level), contact_(1.5 * dr0),
      max_(toe[1] - still_level) {}

std::vector<ProbeColumn> RunupGauge::columns() const { return {{"runup", "m"}, {"runup_max", "m"}}; }

Real runup_on_face(const Particles& p, const Vec2& toe, const Vec2& top, Real still_level, Real contact) {
  // Only the fluid side of the face: the face's wall particles sit on its right-hand side
  // (walking toe → top), so fluid is on the left; a particle under the crest's wall layers
  // cannot be there, but a test need not rely on that.
  const Vec2 t = (top - toe).normalized();
  const Vec2 left(-t[1], t[0]);
  Real highest = toe[1];
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!is_fluid(p.kind[i])) continue;
    const Vec2& x = p.position[i];
    if ((x - toe).dot(left) < 0.0) continue;
    if (distance_to_segment(x, toe, top) <= contact) highest = std::max(highest, x[1]);
  }
  return highest - still_level;
}

void RunupGauge::observe(const State& state) {
  now_ = runup_on_face(state.particles, toe_, top_, still_level_, contact_);
  max_ = seen_ ? std::max(max_, now_) : now_;
  seen_ = true;
}

std::vector<Real> RunupGauge::sample(const State& state, const SphContext& /*ctx*/) {
  observe(state);
  return {now_, max_};
}

void RunupGauge::save_state(StateWriter& w) const {
  w.put_tag("RUNU");
  w.put(max_);
  w.put(now_);
  w.put(seen_);
}

void RunupGauge::restore_state(StateReader& r) {
  r.expect_tag("RUNU", "run-up gauge " + name());
  r.get(max_);
  r.get(now_);
  r.get(seen_);
}

}  // namespace overtop::solver

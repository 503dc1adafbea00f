#pragma once
// Run-up gauge (DESIGN §2 Measurements): on a sloping seawall, the highest elevation above still
// water reached by fluid in contact with the seaward face, i.e. fluid particles within
// 1.5·dr0 of the face's line (the first fluid row rests dr0/2 off it; 1.5·dr0 admits a film one
// particle thick and a particle lifting off, not spray that has left the face).
#include "probe.h"

namespace overtop::solver {

class RunupGauge final : public Probe {
 public:
  /// The seaward face runs from `toe` to `top` (m); elevations are measured from `still_level`.
  RunupGauge(std::string name, Vec2 toe, Vec2 top, Real still_level, Real dr0);
  /// `runup [m]` at the output instant, `runup_max [m]` the highest over every step so far.
  std::vector<ProbeColumn> columns() const override;
  void observe(const State& state) override;
  std::vector<Real> sample(const State& state, const SphContext& ctx) override;

  void save_state(StateWriter& w) const override;
  void restore_state(StateReader& r) override;

 private:
  Vec2 toe_, top_;
  Real still_level_;
  Real contact_;
  Real max_;
  Real now_ = 0.0;
  bool seen_ = false;
};

/// Highest y − still_level (m) of fluid within `contact` of the segment [toe, top]; the toe's
/// elevation minus still_level when no fluid touches it (a dry face reads as run-up down to the toe).
Real runup_on_face(const Particles& p, const Vec2& toe, const Vec2& top, Real still_level, Real contact);

}  // namespace overtop::solver

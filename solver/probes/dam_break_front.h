#pragma once
// Surge front of a dam break: the leading edge of the fluid along the bed, measured from the
// column's back wall (so it equals the column width a at t = 0), and the water height at that
// wall. Detached splashes ahead of the body are not counted: the front is the end of the run of
// occupied dr0-bins that starts at the back wall (gaps of up to two bins bridged).
#include "probe.h"

namespace overtop::solver {

class DamBreakFront final : public Probe {
 public:
  DamBreakFront(std::string name, Vec2 back_wall_foot, Real direction);
  std::vector<ProbeColumn> columns() const override;
  std::vector<Real> sample(const State& state, const SphContext& ctx) override;

 private:
  Vec2 foot_;
  Real direction_;
};

}  // namespace overtop::solver

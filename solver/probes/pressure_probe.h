#pragma once
// Pressure at a point, Shepard-interpolated over fluid and wall particles (walls carry their
// Adami-extrapolated pressure, so a probe on a wall face reads the wall pressure).
#include "probe.h"

namespace overtop::solver {

class PressureProbe final : public Probe {
 public:
  PressureProbe(std::string name, Vec2 position);
  std::vector<ProbeColumn> columns() const override;
  std::vector<Real> sample(const State& state, const SphContext& ctx) override;

 private:
  Vec2 x_;
};

// Shepard interpolation of p at x over every particle (no grid: probes run at output instants).
Real shepard_pressure(const Particles& p, const SphContext& ctx, const Vec2& x);

}  // namespace overtop::solver

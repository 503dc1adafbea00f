#pragma once
// Wave gauge: free-surface elevation at x from the kernel sum along a vertical line. λ(y) =
// Σ_j V_j W(|(x, y) − r_j|) is ≈ 1 inside the water and falls to 0.5 half a spacing above the top
// particle row, which is where the surface of the continuum lies; the gauge returns the highest
// such crossing, so spray above the surface is not read as water. Wall and paddle particles enter
// the sum only up to the highest water particle near the line, so a gauge beside a wall or the
// paddle does not read the dry wall above the water as water.
#include "probe.h"

namespace overtop::solver {

class WaveGauge final : public Probe {
 public:
  WaveGauge(std::string name, Real x, Real still_level);
  std::vector<ProbeColumn> columns() const override;
  std::vector<Real> sample(const State& state, const SphContext& ctx) override;

 private:
  Real x_;
  Real still_level_;
};

// The highest y at which the kernel sum on the vertical line through x falls through 0.5;
// returns `floor` when no water is there.
Real surface_height_at(const Particles& p, const SphContext& ctx, Real x, Real floor);

// Undisturbed water level of a case: the top of its highest fluid box.
Real still_water_level(const CaseSpec& spec);

}  // namespace overtop::solver

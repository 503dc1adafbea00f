#include "pressure_probe.h"

namespace overtop::solver {

PressureProbe::PressureProbe(std::string name, Vec2 position) : Probe(std::move(name)), x_(position) {}

std::vector<ProbeColumn> PressureProbe::columns() const { return {{"pressure", "Pa"}}; }

Real shepard_pressure(const Particles& p, const SphContext& ctx, const Vec2& x) {
  Real num = 0.0, den = 0.0;
  for (std::size_t j = 0; j < p.size(); ++j) {
    const Real r2 = (x - p.position[j]).squaredNorm();
    if (r2 >= ctx.support2) continue;
    const Real w = ctx.kernel.value(std::sqrt(r2)) * p.mass[j] / p.density[j];
    num += p.pressure[j] * w;
    den += w;
  }
  return den > 0.0 ? num / den : 0.0;
}

std::vector<Real> PressureProbe::sample(const State& state, const SphContext& ctx) {
  return {shepard_pressure(state.particles, ctx, x_)};
}

}  // namespace overtop::solver

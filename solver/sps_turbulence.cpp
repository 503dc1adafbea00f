#include "sps_turbulence.h"

#include <cmath>

#include "neighbour_sums.h"

namespace overtop::solver {

void store_sps_turbulence(Particles& p, std::size_t i, const VelocityGradientSum& s, Real l2, const SpsModel& m) {
  const auto& g = s.grad;
  const Real sxx = g(0, 0), syy = g(1, 1), sxy = 0.5 * (g(0, 1) + g(1, 0));
  const Real strain = std::sqrt(2.0 * (sxx * sxx + syy * syy + 2.0 * sxy * sxy));
  const Real f = van_driest_factor(s.wall_distance, strain, m);
  p.nu_turbulent[i] = f * f * l2 * strain;
  p.vorticity[i] = static_cast<float>(g(1, 0) - g(0, 1));
}

void compute_sps_turbulence(Particles& p, const NeighborGrid& grid, const SphContext& ctx, const SpsModel& m) {
  compute_neighbour_sums<false, true>(p, grid, ctx, m);
}

}  // namespace overtop::solver

#include "viscosity_fields.h"

#include "kernel_sum.h"
#include "sps_turbulence.h"
#include "surface_viscosity.h"
#include "wall_boundary.h"

namespace overtop::solver {

ViscositySettings make_viscosity_settings(const CaseSpec& spec) {
  ViscositySettings s;
  s.nu_water = spec.solver.nu_water;
  s.cs = spec.turbulence.model == TurbulenceModel::Sps ? spec.turbulence.cs : 0.0;
  s.nu_s = resolved_surface_viscosity(spec);
  s.surface = spec.surface_viscosity;
  s.surface_each_step = spec.surface_viscosity.enabled || spec.solver.scheme == SchemeKind::Isph;
  return s;
}

namespace {

// The kernel sum and the SPS velocity gradient in one neighbour loop: they read the same pairs,
// and as two loops they made a wave step half as costly again (docs/performance.md).
void compute_kernel_sum_and_sps(Particles& p, const NeighborGrid& grid, const SphContext& ctx, Real cs) {
  const Index n = static_cast<Index>(p.size());
  const Real l2 = (cs * ctx.dr0) * (cs * ctx.dr0);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(p.kind[ui])) {
      store_wall_kernel_sum(p, ui);
      continue;
    }
    KernelSumSums sums = start_kernel_sum(p, ui, ctx.kernel);
    VelocityGradientSum gradient;
    const Vec2 vi = p.velocity[ui];
    for_each_neighbour(p, grid, ctx, i, [&](Index j, const Vec2& rij, Real r) {
      const auto uj = static_cast<std::size_t>(j);
      const Real vj = p.mass[uj] / p.density[uj];
      const Real f = ctx.kernel.gradient_factor(r);
      sums.add(vj, rij, r, f, ctx.kernel);
      gradient.add(vj, viscous_velocity(p, uj) - vi, rij, f);
    });
    store_kernel_sum(p, ui, sums);
    store_sps_turbulence(p, ui, gradient, l2);
  }
}

}  // namespace

void update_viscosity_fields(Particles& p, const NeighborGrid& grid, const SphContext& ctx,
                             const ViscositySettings& settings) {
  extrapolate_wall_state(p, grid, ctx);
  // Without SPS ν_T stays 0 from the initial state; the vorticity waits for an output.
  if (settings.surface_each_step && settings.cs > 0.0)
    compute_kernel_sum_and_sps(p, grid, ctx, settings.cs);
  else if (settings.surface_each_step)
    compute_kernel_sum(p, grid, ctx);
  else if (settings.cs > 0.0)
    compute_sps_turbulence(p, grid, ctx, settings.cs);
  apply_surface_viscosity(p, settings.surface, settings.nu_s, settings.nu_water);
}

void update_output_fields(Particles& p, const NeighborGrid& grid, const SphContext& ctx,
                          const ViscositySettings& settings) {
  if (!settings.surface_each_step) {
    compute_kernel_sum(p, grid, ctx);
    apply_surface_viscosity(p, settings.surface, settings.nu_s, settings.nu_water);
  }
  if (settings.cs <= 0.0) compute_sps_turbulence(p, grid, ctx, 0.0);
}

}  // namespace overtop::solver

#include "surface_viscosity.h"

#include "kernel_sum.h"
#include "lattice_kernel_sums.h"

namespace overtop::solver {

void apply_surface_viscosity(Particles& p, const SurfaceViscositySpec& spec, Real nu_s, Real nu_w) {
  const Index n = static_cast<Index>(p.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(p.kind[ui])) {
      p.surface_weight[ui] = 0.0;
      p.nu_effective[ui] = nu_w;
      continue;
    }
    const Real w = spec.criterion == SurfaceCriterion::KernelSum
                       ? surface_weight_from_kernel_sum(p.kernel_sum[ui], spec.ramp_full, spec.ramp_none)
                       : (p.position_divergence[ui] < spec.divergence_threshold ? 1.0 : 0.0);
    p.surface_weight[ui] = w;
    p.nu_effective[ui] = nu_w + p.nu_turbulent[ui] + w * nu_s;
  }
}

SurfaceViscositySpec resolve_surface_ramp(const SurfaceViscositySpec& spec, const Kernel& kernel, Real dr0) {
  SurfaceViscositySpec s = spec;
  if (!spec.ramp_relative) return s;
  const LatticeKernelSums sums = lattice_kernel_sums(kernel, dr0);
  const Real span = sums.bulk - sums.top_row;
  s.ramp_full = sums.top_row + spec.ramp_lattice_full * span;
  s.ramp_none = sums.top_row + spec.ramp_lattice_none * span;
  return s;
}

}  // namespace overtop::solver

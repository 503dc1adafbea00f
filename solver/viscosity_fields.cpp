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
  return s;
}

void update_viscosity_fields(Particles& p, const NeighborGrid& grid, const SphContext& ctx,
                             const ViscositySettings& settings) {
  extrapolate_wall_state(p, grid, ctx);
  compute_kernel_sum(p, grid, ctx);
  compute_sps_turbulence(p, grid, ctx, settings.cs);
  apply_surface_viscosity(p, settings.surface, settings.nu_s, settings.nu_water);
}

}  // namespace overtop::solver

#include "viscosity_fields.h"

#include "neighbour_sums.h"
#include "surface_viscosity.h"

namespace overtop::solver {

ViscositySettings make_viscosity_settings(const CaseSpec& spec) {
  ViscositySettings s;
  s.nu_water = spec.solver.nu_water;
  s.cs = spec.turbulence.model == TurbulenceModel::Sps ? spec.turbulence.cs : 0.0;
  s.van_driest_a = spec.turbulence.wall_damping == WallDamping::VanDriest ? spec.turbulence.van_driest_a : 0.0;
  s.nu_s = resolved_surface_viscosity(spec);
  s.surface = resolve_surface_ramp(spec.surface_viscosity,
                                   Kernel(spec.solver.kernel, spec.solver.h_over_dr0 * spec.dr0), spec.dr0);
  s.surface_each_step = spec.surface_viscosity.enabled || spec.solver.scheme == SchemeKind::Isph;
  return s;
}

namespace {

template <bool kKernelSum, bool kSps>
bool neighbour_sums_with_correction(Particles& p, const NeighborGrid& grid, const SphContext& ctx,
                                    const ViscositySettings& settings, const CorrectionTarget& correction) {
  if (correction.out) {
    compute_neighbour_sums<kKernelSum, kSps, true>(p, grid, ctx, sps_model(settings), correction, settings.simd);
    return true;
  }
  compute_neighbour_sums<kKernelSum, kSps>(p, grid, ctx, sps_model(settings), {}, settings.simd);
  return false;
}

}  // namespace

bool compute_kernel_sum_and_sps(Particles& p, const NeighborGrid& grid, const SphContext& ctx,
                                const ViscositySettings& settings, const CorrectionTarget& correction) {
  // Without SPS ν_T stays 0 from the initial state; the vorticity waits for an output.
  if (settings.surface_each_step && settings.cs > 0.0)
    return neighbour_sums_with_correction<true, true>(p, grid, ctx, settings, correction);
  if (settings.surface_each_step) return neighbour_sums_with_correction<true, false>(p, grid, ctx, settings, correction);
  if (settings.cs > 0.0) return neighbour_sums_with_correction<false, true>(p, grid, ctx, settings, correction);
  return false;
}

void apply_surface_viscosity(Particles& p, const ViscositySettings& settings) {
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

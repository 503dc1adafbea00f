#pragma once
// The settings of the viscosity stages both schemes run before their forces (after the wall
// extrapolation, whose ghost velocities the SPS gradient reads): the kernel sum and SPS velocity
// gradient in one neighbour loop, then surface viscosity, giving ν_E on every fluid particle.
#include "kernel_correction.h"
#include "sph_context.h"
#include "sps_turbulence.h"

namespace overtop::solver {

struct ViscositySettings {
  Real nu_water;
  Real cs;    // 0 when turbulence is off
  Real van_driest_a;  // 0 without wall damping of ν_T
  Real nu_s;  // 0 when surface viscosity is off
  SurfaceViscositySpec surface;
  // Whether a step reads the free-surface fields (surface viscosity, ISPH's p = 0). When none
  // does, the kernel sum is left to update_output_fields: it cost 13 % of a dam-break step.
  bool surface_each_step;
  // The neighbour sums in SIMD where the grid has lists (neighbour_sums.h); false: the scalar
  // loop, the reference the tests compare it with.
  bool simd = true;
};

ViscositySettings make_viscosity_settings(const CaseSpec& spec);
inline SpsModel sps_model(const ViscositySettings& s) { return SpsModel{s.cs, s.van_driest_a, s.nu_water}; }

// The kernel sum (when a step reads the free surface) and ν_T (with SPS), in one neighbour loop
// when both are on. Reads the walls' extrapolated velocities: extrapolate_wall_state comes first.
// With a correction target, that loop also gives the kernel correction L (WCSPH) and returns
// true; false when neither sum runs, and then the caller computes L in a loop of its own.
bool compute_kernel_sum_and_sps(Particles& p, const NeighborGrid& grid, const SphContext& ctx,
                                const ViscositySettings& settings, const CorrectionTarget& correction = {});

// ν_E = ν_w + ν_T + w ν_S on every fluid particle, from the fields above (surface_viscosity.h).
void apply_surface_viscosity(Particles& p, const ViscositySettings& settings);

// The fields only outputs read, for the state as it is now, when the steps skipped them: the
// kernel sum, surface weight and neighbour count without a per-step surface, the vorticity
// without SPS. The neighbour lists of the last step are still complete (they carry a margin).
void update_output_fields(Particles& p, const NeighborGrid& grid, const SphContext& ctx,
                          const ViscositySettings& settings);
inline bool has_output_only_fields(const ViscositySettings& s) { return !s.surface_each_step || s.cs <= 0.0; }

}  // namespace overtop::solver

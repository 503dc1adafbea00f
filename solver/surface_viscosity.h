#pragma once
// Akbari (2017), after Xu (2010): extra viscosity on free-surface particles, which damps the
// noise that their truncated kernel support causes. ν_E,i = ν_w + ν_T,i + w_i ν_S, with w_i the
// surface weight; interior particles get nothing extra. It enters the same pairwise viscous term
// as ν_w and ν_T between fluid particles, so momentum stays conserved; a pair with a wall uses
// ν_w + ν_T only (pair_viscosities in viscous_term.h): the noise is disorder among fluid
// particles, and w·ν_S against a no-slip wall would be friction on every tongue and sheet.
#include "kernels.h"
#include "particles.h"
#include "spec.h"

namespace overtop::solver {

// Sets surface_weight and nu_effective (with w_i ν_S) of every fluid particle from kernel_sum,
// position_divergence and nu_turbulent. `nu_s` = 0 turns the extra term off but still flags the
// surface (the weight is an output field either way).
void apply_surface_viscosity(Particles& p, const SurfaceViscositySpec& spec, Real nu_s, Real nu_w);

// The spec with ramp_full and ramp_none in kernel sums: as given, or, with ramp_relative, from
// the lattice fractions: λ = λ_top + f (λ_bulk − λ_top). At f_none = 0.72 the second row (λ =
// 1.006 at h = 1.3 dr0, 0.929 at 2 dr0, fraction 0.98 and 0.77) gets no weight at either, and
// the top row 0.78 at both (the absolute [0.75, 0.95] gives it 1 and the second row 0.10 at 2 dr0).
SurfaceViscositySpec resolve_surface_ramp(const SurfaceViscositySpec& spec, const Kernel& kernel, Real dr0);

}  // namespace overtop::solver

#pragma once
// The per-particle stages both schemes run before their forces: wall extrapolation, free-surface
// detection, SPS eddy viscosity and surface viscosity, giving ν_E on every fluid particle.
#include "sph_context.h"

namespace overtop::solver {

struct ViscositySettings {
  Real nu_water;
  Real cs;    // 0 when turbulence is off
  Real nu_s;  // 0 when surface viscosity is off
  SurfaceViscositySpec surface;
};

ViscositySettings make_viscosity_settings(const CaseSpec& spec);

void update_viscosity_fields(Particles& p, const NeighborGrid& grid, const SphContext& ctx,
                             const ViscositySettings& settings);

}  // namespace overtop::solver

#include "spec.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace overtop::solver {

Real resolved_surface_viscosity(const CaseSpec& spec) {
  const SurfaceViscositySpec& sv = spec.surface_viscosity;
  if (!sv.enabled) return 0.0;
  if (sv.nu) return *sv.nu;
  if (sv.coefficient) return *sv.coefficient * spec.dr0 * std::sqrt(spec.gravity.norm() * sv.reference_depth);
  return 0.0;
}

Real fluid_height(const CaseSpec& spec) {
  Real lo = std::numeric_limits<Real>::max();
  Real hi = std::numeric_limits<Real>::lowest();
  for (const FluidSpec& f : spec.fluid) {
    if (f.box) {
      lo = std::min(lo, f.box->min[1]);
      hi = std::max(hi, f.box->max[1]);
    }
    for (const Vec2& p : f.polygon) {
      lo = std::min(lo, p[1]);
      hi = std::max(hi, p[1]);
    }
  }
  return hi > lo ? hi - lo : 0.0;
}

Real resolved_sound_speed(const CaseSpec& spec) {
  if (spec.solver.c0 > 0.0) return spec.solver.c0;
  return 10.0 * std::sqrt(2.0 * spec.gravity.norm() * std::max(fluid_height(spec), spec.dr0));
}

}  // namespace overtop::solver

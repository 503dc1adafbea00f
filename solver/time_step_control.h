#pragma once
// Adaptive dt: acoustic CFL, force and viscous conditions, capped by dt_max.
#include <algorithm>
#include <cmath>
#include <limits>

#include "types.h"

namespace overtop::solver {

struct FlowExtremes {
  Real max_speed = 0.0;         // m/s, fluid
  Real max_acceleration = 0.0;  // m/s², fluid
  Real max_viscosity = 0.0;     // m²/s, ν_E
};

// dt = min(cfl·h/(c + u_max), cfl·sqrt(h/a_max), 0.125 h²/ν_max, dt_max). `c` is the sound
// speed for WCSPH and 0 for ISPH (whose U_max must then include the paddle speed).
inline Real stable_time_step(const FlowExtremes& f, Real h, Real c, Real cfl, Real dt_max) {
  Real dt = dt_max;
  const Real speed = c + f.max_speed;
  if (speed > 0.0) dt = std::min(dt, cfl * h / speed);
  if (f.max_acceleration > 0.0) dt = std::min(dt, cfl * std::sqrt(h / f.max_acceleration));
  if (f.max_viscosity > 0.0) dt = std::min(dt, 0.125 * h * h / f.max_viscosity);
  return dt;
}

}  // namespace overtop::solver

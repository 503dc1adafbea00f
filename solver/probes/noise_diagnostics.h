#pragma once
// Free-surface noise (what surface viscosity is for). At a surface particle the neighbourhood is
// one-sided, so a plain Shepard average is biased even without noise: deviations are taken from
// a first-order (linear) least-squares fit of the neighbours, which a uniform gradient or shear
// reproduces exactly, so a smooth flow reads zero.
#include "solver/sph_context.h"
#include "solver/state.h"

namespace overtop::solver {

struct NoiseMetrics {
  Real surface_velocity_rms = 0.0;  // m/s, RMS of |u_i − u_fit(x_i)| over surface particles
  Real surface_pressure_rms = 0.0;  // -, RMS of (p_i − p_fit(x_i)) / (ρ0 g d)
  std::size_t surface_particles = 0;
  std::size_t detached = 0;         // fluid particles with fewer than 5 neighbours
  Real surface_level_rms = 0.0;     // m, RMS of the top of each dr0 column about its mean
};

struct NoiseSettings {
  Real surface_weight_min = 0.5;  // a particle with w_i ≥ this counts as a surface particle
  Real reference_depth = 0.0;     // d in ρ0 g d; 0: the pressure metric is left at 0
  bool pressure_on_first_interior_layer = false;  // ISPH: surface rows carry p = 0 by construction
};

NoiseMetrics measure_noise(const State& state, const SphContext& ctx, const NoiseSettings& settings);

}  // namespace overtop::solver

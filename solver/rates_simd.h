#pragma once
// The WCSPH rates pass (continuity, δ-SPH, pressure and viscous or artificial forces) in SIMD,
// lanes over each particle's candidates: the cell sort keeps a cell row's particles contiguous, so
// a particle's candidates are three index ranges, loaded as vectors instead of gathered from its
// neighbour list (gathering the ≈ 14 fields of each listed neighbour cost as much as the scalar
// loop: docs/performance.md). The pair terms are the scalar loop's, rearranged to one division a
// pair and fused multiply-adds; the sum over a particle's neighbours is made lane by lane and the
// lanes added at the end, so the rates differ from the scalar loop's in the last bits. Every particle is summed by one thread in a fixed order: the
// same bits on any thread count, and on any machine with the same vector width. Highway picks the
// widest instruction set the machine has at run time (AVX-512 on this project's machines, 8
// candidates at a time); baseline x86-64 still runs.
#include <cstdint>

#include "neighbor_grid.h"
#include "particles.h"
#include "types.h"

namespace overtop::solver {

/// What the pass reads and writes, as flat arrays (Vec2 and the 2×2 L as their Eigen storage:
/// x, y; column-major l00, l10, l01, l11).
struct RatesInput {
  const double* position = nullptr;
  const double* velocity = nullptr;
  const double* prescribed_velocity = nullptr;  // walls: their own motion (continuity)
  const double* wall_velocity = nullptr;        // walls: the no-slip ghost velocity (viscosity)
  const double* mass = nullptr;
  const double* density = nullptr;
  const double* p_over_rho2 = nullptr;
  const double* volume = nullptr;     // m/ρ
  const double* rho_hydro = nullptr;  // δ-SPH: hydrostatic density (fluid)
  const double* nu_effective = nullptr;
  const double* nu_turbulent = nullptr;
  const double* correction = nullptr;  // kernel correction L, when corrected
  const ParticleKind* kind = nullptr;
  const NeighborGrid* grid = nullptr;  // the cells the particles were sorted by
  Index count = 0;                     // particles
  double* acceleration = nullptr;  // out, x, y per particle
  double* density_rate = nullptr;  // out

  double gravity_x = 0.0, gravity_y = 0.0;
  double support2 = 0.0, eta2 = 0.0;
  double inv_h = 0.0, norm_over_h2 = 0.0;  // the kernel's
  double h = 0.0, c0 = 0.0, alpha = 0.0;   // artificial viscosity
  double delta_h_c0 = 0.0;                 // δ h c0
  double nu_water = 0.0;
  bool wendland = true;  // else the cubic spline
  bool artificial = false, diffusion = false, corrected = false;
};

/// The rates of particles [first, last): fluid particles from their candidates, walls zero.
void compute_rates_simd(const RatesInput& in, Index first, Index last);

/// The instruction set the pass runs with on this machine ("AVX3_ZEN4", "AVX2", …).
const char* rates_simd_target();

}  // namespace overtop::solver

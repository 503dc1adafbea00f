#pragma once
// The Adami wall extrapolation's sums over fluid neighbours (wall_boundary.h) in SIMD, lanes over
// each wall particle's contiguous candidates as the rates pass (rates_simd.h): the same pair
// terms summed lane by lane, so the sums differ from the scalar loop's in the last bits. Valid
// while the grid covers the particles (NeighborGrid::covers).
#include "neighbor_grid.h"
#include "particles.h"
#include "types.h"

namespace overtop::solver {

struct WallSumsInput {
  const double* position = nullptr;
  const double* velocity = nullptr;
  const double* pressure = nullptr;
  const double* density = nullptr;
  const ParticleKind* kind = nullptr;
  const NeighborGrid* grid = nullptr;  // the cells the particles were sorted by
  Index count = 0;
  double support2 = 0.0, inv_h = 0.0, norm = 0.0;  // the kernel's
  bool wendland = true;                            // else the cubic spline
};

/// One wall particle's sums over its fluid neighbours: Σ W, Σ p W, Σ u W, Σ ρ r_ij W.
struct WallSums {
  double w = 0.0, p = 0.0, ux = 0.0, uy = 0.0, rho_rx = 0.0, rho_ry = 0.0;
};

/// The sums of wall particles [first, last) into out[i − first]; fluid entries are left as they are.
void compute_wall_sums_simd(const WallSumsInput& in, Index first, Index last, WallSums* out);

}  // namespace overtop::solver

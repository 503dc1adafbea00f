#pragma once
// The neighbour sums before the forces (neighbour_sums.h: kernel sum, SPS velocity gradient and
// wall distance, kernel correction's M_i) in SIMD, lanes over each particle's contiguous
// candidates as the rates pass (rates_simd.h): the same pair terms, summed lane by lane and the
// lanes added at the end, so the sums differ from the scalar loop's in the last bits. Valid while
// the grid covers the particles (NeighborGrid::covers).
#include "neighbor_grid.h"
#include "particles.h"
#include "types.h"

namespace overtop::solver {

struct NeighbourSumsInput {
  const double* position = nullptr;
  const double* velocity = nullptr;
  const double* wall_velocity = nullptr;  // walls: the no-slip ghost velocity (the SPS gradient)
  const double* volume = nullptr;  // m/ρ
  const ParticleKind* kind = nullptr;
  const NeighborGrid* grid = nullptr;  // the cells the particles were sorted by
  Index count = 0;
  double support2 = 0.0, inv_h = 0.0;
  double norm = 0.0, norm_over_h2 = 0.0;  // the kernel's
  double dr0 = 0.0;
  bool wendland = true;  // else the cubic spline
  bool kernel_sum = false, sps = false, wall_distance = false, correction = false;
};

/// One fluid particle's pair sums (without its own V_i W(0)); zero for the sums not asked for.
struct NeighbourSums {
  double lambda = 0.0, divergence = 0.0;
  Index count = 0;
  double grad[4] = {0.0, 0.0, 0.0, 0.0};  // ∂u_a/∂x_b, column-major: (0,0), (1,0), (0,1), (1,1)
  double wall_distance = 0.0;             // ∞ without a wall in the support
  double mxx = 0.0, mxy = 0.0, myy = 0.0;
};

/// The sums of fluid particles [first, last) into out[i − first]; walls' entries are left as
/// they are.
void compute_neighbour_sums_simd(const NeighbourSumsInput& in, Index first, Index last, NeighbourSums* out);

}  // namespace overtop::solver

#pragma once
// Kernel sums λ = Σ_j V_j W_ij of a particle on the initial square lattice (spacing dr0, V_j =
// dr0²), worked out for the case's own kernel and h/dr0: in the bulk and on the top row of a flat
// free surface. What the surface-viscosity ramp is measured against (surface_viscosity.h), so that
// its weights on the surface rows do not move with the kernel or h/dr0.
#include "kernels.h"

namespace overtop::solver {

struct LatticeKernelSums {
  Real bulk;     // full support: ≈ 1.01 for Wendland C2 at h = 1.3 dr0, 1.001 at 2 dr0
  Real top_row;  // half-plane below the particle's row: 0.794 at 1.3 dr0, 0.687 at 2 dr0
};

/// Sums over the lattice points within the support (own point included), on one core, once a run.
LatticeKernelSums lattice_kernel_sums(const Kernel& kernel, Real dr0);

}  // namespace overtop::solver

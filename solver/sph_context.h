#pragma once
// Constants of one run that every SPH stage reads: kernel, equation of state, gravity, spacing.
#include "equation_of_state.h"
#include "kernels.h"
#include "neighbor_grid.h"
#include "particles.h"
#include "spec.h"

namespace overtop::solver {

struct SphContext {
  Kernel kernel;
  EquationOfState eos;
  Vec2 gravity;
  Real dr0;
  Real eta2;  // (0.1 h)², keeps pairwise terms finite at r → 0
  Real support2;
};

inline SphContext make_context(const CaseSpec& spec) {
  const Real h = spec.solver.h_over_dr0 * spec.dr0;
  const Kernel kernel(spec.solver.kernel, h);
  return SphContext{kernel, EquationOfState(spec.solver.rho0, resolved_sound_speed(spec)),
                    spec.gravity, spec.dr0, 0.01 * h * h, kernel.support() * kernel.support()};
}

// Chunk of the neighbour passes' `schedule(dynamic, kNeighbourChunk)`. Their work per particle
// varies: a fluid pass skips the walls, which the cell sort puts together (the bed under the
// first rows), and surface particles have fewer neighbours, so a static split left one thread
// idle while the other finished. Each particle's sums are still made by one thread in neighbour
// order, so any schedule gives the same bits.
inline constexpr int kNeighbourChunk = 128;

// Calls f(j, r_ij, |r_ij|) for each particle j ≠ i inside the kernel support of i: from the
// grid's lists when this step built them, else from its cells. Both give the same j in the same
// order (cells row by row, particles in index order), so the schemes' sums do not depend on it.
template <class F>
inline void for_each_neighbour(const Particles& p, const NeighborGrid& grid, const SphContext& ctx,
                               Index i, F&& f) {
  const Vec2 xi = p.position[static_cast<std::size_t>(i)];
  // Inlined: a call per candidate cost as much as the pair terms.
  auto visit = [&](Index j) __attribute__((always_inline)) {
    const Vec2 rij = xi - p.position[static_cast<std::size_t>(j)];
    const Real r2 = rij.squaredNorm();
    if (r2 >= ctx.support2 || j == i) return;
    f(j, rij, std::sqrt(r2));
  };
  if (grid.has_lists())
    grid.for_each_listed(i, visit);
  else
    grid.for_each_candidate(xi, visit);
}

}  // namespace overtop::solver

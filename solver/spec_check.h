#pragma once
// Checks a CaseSpec before anything is built from it: value ranges, geometry (fluid inside the
// domain and clear of the walls, every block holding particles and none overlapping another, no
// wall laid over another, probes inside the domain), the sound speed against the
// expected flow speed, the surface-viscosity options, and whether the particle count fits.
// Problems name the preset key by JSON pointer, so app/ can report them against the file; this
// file knows nothing of JSON.
#include <string>
#include <vector>

#include "spec.h"

namespace overtop::solver {

struct SpecProblem {
  std::string path;      // JSON pointer of the preset key, e.g. "/fluid/0/box"
  std::string expected;  // "a box inside the domain [0, 0] to [1, 1] (m)"
  std::string found;     // "[0, 0] to [2, 0.5]"
};

/// Largest case accepted; at about kBytesPerParticle each, 5e6 particles take ~2 GB.
inline constexpr double kMaxParticles = 5.0e6;
/// Rough memory per particle (SoA fields, neighbour grid, scheme scratch, snapshot copies).
inline constexpr double kBytesPerParticle = 400.0;

/// Largest sound speed accepted (m/s); 0 is automatic.
inline constexpr double kMaxSoundSpeed = 1.0e5;
/// Densities accepted for rho0 (kg/m^3): anything outside is a typo, not a liquid.
inline constexpr double kMinDensity = 1.0, kMaxDensity = 1.0e5;
/// Largest |coordinate| of the domain accepted (m): 1000 km holds any flume or coast.
inline constexpr double kMaxCoordinate = 1.0e6;
/// Most time steps a run may be made to take by its own caps: duration / dt_max, and the
/// viscous condition duration / (0.125 h² / ν). 1e8 steps is weeks of wall time for any case
/// worth simulating (the longest validation run here takes 1e6); more makes no visible progress.
inline constexpr double kMaxSteps = 1.0e8;
/// Most BiCGSTAB iterations per ISPH step (solver.ppe.max_iterations): converged solves take
/// tens to hundreds; more only lengthens a step that will not converge.
inline constexpr int kMaxPoissonIterations = 1000000;
/// Wall seconds one BiCGSTAB iteration costs per particle, measured on the dam break at 400
/// particles (≈ 6 µs per iteration), for the estimate in the message.
inline constexpr double kPoissonSecondsPerParticleIteration = 1.5e-8;
/// Largest |gravity| accepted (m/s^2): a hundred Earths covers any centrifuge.
inline constexpr double kMaxGravity = 1.0e3;

/// Most lattice points the fill may test in one fluid polygon's bounding box.
inline constexpr double kMaxFillTests = 20.0 * kMaxParticles;

/// Particles the case will hold: fluid area / dr0² plus wall length × layers / dr0
/// (layers 0 counts as ceil(2·h/dr0), enough to fill the support). 0 when dr0 <= 0.
double estimated_particle_count(const CaseSpec& spec);

/// Every problem found; empty when the spec can be run.
///
/// The fluid-wall test assumes blocks are filled cell-centred: lattice points at
/// (i + 1/2)·dr0 from a box's lower-left corner (for a polygon, from its bounding box's),
/// so fluid may touch a wall but no lattice point may lie closer than dr0/2 to it.
std::vector<SpecProblem> check(const CaseSpec& spec);

/// What would not stop a run but makes it differ from the preset's drawing, for a spec that
/// passed check(): a fluid block whose height (or a box's width) is not a whole number of dr0
/// is filled short by the remainder, which shifts the still water level a refinement meant
/// to keep. Each says which spacings near dr0 would fill the block exactly.
std::vector<SpecProblem> fill_warnings(const CaseSpec& spec);

}  // namespace overtop::solver

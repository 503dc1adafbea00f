#pragma once
// The pressure Poisson equation of projection ISPH (Shao & Lo 2003; Lind et al. 2012),
// ∇·(∇p/ρ) = s, over every particle: fluid rows carry the pairwise SPH Laplacian, free-surface
// rows p = 0, wall rows the Adami extrapolation. The step assembles it after the predictor has
// moved the particles to r*, then solves it with BiCGSTAB.
#include <Eigen/Sparse>
#include <atomic>
#include <vector>

#include "sph_context.h"

namespace overtop::solver {

// Row-major, because rows are what the assembly writes and what BiCGSTAB's products read.
using PoissonMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

struct PoissonSystem {
  PoissonMatrix matrix;  // one row and one column per particle, in particle order
  Eigen::VectorXd rhs;
};

// Right-hand side s_i of ∇·(∇p/ρ) = s (1/s²) at every fluid particle, from the predicted velocity
// u* in p.velocity and the positions r* in p.position; 0 at walls.
//  divergence free:   s = ∇·u*/dt, ∇·u*_i = (1/ρ_i) Σ_j m_j (u*_j − u*_i)·∇_iW_ij
//  density invariant: s = (ρ0 − ρ*)/(ρ0 dt²), ρ*/ρ0 = λ*_i / lambda_ref (Shao & Lo 2003, eq. 21)
//  mixed:             (1 − mix)·divergence free + mix·density invariant
// A wall's u* is its own velocity plus dt (g − a_w): the same gravity the predictor gave the fluid,
// less the part the wall's extrapolated pressure (the (g − a_w) term of its row) takes back, so a
// tank at rest has no source at the bed and the wall rows alone carry the hydrostatic load.
// `lambda_ref` is the kernel sum of a full lattice (≈ 1.01 for Wendland C2, h = 1.3 dr0).
void compute_poisson_source(const Particles& p, const NeighborGrid& grid, const SphContext& ctx,
                            const PpeSpec& spec, Real dt, Real lambda_ref, std::vector<Real>& source);

// Where the free-surface condition p = 0 is imposed.
struct FreeSurfaceCondition {
  // false: p = 0 at the surface particle itself. true: p = 0 a distance `distance` outside it,
  // by linear extrapolation along the normal (ghost-fluid style), which puts the surface where
  // the particle volumes end — dr0/2 above the top row — instead of dr0/2 too low.
  bool extrapolated = true;
  Real distance = 0.0;  // m
};

// What the wall rows need beyond the particles.
struct WallCondition {
  std::vector<Vec2> normal;  // per particle index: unit wall normal into the fluid (walls only)
  Real dt = 0.0;             // s, this step's, for the kinematic part
};

// p.acceleration of fluid particles holds the last step's pressure acceleration −∇p/ρ (m/s²), set by
// the ISPH correction step (−g in a hydrostatic start), for the wall rows.
// Fills the system row by row in particle order (rows in parallel, each written only by its own
// thread into its own slice, so the matrix does not depend on the thread count):
//  fluid on the free surface: p_i = 0, or p_i + d n·∇p_i = 0 when extrapolated (see .cpp);
//  other fluid:              Σ_j a_ij (p_i − p_j − ρ_i g·r_ij) = −s_i, a_ij = −m_j 8/(ρ_i+ρ_j)² (r_ij·∇_iW_ij)/(r²+η²),
//                            the viscous term's Lo & Shao form with p for u (units 1/s², a_ij > 0),
//                            less its hydrostatic part (as Fourtakas et al. 2019 do for density
//                            diffusion), which goes to the right-hand side, so the matrix keeps its
//                            form and ρ g (η − y) is an exact solution. Σ_j a_ij r_ij vanishes
//                            inside a full lattice, but one row below the surface the cut kernel
//                            makes it ≈ 2 ∇C/ρ: without the correction the hydrostatic field was no
//                            solution (+10 Pa there), still water kept a steady divergence
//                            dt·Σ a_ij (p_i − p_j) ≈ 0.065 1/s at that row (measured, dr0 = 0.01 m),
//                            its surface rows rose ~1.3 mm/s and the tank went unstable in ~1.5 s.
//                            The last step's ∇p_i in place of ρ_i g (a corrected Laplacian) did as
//                            well there, but fed its own noise back and threw fluid out of the
//                            solitary_slope run at t = 1.1 s (dr0 = 0.025 m), which with ρ_i g
//                            runs its first 2 s (the length tried);
//                            free-surface neighbours at p = 0 enter as known values;
//  wall with fluid around:   p_w − Σ_f (W_wf/ΣW) p_f = Σ_f (W_wf/ΣW) ρ_f (a_f·r_wf + k_f r_wf·n), the
//                            Adami et al. (2012, eq. 27) extrapolation normalised by ΣW — not
//                            symmetric with the fluid rows. a_f, the ∇p/ρ it assumes, is the wall's
//                            (g − a_w) along the normal n (the fluid must follow the wall) but the
//                            fluid's own ∇p/ρ of the last step (−p.acceleration) along the wall:
//                            with (g − a_w) along the wall too, walls beside a falling column (dam
//                            break, t = 3 ms) get p < 0 next to the p = 0 corner particle and suck it
//                            through the side wall. k_f = min(0, (u*_f − dt g − u_w)·n)/dt for
//                            free-surface fluid only, the projection's kinematic Neumann part
//                            ρ (u − u_w)·n/dt: a surface particle has no Poisson row whose pressure
//                            could stop it, so without it a thin surge runs through the bed
//                            (interior fluid has its approach in the source already);
//  wall without fluid:       p_w = 0.
void assemble_pressure_poisson(const Particles& p, const NeighborGrid& grid, const SphContext& ctx,
                               const std::vector<char>& free_surface, const FreeSurfaceCondition& condition,
                               const WallCondition& walls, const std::vector<Real>& source,
                               PoissonSystem& system);

struct PoissonSolveReport {
  bool converged = false;
  int iterations = 0;
  Real residual = 0.0;  // |A p − b| / |b|, as BiCGSTAB measures it
  Real seconds = 0.0;   // wall-clock time of preconditioner set-up and iterations
};

// BiCGSTAB (not CG: the wall rows make the matrix non-symmetric, and CG reads one triangle) with
// an IncompleteLUT or Jacobi preconditioner, tolerance and iteration cap from the preset.
class PressurePoissonSolver {
 public:
  explicit PressurePoissonSolver(const PpeSpec& spec) : spec_(spec) {}
  // `pressure` holds the warm start on entry and the solution on return.
  PoissonSolveReport solve(const PoissonSystem& system, Eigen::VectorXd& pressure) const;
  /// A flag (Ctrl-C, owned by the caller) that ends a solve within one iteration: a huge
  /// max_iterations with an unreachable tolerance must not make a step that no signal stops.
  /// The solve then reports not converged, and cancelled() says why.
  void set_cancel(const std::atomic<bool>* cancel) { cancel_ = cancel; }
  bool cancelled() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }

 private:
  PpeSpec spec_;
  const std::atomic<bool>* cancel_ = nullptr;
};

// Kernel sum of a particle inside an infinite dr0 lattice: what λ reads where the fluid is at rest.
Real lattice_kernel_sum(const Kernel& kernel, Real dr0);

}  // namespace overtop::solver

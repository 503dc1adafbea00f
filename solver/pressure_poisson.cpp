#include "pressure_poisson.h"

#include <limits>

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <algorithm>
#include <chrono>
#include <cmath>

namespace overtop::solver {

namespace {
// Measured on still water (dr0 = 0.01, 2268 unknowns): Eigen's default ILUT (fill 10) solves in one
// iteration but costs ~50 ms to build; drop 1e-3/fill 2 ~35 ms; drop 1e-2/fill 1 ~20 ms and
// 4–9 iterations. Jacobi needs 10–35 iterations and 2–5 ms in all, so it is the default.
constexpr double kIlutDropTolerance = 1e-2;
constexpr int kIlutFillFactor = 1;
}  // namespace

Real lattice_kernel_sum(const Kernel& kernel, Real dr0) {
  const int reach = static_cast<int>(std::ceil(kernel.support() / dr0)) + 1;
  Real sum = 0.0;
  for (int ix = -reach; ix <= reach; ++ix)
    for (int iy = -reach; iy <= reach; ++iy) sum += kernel.value(dr0 * std::hypot(ix, iy)) * dr0 * dr0;
  return sum;
}

void compute_poisson_source(const Particles& p, const NeighborGrid& grid, const SphContext& ctx,
                            const PpeSpec& spec, Real dt, Real lambda_ref, std::vector<Real>& source) {
  const Index n = static_cast<Index>(p.size());
  source.assign(p.size(), 0.0);
  const Real mix = spec.source == PpeSource::DivergenceFree     ? 0.0
                   : spec.source == PpeSource::DensityInvariant ? 1.0
                                                                : spec.mix;
  const Real w0 = ctx.kernel.value(0.0);
#pragma omp parallel for schedule(dynamic, kNeighbourChunk)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(p.kind[ui])) continue;
    const Vec2 ui_star = p.velocity[ui];
    Real div = 0.0;                                // ρ_i ∇·u*_i, kg/(m³ s)
    Real lambda = w0 * p.mass[ui] / p.density[ui];  // λ*_i at r*
    for_each_neighbour(p, grid, ctx, i, [&](Index j, const Vec2& rij, Real r) {
      const auto uj = static_cast<std::size_t>(j);
      const Vec2 uj_star = is_fluid(p.kind[uj])
                               ? p.velocity[uj]
                               : Vec2(p.prescribed_velocity[uj] + dt * (ctx.gravity - p.prescribed_acceleration[uj]));
      div += p.mass[uj] * (uj_star - ui_star).dot(rij * ctx.kernel.gradient_factor(r));
      lambda += p.mass[uj] / p.density[uj] * ctx.kernel.value(r);
    });
    const Real divergence_free = div / (p.density[ui] * dt);
    const Real density_invariant = (1.0 - lambda / lambda_ref) / (dt * dt);
    source[ui] = (1.0 - mix) * divergence_free + mix * density_invariant;
  }
}

namespace {

// Writes a row's entries in ascending column order: neighbours come in ascending index order
// (cells are contiguous and row-major), and the diagonal is put in its place. Its value may be
// patched at the end (emit(−1, value)) once the row's sum is known.
template <class Emit>
struct RowWriter {
  Index row;
  Emit& emit;
  bool diagonal_done = false;
  void off_diagonal(Index j, Real v) {
    if (!diagonal_done && j > row) diagonal();
    emit(j, v);
  }
  void diagonal() {
    emit(row, 0.0);
    diagonal_done = true;
  }
  void finish(Real diagonal_value) {
    if (!diagonal_done) diagonal();
    emit(-1, diagonal_value);
  }
};

struct RowContext {
  const Particles& p;
  const NeighborGrid& grid;
  const SphContext& ctx;
  const std::vector<char>& surface;
  const std::vector<Real>& source;
  const FreeSurfaceCondition& condition;
  const WallCondition& walls;
  // Free-surface pressures are unknowns when extrapolated, known zeros otherwise.
  bool known_zero(std::size_t j) const {
    return !condition.extrapolated && is_fluid(p.kind[j]) && surface[j];
  }
};

// p_i + d n·∇p_i = 0: p = 0 at distance d outside particle i along the outward normal n, with
// ∇p_i = M⁻ᵀ Σ_j V_j (p_j − p_i) ∇_iW_ij, M = Σ_j V_j (r_j − r_i) ⊗ ∇_iW_ij, the corrected gradient
// (Bonet & Lok 1999) that is exact for a linear field even on the cut kernel of the surface.
// Falls back to p_i = 0 where M is near singular (a splash with few neighbours).
template <class Emit>
Real surface_row(const RowContext& c, Index i, Emit& emit) {
  const Particles& p = c.p;
  RowWriter<Emit> row{i, emit};
  Eigen::Matrix2d moment = Eigen::Matrix2d::Zero();
  Vec2 grad_c = Vec2::Zero();
  if (c.condition.extrapolated) {
    for_each_neighbour(p, c.grid, c.ctx, i, [&](Index j, const Vec2& rij, Real r) {
      const auto uj = static_cast<std::size_t>(j);
      const Vec2 grad_w = c.ctx.kernel.gradient_factor(r) * rij;
      const Real vj = p.mass[uj] / p.density[uj];
      moment -= vj * rij * grad_w.transpose();
      grad_c += vj * grad_w;
    });
  }
  const Real det = moment.determinant();
  if (!c.condition.extrapolated || std::abs(det) < 0.1 || grad_c.squaredNorm() == 0.0) {
    row.finish(1.0);
    return 0.0;
  }
  const Vec2 normal = -grad_c.normalized();  // out of the fluid
  const Vec2 q = c.condition.distance * moment.inverse() * normal;
  Real sum = 0.0;
  for_each_neighbour(p, c.grid, c.ctx, i, [&](Index j, const Vec2& rij, Real r) {
    const auto uj = static_cast<std::size_t>(j);
    const Real cj = p.mass[uj] / p.density[uj] * q.dot(c.ctx.kernel.gradient_factor(r) * rij);
    sum += cj;
    row.off_diagonal(j, cj);
  });
  row.finish(1.0 - sum);
  return 0.0;
}

// Σ_j a_ij (p_i − p_j) = −s_i.
template <class Emit>
Real fluid_row(const RowContext& c, Index i, Emit& emit) {
  const auto ui = static_cast<std::size_t>(i);
  const Particles& p = c.p;
  RowWriter<Emit> row{i, emit};
  const Real rhoi = p.density[ui];
  Real diagonal = 0.0;
  Vec2 moment = Vec2::Zero();  // Σ_j a_ij r_ij, m²/kg: zero inside a full lattice
  for_each_neighbour(p, c.grid, c.ctx, i, [&](Index j, const Vec2& rij, Real r) {
    const auto uj = static_cast<std::size_t>(j);
    const Real rho_sum = rhoi + p.density[uj];
    const Real r2 = r * r;
    const Real a = -p.mass[uj] * 8.0 / (rho_sum * rho_sum) * (r2 * c.ctx.kernel.gradient_factor(r)) / (r2 + c.ctx.eta2);
    diagonal += a;
    moment += a * rij;
    if (!c.known_zero(uj)) row.off_diagonal(j, -a);
  });
  if (diagonal <= 0.0) {  // no neighbour at all (only below a very low Dirichlet threshold)
    row.finish(1.0);
    return 0.0;
  }
  row.finish(diagonal);
  // Σ_j a_ij (p_i − p_j − ρ_i g·r_ij) = −s_i: the hydrostatic part moved to the right-hand side.
  return -c.source[ui] + rhoi * c.ctx.gravity.dot(moment);
}

// p_w ΣW − Σ_f p_f W = Σ_f ρ_f W (a_f·r_wf + k_f (r_wf·n)), divided by ΣW (see the header).
template <class Emit>
Real wall_row(const RowContext& c, Index i, Emit& emit) {
  const auto ui = static_cast<std::size_t>(i);
  const Particles& p = c.p;
  RowWriter<Emit> row{i, emit};
  Real w_sum = 0.0;
  for_each_neighbour(p, c.grid, c.ctx, i, [&](Index j, const Vec2&, Real r) {
    if (is_fluid(p.kind[static_cast<std::size_t>(j)])) w_sum += c.ctx.kernel.value(r);
  });
  if (w_sum <= 0.0) {
    row.finish(1.0);
    return 0.0;
  }
  const Vec2 n = c.walls.normal[ui];
  const Real g_normal = (c.ctx.gravity - p.prescribed_acceleration[ui]).dot(n);  // m/s²
  const Vec2 uw = p.prescribed_velocity[ui];
  const Real dt = c.walls.dt;
  Real rhs = 0.0;
  for_each_neighbour(p, c.grid, c.ctx, i, [&](Index j, const Vec2& rij, Real r) {
    const auto uj = static_cast<std::size_t>(j);
    if (!is_fluid(p.kind[uj])) return;
    const Real wj = c.ctx.kernel.value(r) / w_sum;
    // ∇p/ρ between f and the wall: the wall's g − a_w along n, the fluid's own (last step's) along it.
    const Vec2 a_fluid = -p.acceleration[uj];
    const Vec2 a = g_normal * n + (a_fluid - a_fluid.dot(n) * n);
    Real kinematic = 0.0;  // m/s², only for approaching free-surface fluid
    if (c.surface[uj] && dt > 0.0) {
      // u* − dt g = u^n + dt (viscous): the fluid's velocity before gravity, which g_normal has.
      const Real approach = (p.velocity[uj] - dt * c.ctx.gravity - uw).dot(n);
      kinematic = std::min(0.0, approach) / dt;
    }
    rhs += wj * p.density[uj] * (a.dot(rij) + kinematic * rij.dot(n));
    if (!c.known_zero(uj)) row.off_diagonal(j, -wj);
  });
  row.finish(1.0);
  return rhs;
}

// Emits row i's entries (column, value) and returns its right-hand side. Used twice, once to
// count and once to fill, so both passes agree by construction.
template <class Emit>
Real poisson_row(const RowContext& c, Index i, Emit&& emit) {
  const auto ui = static_cast<std::size_t>(i);
  if (!is_fluid(c.p.kind[ui])) return wall_row(c, i, emit);
  if (c.surface[ui]) return surface_row(c, i, emit);
  return fluid_row(c, i, emit);
}

}  // namespace

void assemble_pressure_poisson(const Particles& p, const NeighborGrid& grid, const SphContext& ctx,
                               const std::vector<char>& free_surface, const FreeSurfaceCondition& condition,
                               const WallCondition& walls, const std::vector<Real>& source,
                               PoissonSystem& system) {
  const Index n = static_cast<Index>(p.size());
  const RowContext rows{p, grid, ctx, free_surface, source, condition, walls};
  PoissonMatrix& a = system.matrix;
  a.resize(n, n);
  system.rhs.resize(n);

  // Pass 1: entries per row. The (−1, value) record only patches the diagonal; it is not an entry.
  std::vector<int> count(p.size() + 1, 0);
#pragma omp parallel for schedule(dynamic, kNeighbourChunk)
  for (Index i = 0; i < n; ++i) {
    int c = 0;
    poisson_row(rows, i, [&c](Index col, Real) { c += col >= 0; });
    count[static_cast<std::size_t>(i) + 1] = c;
  }
  for (std::size_t i = 0; i < p.size(); ++i) count[i + 1] += count[i];

  a.resizeNonZeros(count.back());
  int* outer = a.outerIndexPtr();
  int* inner = a.innerIndexPtr();
  double* value = a.valuePtr();
  std::copy(count.begin(), count.end(), outer);

  // Pass 2: each row writes its own slice [outer[i], outer[i+1]).
#pragma omp parallel for schedule(dynamic, kNeighbourChunk)
  for (Index i = 0; i < n; ++i) {
    int k = outer[i];
    int diagonal_slot = -1;
    system.rhs[i] = poisson_row(rows, i, [&](Index col, Real v) {
      if (col < 0) {
        value[diagonal_slot] = v;
        return;
      }
      if (col == i) diagonal_slot = k;
      inner[k] = col;
      value[k] = v;
      ++k;
    });
  }
}

namespace {

// Eigen's BiCGSTAB has no hook between iterations, but it calls the preconditioner twice in
// each: this one passes through to `Inner` (so the iterates are bit for bit Eigen's own) until
// the cancel flag is up, then returns NaN, which ends Eigen's loop at its next residual test
// (NaN > tolerance is false) with info() = NoConvergence.
template <class Inner>
class CancellablePreconditioner {
 public:
  using StorageIndex = typename Inner::StorageIndex;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic };
  CancellablePreconditioner() = default;
  template <class Matrix>
  CancellablePreconditioner& analyzePattern(const Matrix& a) {
    inner_.analyzePattern(a);
    return *this;
  }
  template <class Matrix>
  CancellablePreconditioner& factorize(const Matrix& a) {
    inner_.factorize(a);
    return *this;
  }
  template <class Matrix>
  CancellablePreconditioner& compute(const Matrix& a) {
    inner_.compute(a);
    return *this;
  }
  template <class Rhs>
  Eigen::VectorXd solve(const Rhs& b) const {
    if (cancel_ && cancel_->load(std::memory_order_relaxed))
      return Eigen::VectorXd::Constant(b.rows(), std::numeric_limits<double>::quiet_NaN());
    return inner_.solve(b);
  }
  Eigen::ComputationInfo info() { return inner_.info(); }  // non-const, as Eigen's DiagonalPreconditioner's
  Inner& inner() { return inner_; }
  void set_cancel(const std::atomic<bool>* cancel) { cancel_ = cancel; }

 private:
  Inner inner_;
  const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace

PoissonSolveReport PressurePoissonSolver::solve(const PoissonSystem& system, Eigen::VectorXd& pressure) const {
  const auto start = std::chrono::steady_clock::now();
  PoissonSolveReport report;
  auto run = [&](auto& solver) {
    solver.preconditioner().set_cancel(cancel_);
    solver.setTolerance(spec_.tolerance);
    solver.setMaxIterations(spec_.max_iterations);
    solver.compute(system.matrix);
    if (solver.info() != Eigen::Success) return;  // the preconditioner could not be built
    pressure = solver.solveWithGuess(system.rhs, pressure);
    report.converged = solver.info() == Eigen::Success;
    report.iterations = static_cast<int>(solver.iterations());
    report.residual = solver.error();
  };
  if (spec_.preconditioner == PpePreconditioner::IncompleteLut) {
    Eigen::BiCGSTAB<PoissonMatrix, CancellablePreconditioner<Eigen::IncompleteLUT<double, int>>> solver;
    // Eigen's defaults (fill factor 10, drop tolerance ~1e-16) make a near-complete LU whose
    // set-up costs far more than the iterations it saves.
    solver.preconditioner().inner().setDroptol(kIlutDropTolerance);
    solver.preconditioner().inner().setFillfactor(kIlutFillFactor);
    run(solver);
  } else {
    Eigen::BiCGSTAB<PoissonMatrix, CancellablePreconditioner<Eigen::DiagonalPreconditioner<double>>> solver;
    run(solver);
  }
  if (!pressure.allFinite()) report.converged = false;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace overtop::solver

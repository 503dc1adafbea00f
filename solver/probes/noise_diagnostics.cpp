#include "noise_diagnostics.h"

#include <Eigen/Dense>
#include <cmath>
#include <map>

#include "solver/particle_sort.h"

namespace overtop::solver {

namespace {

// Weighted linear fit f(x) ≈ a0 + a·(x − x_i) over fluid neighbours j (not i itself, so that
// its own noise shows); returns a0, or nothing when the neighbourhood cannot fix a plane.
template <class Value>
bool linear_fit_at(const std::vector<Index>& nbrs, const std::vector<Real>& w,
                   const std::vector<Vec2>& dx, const Value& value, Real& a0) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < nbrs.size(); ++k) {
    const Eigen::Vector3d basis(1.0, dx[k][0], dx[k][1]);
    m += w[k] * basis * basis.transpose();
    b += w[k] * basis * value(nbrs[k]);
  }
  Eigen::FullPivLU<Eigen::Matrix3d> lu(m);
  lu.setThreshold(1e-10);
  if (lu.rank() < 3) return false;
  a0 = lu.solve(b)[0];
  return true;
}

}  // namespace

NoiseMetrics measure_noise(const State& state, const SphContext& ctx, const NoiseSettings& settings) {
  const Particles& p = state.particles;
  NoiseMetrics m;
  if (p.size() == 0) return m;

  // A private grid, read through its sort order: the state itself stays untouched (and no sorted
  // copy is made: a record is when a run's memory peaks).
  Vec2 lo = p.position[0], hi = p.position[0];
  for (const Vec2& x : p.position) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  NeighborGrid grid;
  const std::vector<Index> order = grid.build(p.position, lo, hi, ctx.kernel.support());

  const Real p_scale = ctx.eos.rho0() * ctx.gravity.norm() * settings.reference_depth;
  Real sum_u2 = 0.0, sum_p2 = 0.0;
  std::size_t n_u = 0, n_p = 0;
  std::vector<Index> nbrs;
  std::vector<Real> w;
  std::vector<Vec2> dx;
  std::map<long long, Real> column_top;

  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!is_fluid(p.kind[i])) continue;
    const Vec2 xi = p.position[i];
    nbrs.clear();
    w.clear();
    dx.clear();
    bool near_surface = false;
    std::size_t count = 0;
    grid.for_each_candidate(xi, [&](Index k) {
      const auto j = static_cast<std::size_t>(order[static_cast<std::size_t>(k)]);
      if (j == i) return;
      const Vec2 d = p.position[j] - xi;
      const Real r2 = d.squaredNorm();
      if (r2 >= ctx.support2) return;
      ++count;
      if (!is_fluid(p.kind[j])) return;
      nbrs.push_back(static_cast<Index>(j));
      w.push_back(ctx.kernel.value(std::sqrt(r2)));
      dx.push_back(d);
      near_surface |= p.surface_weight[j] >= settings.surface_weight_min;
    });
    if (count < 5) ++m.detached;

    const long long col = std::llround(std::floor(xi[0] / ctx.dr0));
    auto [it, fresh] = column_top.try_emplace(col, xi[1]);
    if (!fresh) it->second = std::max(it->second, xi[1]);

    const bool surface = p.surface_weight[i] >= settings.surface_weight_min;
    if (surface) {
      ++m.surface_particles;
      Real ux = 0.0, uy = 0.0;
      if (linear_fit_at(nbrs, w, dx, [&](Index j) { return p.velocity[static_cast<std::size_t>(j)][0]; }, ux) &&
          linear_fit_at(nbrs, w, dx, [&](Index j) { return p.velocity[static_cast<std::size_t>(j)][1]; }, uy)) {
        sum_u2 += (p.velocity[i] - Vec2(ux, uy)).squaredNorm();
        ++n_u;
      }
    }
    const bool pressure_row = settings.pressure_on_first_interior_layer ? (!surface && near_surface) : surface;
    if (pressure_row && p_scale > 0.0) {
      Real pf = 0.0;
      if (linear_fit_at(nbrs, w, dx, [&](Index j) { return p.pressure[static_cast<std::size_t>(j)]; }, pf)) {
        const Real dp = (p.pressure[i] - pf) / p_scale;
        sum_p2 += dp * dp;
        ++n_p;
      }
    }
  }
  m.surface_velocity_rms = n_u ? std::sqrt(sum_u2 / static_cast<Real>(n_u)) : 0.0;
  m.surface_pressure_rms = n_p ? std::sqrt(sum_p2 / static_cast<Real>(n_p)) : 0.0;
  if (!column_top.empty()) {
    Real mean = 0.0;
    for (const auto& [c, y] : column_top) mean += y;
    mean /= static_cast<Real>(column_top.size());
    Real var = 0.0;
    for (const auto& [c, y] : column_top) var += (y - mean) * (y - mean);
    m.surface_level_rms = std::sqrt(var / static_cast<Real>(column_top.size()));
  }
  return m;
}

}  // namespace overtop::solver

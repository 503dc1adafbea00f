#include "wcsph_scheme.h"

#include <algorithm>

#include "artificial_viscosity.h"
#include "density_diffusion.h"
#include "pressure_gradient.h"
#include "viscous_term.h"

namespace overtop::solver {

namespace {
// Measured with overtop_bench on one thread, when building the lists took two cell walks:
// with 2 or 3 neighbour loops a step (Verlet, artificial or laminar + SPS) walking the cells is
// 9-24 % faster; with 6 (symplectic + SPS) the lists are 7 % faster at h = 1.3 dr0 and 19 % on
// the h = 2 dr0 wave presets. With one-walk lists and two threads the two are even.
NeighbourLists neighbour_lists_for(const SolverSpec& solver, const ViscositySettings& viscosity) {
  const int evaluations = solver.integrator == IntegratorKind::Verlet ? 1 : 2;
  // Wall extrapolation and the rates; the kernel sum and SPS share one more.
  const int loops = 2 + ((viscosity.surface_each_step || viscosity.cs > 0.0) ? 1 : 0);
  return evaluations * loops >= 4 ? NeighbourLists::Build : NeighbourLists::None;
}
}  // namespace

WcsphScheme::WcsphScheme(const CaseSpec& spec, const State& initial)
    : solver_(spec.solver),
      ctx_(make_context(spec)),
      viscosity_(make_viscosity_settings(spec)),
      bounds_(grid_bounds(initial.particles, spec.domain.min, spec.domain.max, ctx_.kernel.support())),
      lists_(neighbour_lists_for(spec.solver, viscosity_)),
      surface_y_(spec.domain.min[1]) {
  const Particles& p = initial.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (is_fluid(p.kind[i])) surface_y_ = std::max(surface_y_, p.position[i][1] + 0.5 * spec.dr0);
}

FlowExtremes WcsphScheme::evaluate(Particles& p) {
  const Index n = static_cast<Index>(p.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (is_fluid(p.kind[ui])) p.pressure[ui] = ctx_.eos.pressure(p.density[ui]);
  }
  update_viscosity_fields(p, grid_, ctx_, viscosity_);
  compute_rates(p);

  // Serial reductions: the same answer whatever the thread count.
  FlowExtremes f;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!is_fluid(p.kind[i])) continue;
    f.max_speed = std::max(f.max_speed, p.velocity[i].norm());
    f.max_acceleration = std::max(f.max_acceleration, p.acceleration[i].norm());
    f.max_viscosity = std::max(f.max_viscosity, p.nu_effective[i]);
  }
  return f;
}

void WcsphScheme::compute_rates(Particles& p) {
  const Index n = static_cast<Index>(p.size());
  const Real h = ctx_.kernel.h();
  const Real c0 = ctx_.eos.c0();
  const bool diffusion = solver_.density_diffusion.enabled && solver_.density_diffusion.delta > 0.0;
  const Real delta_h_c0 = solver_.density_diffusion.delta * h * c0;
  const bool artificial = solver_.viscosity == ViscosityModel::Artificial;
  const Real g = ctx_.gravity.norm();
  const Real rho0 = ctx_.eos.rho0();

  // Per-particle factors of the pair terms, once per evaluation instead of once per pair.
  p_over_rho2_.resize(p.size());
  volume_.resize(p.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    p_over_rho2_[ui] = p.pressure[ui] / (p.density[ui] * p.density[ui]);
    volume_[ui] = p.mass[ui] / p.density[ui];
  }
  rho_hydro_.resize(p.size());
  if (diffusion) {
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      rho_hydro_[ui] = ctx_.eos.density(rho0 * g * (surface_y_ - p.position[ui][1]));
    }
  }

#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(p.kind[ui])) {
      p.acceleration[ui] = Vec2::Zero();
      p.density_rate[ui] = 0.0;
      continue;
    }
    const Vec2 vi = p.velocity[ui];
    const Real rhoi = p.density[ui];
    const Real pi_rho2 = p_over_rho2_[ui];
    const Real mui = rhoi * p.nu_effective[ui];
    const Real mui_wall = rhoi * (viscosity_.nu_water + p.nu_turbulent[ui]);
    Vec2 acc = ctx_.gravity;
    Real drho = 0.0;
    for_each_neighbour(p, grid_, ctx_, i, [&](Index j, const Vec2& rij, Real r) {
      const auto uj = static_cast<std::size_t>(j);
      const bool fluid_j = is_fluid(p.kind[uj]);
      const Real F = ctx_.kernel.gradient_factor(r);
      const Vec2 grad_w = rij * F;
      const Real r2 = r * r;
      const Real mj = p.mass[uj];
      const Real rhoj = p.density[uj];
      // Walls: their own motion for continuity, the mirrored (no-slip) velocity for viscosity.
      const Vec2 vj_wall = fluid_j ? p.velocity[uj] : p.prescribed_velocity[uj];
      const Vec2 vj_visc = fluid_j ? p.velocity[uj] : p.wall_velocity[uj];

      drho += mj * (vi - vj_wall).dot(grad_w);
      if (diffusion && fluid_j)
        drho += density_diffusion_rate(delta_h_c0, rhoi, rhoj, rho_hydro_[ui], rho_hydro_[uj],
                                       volume_[uj], r2, ctx_.eta2, F);
      acc += pressure_acceleration(mj, pi_rho2, p_over_rho2_[uj], grad_w);
      if (artificial) {
        acc += artificial_viscosity_acceleration(mj, solver_.alpha, c0, h, 0.5 * (rhoi + rhoj), rij,
                                                 r2, ctx_.eta2, vi - vj_wall, grad_w);
      } else {
        const PairViscosities mu = pair_viscosities(fluid_j, mui, mui_wall, rhoi, rhoj, p.nu_effective[uj]);
        acc += viscous_acceleration(mj, mu.mu_i, rhoi, mu.mu_j, rhoj, r2, ctx_.eta2, F, vi - vj_visc);
      }
    });
    p.acceleration[ui] = acc;
    p.density_rate[ui] = drho;
  }
}

// With lists, the particles are sorted and the lists rebuilt only when they may miss a pair
// (NeighborGrid::lists_cover), checked before each evaluation, the symplectic mid-point included.
// A rebuild cost a fifth of a wave step; the fastest particle sets how many steps one lasts (on
// the 1 cm Grilli run, 27 at the median and 5 at the least). An evaluation visits the same pairs
// as with lists rebuilt every step, perhaps in another order. The cell walk needs current bins:
// those runs sort every step.
void WcsphScheme::refresh_neighbours(Particles& p) {
  if (lists_ == NeighbourLists::Build && grid_.lists_cover(p.position, ctx_.kernel.support())) return;
  sort_particles(p, grid_, bounds_, lists_);
}

void WcsphScheme::update_output_fields(State& state) {
  if (!has_output_only_fields(viscosity_)) return;
  refresh_neighbours(state.particles);
  solver::update_output_fields(state.particles, grid_, ctx_, viscosity_);
}

Real WcsphScheme::next_dt(const FlowExtremes& f) const {
  return stable_time_step(f, ctx_.kernel.h(), ctx_.eos.c0(), solver_.cfl, solver_.dt_max);
}

StepReport WcsphScheme::step(State& state) {
  if (solver_.integrator == IntegratorKind::Verlet)
    verlet_step(state);
  else
    symplectic_step(state);
  StepReport report;
  report.dt = state.last_dt;
  return report;
}

// Symplectic position Verlet (Leimkuhler; as DualSPHysics): half-step predictor, forces at the
// mid-point, then the corrector. Two force evaluations per step.
void WcsphScheme::symplectic_step(State& state) {
  Particles& p = state.particles;
  refresh_neighbours(p);
  const Real dt = next_dt(evaluate(p));
  const Index n = static_cast<Index>(p.size());
  const Real half = 0.5 * dt;
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(p.kind[ui])) continue;
    p.position0[ui] = p.position[ui];
    p.velocity0[ui] = p.velocity[ui];
    p.density0[ui] = p.density[ui];
    p.position[ui] += half * p.velocity[ui];
    p.velocity[ui] += half * p.acceleration[ui];
    p.density[ui] += half * p.density_rate[ui];
  }
  if (lists_ == NeighbourLists::Build) refresh_neighbours(p);
  evaluate(p);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(p.kind[ui])) continue;
    p.velocity[ui] = p.velocity0[ui] + dt * p.acceleration[ui];
    p.position[ui] = p.position0[ui] + half * (p.velocity[ui] + p.velocity0[ui]);
    const Real eps = -p.density_rate[ui] / p.density[ui] * dt;
    p.density[ui] = p.density0[ui] * (2.0 - eps) / (2.0 + eps);
  }
  state.time += dt;
  state.last_dt = dt;
  ++state.step;
}

// Verlet (Monaghan 1994): one force evaluation per step, leapfrogging over the previous values,
// with a plain Euler step every `verlet_euler_every` steps to keep the two sequences together.
void WcsphScheme::verlet_step(State& state) {
  Particles& p = state.particles;
  refresh_neighbours(p);
  const Real dt = next_dt(evaluate(p));
  const bool euler = state.step % std::max(1, solver_.verlet_euler_every) == 0;
  const Index n = static_cast<Index>(p.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(p.kind[ui])) continue;
    const Vec2 v = p.velocity[ui];
    const Real rho = p.density[ui];
    p.position[ui] += dt * v + 0.5 * dt * dt * p.acceleration[ui];
    if (euler) {
      p.velocity[ui] = v + dt * p.acceleration[ui];
      p.density[ui] = rho + dt * p.density_rate[ui];
    } else {
      p.velocity[ui] = p.velocity0[ui] + 2.0 * dt * p.acceleration[ui];
      p.density[ui] = p.density0[ui] + 2.0 * dt * p.density_rate[ui];
    }
    p.velocity0[ui] = v;
    p.density0[ui] = rho;
  }
  state.time += dt;
  state.last_dt = dt;
  ++state.step;
}

}  // namespace overtop::solver

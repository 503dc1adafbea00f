#include "wcsph_scheme.h"

#include <algorithm>
#include <cmath>

#include "artificial_viscosity.h"
#include "density_diffusion.h"
#include "kernel_correction.h"
#include "pressure_gradient.h"
#include "rates_simd.h"
#include "surface_viscosity.h"
#include "viscous_term.h"
#include "wall_boundary.h"

namespace overtop::solver {

namespace {
// No lists: the passes run in SIMD over each particle's candidate cells (rates_simd.h), kept over
// steps while they cover every pair. The lists, 4 bytes a pair, were ≈ 250 of the 430 bytes a
// particle cost (docs/performance.md); only the scalar reference loops walk the cells instead.
constexpr NeighbourLists kLists = NeighbourLists::None;
}  // namespace

WcsphScheme::WcsphScheme(const CaseSpec& spec, const State& initial)
    : solver_(spec.solver),
      ctx_(make_context(spec)),
      viscosity_(make_viscosity_settings(spec)),
      bounds_(grid_bounds(initial.particles, spec.domain.min, spec.domain.max, ctx_.kernel.support())),
      surface_y_(spec.domain.min[1]) {
  const Particles& p = initial.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (is_fluid(p.kind[i])) surface_y_ = std::max(surface_y_, p.position[i][1] + 0.5 * spec.dr0);
}

StepReport WcsphScheme::step(State& state, StepProfile& profile) {
  Particles& p = state.particles;
  evaluate(p, profile);
  const Real dt = profile.time(Stage::TimeStep, [&] { return next_dt(p); });
  if (solver_.integrator == IntegratorKind::Verlet) {
    const bool euler = state.step % std::max(1, solver_.verlet_euler_every) == 0;
    profile.time(Stage::Integration, [&] { verlet_update(p, dt, euler); });
  } else {
    profile.time(Stage::Integration, [&] { predict_half_step(p, dt); });
    evaluate(p, profile);
    profile.time(Stage::Integration, [&] { correct_half_step(p, dt); });
  }
  state.time += dt;
  state.last_dt = dt;
  ++state.step;
  StepReport report;
  report.dt = dt;
  return report;
}

void WcsphScheme::evaluate(Particles& p, StepProfile& profile) {
  profile.time(Stage::NeighbourSearch, [&] { find_neighbours(p); });
  profile.time(Stage::EquationOfState, [&] { compute_pressure(p); });
  profile.time(Stage::WallExtrapolation, [&] { extrapolate_wall_state(p, grid_, ctx_, simd_); });
  // The correction's M_i sums ride in the kernel-sum + SPS loop (same pairs, nothing between
  // that loop and the rates moves a particle or changes a density); a loop of its own only when
  // that loop does not run.
  CorrectionTarget correction;
  if (solver_.kernel_correction.enabled) correction = {&correction_, solver_.kernel_correction.min_determinant};
  const bool corrected =
      profile.time(Stage::KernelSumSps, [&] { return compute_kernel_sum_and_sps(p, grid_, ctx_, viscosity_, correction); });
  profile.time(Stage::SurfaceViscosity, [&] { apply_surface_viscosity(p, viscosity_); });
  if (solver_.kernel_correction.enabled && !corrected)
    profile.time(Stage::KernelCorrection, [&] {
      compute_kernel_correction(p, grid_, ctx_, solver_.kernel_correction.min_determinant, correction_);
    });
  profile.time(Stage::Rates, [&] { compute_rates(p); });
}

// Tait pressure of the fluid; the walls get theirs from the wall extrapolation.
void WcsphScheme::compute_pressure(Particles& p) const {
  const Index n = static_cast<Index>(p.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (is_fluid(p.kind[ui])) p.pressure[ui] = ctx_.eos.pressure(p.density[ui]);
  }
}

// The pair loop is compiled once per viscosity model, density-diffusion and kernel-correction
// switch, so that no choice is a branch inside it.
void WcsphScheme::compute_rates(Particles& p) {
  const bool diffusion = solver_.density_diffusion.enabled && solver_.density_diffusion.delta > 0.0;
  const bool artificial = solver_.viscosity == ViscosityModel::Artificial;
  if (solver_.kernel_correction.enabled) {
    if (artificial && diffusion) compute_rates_for<true, true, true>(p);
    else if (artificial) compute_rates_for<true, false, true>(p);
    else if (diffusion) compute_rates_for<false, true, true>(p);
    else compute_rates_for<false, false, true>(p);
    return;
  }
  if (artificial && diffusion) compute_rates_for<true, true, false>(p);
  else if (artificial) compute_rates_for<true, false, false>(p);
  else if (diffusion) compute_rates_for<false, true, false>(p);
  else compute_rates_for<false, false, false>(p);
}

template <bool kArtificial, bool kDiffusion, bool kCorrected>
void WcsphScheme::compute_rates_for(Particles& p) {
  const Index n = static_cast<Index>(p.size());
  const Real h = ctx_.kernel.h();
  const Real c0 = ctx_.eos.c0();
  const Real delta_h_c0 = solver_.density_diffusion.delta * h * c0;
  const Real g = ctx_.gravity.norm();
  const Real rho0 = ctx_.eos.rho0();

  // Per-particle factors of the pair terms, once per evaluation instead of once per pair. The
  // hydrostatic density (a pow) only for the fluid: diffusion acts between fluid particles.
  p_over_rho2_.resize(p.size());
  volume_.resize(p.size());
  rho_hydro_.resize(p.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    p_over_rho2_[ui] = p.pressure[ui] / (p.density[ui] * p.density[ui]);
    volume_[ui] = p.mass[ui] / p.density[ui];
    if (kDiffusion && is_fluid(p.kind[ui]))
      rho_hydro_[ui] = ctx_.eos.density(rho0 * g * (surface_y_ - p.position[ui][1]));
  }

  // SIMD over each particle's candidates in the cells find_neighbours sorted them by
  // (rates_simd.h); the scalar loop below is the reference it is tested against.
  if (simd_) {
    RatesInput in;
    in.position = p.position.data()->data();
    in.velocity = p.velocity.data()->data();
    in.prescribed_velocity = p.prescribed_velocity.data()->data();
    in.wall_velocity = p.wall_velocity.data()->data();
    in.mass = p.mass.data();
    in.density = p.density.data();
    in.p_over_rho2 = p_over_rho2_.data();
    in.volume = volume_.data();
    in.rho_hydro = rho_hydro_.data();
    in.nu_effective = p.nu_effective.data();
    in.nu_turbulent = p.nu_turbulent.data();
    in.correction = kCorrected ? correction_.data()->data() : nullptr;
    in.kind = p.kind.data();
    in.grid = &grid_;
    in.count = n;
    in.acceleration = p.acceleration.data()->data();
    in.density_rate = p.density_rate.data();
    in.gravity_x = ctx_.gravity[0];
    in.gravity_y = ctx_.gravity[1];
    in.support2 = ctx_.support2;
    in.eta2 = ctx_.eta2;
    in.inv_h = ctx_.kernel.inv_h();
    in.norm_over_h2 = ctx_.kernel.norm_over_h2();
    in.h = h;
    in.c0 = c0;
    in.alpha = solver_.alpha;
    in.delta_h_c0 = delta_h_c0;
    in.nu_water = viscosity_.nu_water;
    in.wendland = ctx_.kernel.kind() == KernelKind::WendlandC2;
    in.artificial = kArtificial;
    in.diffusion = kDiffusion;
    in.corrected = kCorrected;
    const Index chunks = (n + kNeighbourChunk - 1) / kNeighbourChunk;
#pragma omp parallel for schedule(dynamic, 1)
    for (Index c = 0; c < chunks; ++c)
      compute_rates_simd(in, c * kNeighbourChunk, std::min<Index>(n, (c + 1) * kNeighbourChunk));
    return;
  }

#pragma omp parallel for schedule(dynamic, kNeighbourChunk)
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

      drho += mj * (vi - vj_wall).dot(grad_w);
      if constexpr (kDiffusion)
        if (fluid_j)
          drho += density_diffusion_rate(delta_h_c0, rhoi, rhoj, rho_hydro_[ui], rho_hydro_[uj],
                                         volume_[uj], r2, ctx_.eta2, F);
      if constexpr (kCorrected)
        acc += corrected_pressure_acceleration(mj, pi_rho2, p_over_rho2_[uj], correction_[ui],
                                               correction_[uj], grad_w);
      else
        acc += pressure_acceleration(mj, pi_rho2, p_over_rho2_[uj], grad_w);
      if constexpr (kArtificial) {
        acc += artificial_viscosity_acceleration(mj, solver_.alpha, c0, h, 0.5 * (rhoi + rhoj), rij,
                                                 r2, ctx_.eta2, vi - vj_wall, grad_w);
      } else {
        const Vec2 vj_visc = fluid_j ? p.velocity[uj] : p.wall_velocity[uj];
        const PairViscosities mu = pair_viscosities(fluid_j, mui, mui_wall, rhoi, rhoj, p.nu_effective[uj]);
        acc += viscous_acceleration(mj, mu.mu_i, rhoi, mu.mu_j, rhoj, r2, ctx_.eta2, F, vi - vj_visc);
      }
    });
    p.acceleration[ui] = acc;
    p.density_rate[ui] = drho;
  }
}

// The particles are sorted only when the cells may miss a pair (NeighborGrid::covers), checked
// before each evaluation, the symplectic mid-point included. A rebuild (then with lists) cost a
// fifth of a wave step; the fastest particle sets how many steps one lasts (on the 1 cm Grilli
// run, 27 at the median and 5 at the least). An evaluation visits the same pairs as with a sort
// every step, perhaps in another order.
void WcsphScheme::find_neighbours(Particles& p) {
  if (grid_.covers(p.position, ctx_.kernel.support())) return;
  sort_particles(p, grid_, bounds_, kLists);
}

void WcsphScheme::update_output_fields(State& state) {
  if (!has_output_only_fields(viscosity_)) return;
  find_neighbours(state.particles);
  solver::update_output_fields(state.particles, grid_, ctx_, viscosity_);
}

// Maxima are exact whatever the order, so the reduction gives the same dt on any thread count.
Real WcsphScheme::next_dt(const Particles& p) const {
  const Index n = static_cast<Index>(p.size());
  Real max_speed2 = 0.0, max_acceleration2 = 0.0, max_viscosity = 0.0;
#pragma omp parallel for schedule(static) reduction(max : max_speed2, max_acceleration2, max_viscosity)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(p.kind[ui])) continue;
    max_speed2 = std::max(max_speed2, p.velocity[ui].squaredNorm());
    max_acceleration2 = std::max(max_acceleration2, p.acceleration[ui].squaredNorm());
    max_viscosity = std::max(max_viscosity, p.nu_effective[ui]);
  }
  FlowExtremes f;
  f.max_speed = std::sqrt(max_speed2);
  f.max_acceleration = std::sqrt(max_acceleration2);
  f.max_viscosity = max_viscosity;
  return stable_time_step(f, ctx_.kernel.h(), ctx_.eos.c0(), solver_.cfl, solver_.dt_max);
}

// Symplectic position Verlet (Leimkuhler; as DualSPHysics): half-step predictor, forces at the
// mid-point, then the corrector. Two force evaluations per step.
void WcsphScheme::predict_half_step(Particles& p, Real dt) const {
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
}

void WcsphScheme::correct_half_step(Particles& p, Real dt) const {
  const Index n = static_cast<Index>(p.size());
  const Real half = 0.5 * dt;
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(p.kind[ui])) continue;
    p.velocity[ui] = p.velocity0[ui] + dt * p.acceleration[ui];
    p.position[ui] = p.position0[ui] + half * (p.velocity[ui] + p.velocity0[ui]);
    const Real eps = -p.density_rate[ui] / p.density[ui] * dt;
    p.density[ui] = p.density0[ui] * (2.0 - eps) / (2.0 + eps);
  }
}

// Verlet (Monaghan 1994): one force evaluation per step, leapfrogging over the previous values,
// with a plain Euler step every `verlet_euler_every` steps to keep the two sequences together.
void WcsphScheme::verlet_update(Particles& p, Real dt, bool euler) const {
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
}

void WcsphScheme::save_state(StateWriter& w) const {
  w.put_tag("WCSP");
  grid_.save_state(w);
}

void WcsphScheme::restore_state(StateReader& r) {
  r.expect_tag("WCSP", "WCSPH scheme");
  grid_.restore_state(r);
}

}  // namespace overtop::solver

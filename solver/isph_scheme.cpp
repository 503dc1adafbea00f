#include "isph_scheme.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "artificial_viscosity.h"
#include "particle_shifting.h"
#include "piston_paddle.h"
#include "structure.h"
#include "surface_viscosity.h"
#include "time_step_control.h"
#include "viscous_term.h"
#include "wall_boundary.h"
#include "wall_normal.h"

namespace overtop::solver {

namespace {

// About seven neighbour loops per step: lists pay for themselves.
constexpr NeighbourLists kLists = NeighbourLists::Build;

// ISPH has no equation of state, but the shared wall stage sets wall density from the wall
// pressure through ctx.eos. A sound speed this large makes that ρ0 to 1e-9 at any coastal
// pressure, so walls carry the same ρ0 as the fluid.
constexpr Real kIncompressibleSoundSpeed = 1.0e5;  // m/s

}  // namespace

IsphScheme::IsphScheme(const CaseSpec& spec, const State& initial)
    : solver_(spec.solver),
      ctx_(make_context(spec)),
      viscosity_(make_viscosity_settings(spec)),
      bounds_(grid_bounds(initial.particles, spec.domain.min, spec.domain.max, ctx_.kernel.support())),
      c0_artificial_(resolved_sound_speed(spec)),
      lambda_ref_(lattice_kernel_sum(ctx_.kernel, spec.dr0)),
      poisson_solver_(spec.solver.ppe),
      surface_condition_{spec.solver.ppe.free_surface == FreeSurfacePressure::Extrapolated, 0.5 * spec.dr0} {
  std::vector<WallSpec> walls = case_walls(spec);
  const WallSpec paddle = paddle_wall(spec);
  if (!paddle.points.empty()) walls.push_back(paddle);
  wall_normal_by_id_ = wall_normals_by_id(initial.particles, walls);
  ctx_.eos = EquationOfState(spec.solver.rho0, kIncompressibleSoundSpeed);
}

// The case builder lays fluid at the WCSPH hydrostatic density; ISPH keeps ρ = ρ0, so each
// particle keeps its volume m/ρ (what the fluid-volume diagnostic adds up) and takes mass ρ0 V.
void IsphScheme::make_incompressible(Particles& p) const {
  const Real rho0 = ctx_.eos.rho0();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!is_fluid(p.kind[i])) continue;
    p.mass[i] = rho0 * p.mass[i] / p.density[i];
    p.density[i] = rho0;
    p.acceleration[i] = -ctx_.gravity;  // the built state is hydrostatic: −∇p/ρ = −g
  }
}

void IsphScheme::update_output_fields(State& state) {
  if (!has_output_only_fields(viscosity_)) return;
  sort_particles(state.particles, grid_, bounds_, kLists);
  solver::update_output_fields(state.particles, grid_, ctx_, viscosity_);
}

StepReport IsphScheme::step(State& state, StepProfile& profile) {
  Particles& p = state.particles;
  if (!incompressible_) {  // once, on the first step
    make_incompressible(p);
    incompressible_ = true;
  }
  profile.time(Stage::NeighbourSearch, [&] { find_neighbours(p); });
  profile.time(Stage::WallExtrapolation, [&] { extrapolate_wall_state(p, grid_, ctx_); });
  profile.time(Stage::KernelSumSps, [&] { compute_kernel_sum_and_sps(p, grid_, ctx_, viscosity_); });
  profile.time(Stage::SurfaceViscosity, [&] { apply_surface_viscosity(p, viscosity_); });
  const Real dt = profile.time(Stage::TimeStep, [&] { return next_dt(p); });
  profile.time(Stage::FreeSurface, [&] { mark_free_surface(p); });
  profile.time(Stage::ViscousPrediction, [&] { predict_velocity(p, dt); });
  profile.time(Stage::Integration, [&] { move_to_intermediate(p, dt); });
  profile.time(Stage::PoissonAssembly, [&] { assemble_poisson(p, dt); });
  const PoissonSolveReport solve = profile.time(Stage::PoissonSolve, [&] { return solve_poisson(); });

  StepReport report;
  report.dt = dt;
  report.iterations = solve.iterations;
  report.residual = solve.residual;
  report.solve_seconds = solve.seconds;
  if (!solve.converged && poisson_solver_.cancelled()) {  // Ctrl-C inside the solve
    restore_start_of_step(p);
    report.status = StepStatus::Stopped;
    report.message = "stopped during the pressure Poisson solve";
    return report;
  }
  if (!solve.converged) {
    restore_start_of_step(p);
    std::ostringstream o;
    o << "pressure Poisson solve did not converge at step " << state.step << ", t = " << state.time
      << " s: relative residual " << solve.residual << " after " << solve.iterations
      << " iterations (tolerance " << solver_.ppe.tolerance << ", max_iterations "
      << solver_.ppe.max_iterations << ")";
    report.status = StepStatus::SolverDiverged;
    report.message = o.str();
    return report;
  }
  profile.time(Stage::PressureCorrection, [&] {
    store_pressure(p);
    correct_velocity(p, dt);
  });
  profile.time(Stage::Integration, [&] { move_to_end_of_step(p, dt); });
  if (solver_.shifting.enabled && solver_.shifting.coefficient > 0.0)
    profile.time(Stage::Shifting, [&] { shift_particles(p, dt); });

  state.time += dt;
  state.last_dt = dt;
  ++state.step;
  return report;
}

// Sorting permutes p.pressure too: the warm start of the Poisson solve follows the sort.
void IsphScheme::find_neighbours(Particles& p) {
  sort_particles(p, grid_, bounds_, kLists);
  pressure_ = Eigen::Map<const Eigen::VectorXd>(p.pressure.data(), static_cast<Eigen::Index>(p.size()));
}

// dt = min(C h/U_max, 0.25 sqrt(h/|g|), 0.125 h²/ν_max, dt_max): no sound speed, so U_max includes
// the walls' own (paddle) speed, and the gravity condition bounds the first step of a tank at rest.
Real IsphScheme::next_dt(const Particles& p) const {
  FlowExtremes f;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (is_fluid(p.kind[i])) {
      f.max_speed = std::max(f.max_speed, p.velocity[i].norm());
      f.max_viscosity = std::max(f.max_viscosity, p.nu_effective[i]);
    } else {
      f.max_speed = std::max(f.max_speed, p.prescribed_velocity[i].norm());
    }
  }
  const Real h = ctx_.kernel.h();
  Real dt = stable_time_step(f, h, 0.0, solver_.cfl, solver_.dt_max);
  const Real g = ctx_.gravity.norm();
  if (g > 0.0) dt = std::min(dt, 0.25 * std::sqrt(h / g));
  return dt;
}

// Free surface by the kernel sum at the start of the step, λ below the preset's Dirichlet threshold
// (DESIGN §2: 0.85–0.9). Not also by a one-sided neighbourhood |Σ_j V_j ∇_iW_ij| h > 0.25, as
// before: in the dam break's strained bulk near the bed (rows 2 dr0 apart along it, 0.6 dr0
// across) that test reads 0.25–0.5 at λ = 0.9–1.05, well inside the fluid, and each such particle
// made p = 0 a hole that pulled its neighbours in and through the bed, or flipped in and out of
// the set and set the pressure there oscillating from step to step by ±2 kPa; in still water it
// flagged nothing λ did not (the runs were identical at dr0 = 0.01 and 0.005 m).
void IsphScheme::mark_free_surface(const Particles& p) {
  free_surface_.assign(p.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i)
    free_surface_[i] = is_fluid(p.kind[i]) && p.kernel_sum[i] < solver_.ppe.dirichlet_threshold;
}

// u* = u^n + dt (ν_E∇²u + g): the viscous term of WCSPH (Lo & Shao 2002, laminar + SPS + surface
// viscosity, no-slip walls through their ghost velocity), or Monaghan's artificial viscosity.
void IsphScheme::predict_velocity(Particles& p, Real dt) {
  const Index n = static_cast<Index>(p.size());
  const bool artificial = solver_.viscosity == ViscosityModel::Artificial;
  const Real h = ctx_.kernel.h();
  force_acceleration_.resize(p.size());
#pragma omp parallel for schedule(dynamic, kNeighbourChunk)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(p.kind[ui])) {
      force_acceleration_[ui] = Vec2::Zero();
      continue;
    }
    const Vec2 vi = p.velocity[ui];
    const Real rhoi = p.density[ui];
    const Real mui = rhoi * p.nu_effective[ui];
    const Real mui_wall = rhoi * (viscosity_.nu_water + p.nu_turbulent[ui]);
    Vec2 acc = ctx_.gravity;
    for_each_neighbour(p, grid_, ctx_, i, [&](Index j, const Vec2& rij, Real r) {
      const auto uj = static_cast<std::size_t>(j);
      const bool fluid_j = is_fluid(p.kind[uj]);
      const Real F = ctx_.kernel.gradient_factor(r);
      const Real rhoj = p.density[uj];
      const Real r2 = r * r;
      if (artificial) {
        const Vec2 vj = fluid_j ? p.velocity[uj] : p.prescribed_velocity[uj];
        acc += artificial_viscosity_acceleration(p.mass[uj], solver_.alpha, c0_artificial_, h,
                                                 0.5 * (rhoi + rhoj), rij, r2, ctx_.eta2, vi - vj, rij * F);
      } else {
        const Vec2 vj = fluid_j ? p.velocity[uj] : p.wall_velocity[uj];
        const PairViscosities mu = pair_viscosities(fluid_j, mui, mui_wall, rhoi, rhoj, p.nu_effective[uj]);
        acc += viscous_acceleration(p.mass[uj], mu.mu_i, rhoi, mu.mu_j, rhoj, r2, ctx_.eta2, F, vi - vj);
      }
    });
    force_acceleration_[ui] = acc;
  }
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(p.kind[ui])) continue;
    p.position0[ui] = p.position[ui];
    p.velocity0[ui] = p.velocity[ui];
    p.velocity[ui] += dt * force_acceleration_[ui];
  }
}

// r* = r^n + dt u*: the Poisson equation is set up where the predicted flow would take the fluid.
void IsphScheme::move_to_intermediate(Particles& p, Real dt) {
  const Index n = static_cast<Index>(p.size());
#pragma omp parallel for schedule(dynamic, kNeighbourChunk)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (is_fluid(p.kind[ui])) p.position[ui] = p.position0[ui] + dt * p.velocity[ui];
  }
}

void IsphScheme::assemble_poisson(const Particles& p, Real dt) {
  compute_poisson_source(p, grid_, ctx_, solver_.ppe, dt, lambda_ref_, source_);
  wall_condition_.normal.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    wall_condition_.normal[i] = wall_normal_by_id_[static_cast<std::size_t>(p.id[i])];
  wall_condition_.dt = dt;
  assemble_pressure_poisson(p, grid_, ctx_, free_surface_, surface_condition_, wall_condition_, source_, system_);
}

PoissonSolveReport IsphScheme::solve_poisson() { return poisson_solver_.solve(system_, pressure_); }

void IsphScheme::store_pressure(Particles& p) const {
  for (std::size_t i = 0; i < p.size(); ++i) p.pressure[i] = pressure_[static_cast<Eigen::Index>(i)];
}

// u^{n+1} = u* − dt ∇p/ρ with Lind et al.'s (2012) difference form ∇p_i = Σ_j V_j (p_j − p_i) ∇_iW_ij
// over fluid and walls: it vanishes for uniform p even where the kernel is cut by the free surface
// (the symmetric form would push surface particles by p_i Σ_j V_j ∇_iW_ij), at the price of exact
// pairwise momentum conservation, which the projection does not have anyway.
void IsphScheme::correct_velocity(Particles& p, Real dt) {
  const Index n = static_cast<Index>(p.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_fluid(p.kind[ui])) continue;
    const Real pi = p.pressure[ui];
    Vec2 grad_p = Vec2::Zero();
    Eigen::Matrix2d moment = Eigen::Matrix2d::Zero();  // Σ_j V_j (r_j − r_i) ⊗ ∇_iW_ij
    for_each_neighbour(p, grid_, ctx_, i, [&](Index j, const Vec2& rij, Real r) {
      const auto uj = static_cast<std::size_t>(j);
      const Real vj = p.mass[uj] / p.density[uj];
      const Vec2 grad_w = ctx_.kernel.gradient_factor(r) * rij;
      grad_p += vj * (p.pressure[uj] - pi) * grad_w;
      moment -= vj * rij * grad_w.transpose();
    });
    // Kernel-gradient correction (Bonet & Lok 1999): exact for a linear field, so the hydrostatic
    // gradient holds up the surface row too, whose kernel the free surface cuts in half.
    if (std::abs(moment.determinant()) > 0.1) grad_p = moment.transpose().inverse() * grad_p;
    p.acceleration[ui] = -grad_p / p.density[ui];  // kept for the next step's wall rows
    p.velocity[ui] += dt * p.acceleration[ui];
  }
}

// r^{n+1} = r^n + dt (u^n + u^{n+1})/2 (Lind et al. 2012, step 5).
void IsphScheme::move_to_end_of_step(Particles& p, Real dt) {
  const Index n = static_cast<Index>(p.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (is_fluid(p.kind[ui]))
      p.position[ui] = p.position0[ui] + 0.5 * dt * (p.velocity0[ui] + p.velocity[ui]);
  }
}

void IsphScheme::shift_particles(Particles& p, Real dt) {
  compute_particle_shift(p, grid_, ctx_, solver_.shifting.coefficient, dt, free_surface_, shift_);
  const Index n = static_cast<Index>(p.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    p.position[ui] += shift_[ui];
  }
}

// A failed solve leaves the state as the step found it, so the files written so far stay
// consistent with the last good instant.
void IsphScheme::restore_start_of_step(Particles& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!is_fluid(p.kind[i])) continue;
    p.position[i] = p.position0[i];
    p.velocity[i] = p.velocity0[i];
  }
}

// The grid, the Poisson system and the warm start are rebuilt from the particles at every step
// (find_neighbours copies p.pressure), so only the once-only conversion is state.
void IsphScheme::save_state(StateWriter& w) const {
  w.put_tag("ISPH");
  w.put(incompressible_);
}

void IsphScheme::restore_state(StateReader& r) {
  r.expect_tag("ISPH", "ISPH scheme");
  r.get(incompressible_);
}

}  // namespace overtop::solver

#pragma once
// Incompressible SPH by projection (Shao & Lo 2003; Lind et al. 2012): predict the velocity from
// viscous and gravity forces, move, solve the pressure Poisson equation for the pressure that
// makes the velocity divergence free, correct, move, shift. Same walls, viscosity fields, SPS and
// surface viscosity as WCSPH; no equation of state (ρ = ρ0 throughout).
#include <Eigen/Dense>

#include "neighbor_grid.h"
#include "particle_sort.h"
#include "pressure_poisson.h"
#include "scheme.h"
#include "sph_context.h"
#include "viscosity_fields.h"

namespace overtop::solver {

class IsphScheme final : public Scheme {
 public:
  IsphScheme(const CaseSpec& spec, const State& initial);
  // The stage list: neighbour search, wall extrapolation, kernel sum + SPS, surface viscosity,
  // time step, free surface, viscous prediction, move, Poisson assembly and solve, pressure
  // correction, move, shifting.
  StepReport step(State& state, StepProfile& profile) override;
  void update_output_fields(State& state) override;
  // The projection step moves from the start-of-step position; density is not integrated.
  StartOfStepArrays start_of_step_arrays() const override { return {true, false}; }
  void set_cancel(const std::atomic<bool>* cancel) override { poisson_solver_.set_cancel(cancel); }
  void save_state(StateWriter& w) const override;
  void restore_state(StateReader& r) override;

  const SphContext& context() const { return ctx_; }

 private:
  void make_incompressible(Particles& p) const;
  Real next_dt(const Particles& p) const;
  void mark_free_surface(const Particles& p);
  void predict_velocity(Particles& p, Real dt);
  void move_to_intermediate(Particles& p, Real dt);
  void find_neighbours(Particles& p);
  void assemble_poisson(const Particles& p, Real dt);
  PoissonSolveReport solve_poisson();
  void store_pressure(Particles& p) const;
  void correct_velocity(Particles& p, Real dt);
  void move_to_end_of_step(Particles& p, Real dt);
  void shift_particles(Particles& p, Real dt);
  void restore_start_of_step(Particles& p);

  SolverSpec solver_;
  SphContext ctx_;
  ViscositySettings viscosity_;
  NeighborGrid grid_;
  GridBounds bounds_;
  Real c0_artificial_;  // sound speed in Monaghan's artificial viscosity, when chosen
  Real lambda_ref_;     // kernel sum of a full lattice, for the density-invariant source
  PressurePoissonSolver poisson_solver_;
  FreeSurfaceCondition surface_condition_;  // p = 0 dr0/2 outside the surface particle, by default
  bool incompressible_ = false;

  // Scratch, reused every step.
  std::vector<char> free_surface_;
  std::vector<Real> source_;
  std::vector<Vec2> shift_;
  std::vector<Vec2> force_acceleration_;  // viscous + gravity, m/s², of the predictor
  PoissonSystem system_;
  std::vector<Vec2> wall_normal_by_id_;  // walls are rigid: computed once, looked up by id
  WallCondition wall_condition_;
  Eigen::VectorXd pressure_;
};

}  // namespace overtop::solver

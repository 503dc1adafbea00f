#pragma once
// Weakly compressible SPH: Tait equation of state, δ-SPH density diffusion (Fourtakas 2019),
// laminar + SPS (+ surface) viscosity or Monaghan artificial viscosity, Adami walls, symplectic
// or Verlet (Monaghan 1994) time integration.
#include "neighbor_grid.h"
#include "particle_sort.h"
#include "scheme.h"
#include "sph_context.h"
#include "time_step_control.h"
#include "viscosity_fields.h"

namespace overtop::solver {

class WcsphScheme final : public Scheme {
 public:
  WcsphScheme(const CaseSpec& spec, const State& initial);
  // The stage list: evaluate → time step → integration (symplectic: predictor, evaluate again at
  // the mid-point, corrector; Verlet: one update).
  StepReport step(State& state, StepProfile& profile) override;
  void update_output_fields(State& state) override;
  // Verlet leapfrogs over the previous velocity and density; the symplectic scheme restarts from all three.
  StartOfStepArrays start_of_step_arrays() const override {
    return {solver_.integrator != IntegratorKind::Verlet, true};
  }
  void save_state(StateWriter& w) const override;
  void restore_state(StateReader& r) override;

  const SphContext& context() const { return ctx_; }
  /// The neighbour passes (wall extrapolation, neighbour sums, rates) in SIMD (the default) or
  /// the scalar loops over the lists: the same pair terms, the sums in another order, so the
  /// reference the SIMD passes are tested against (within rounding).
  void set_simd(bool on) {
    simd_ = on;
    viscosity_.simd = on;
  }

 private:
  // Everything that depends on the current positions, one stage per line: neighbour search,
  // equation of state, wall extrapolation, kernel sum + SPS, surface viscosity, rates.
  void evaluate(Particles& p, StepProfile& profile);
  // Sorts and bins the particles (and rebuilds the lists) unless the lists still cover the pairs.
  void find_neighbours(Particles& p);
  void compute_pressure(Particles& p) const;
  void compute_rates(Particles& p);
  template <bool kArtificial, bool kDiffusion, bool kCorrected>
  void compute_rates_for(Particles& p);
  Real next_dt(const Particles& p) const;
  void predict_half_step(Particles& p, Real dt) const;
  void correct_half_step(Particles& p, Real dt) const;
  void verlet_update(Particles& p, Real dt, bool euler) const;

  SolverSpec solver_;
  SphContext ctx_;
  ViscositySettings viscosity_;
  NeighborGrid grid_;
  GridBounds bounds_;
  Real surface_y_;              // reference height of the hydrostatic density (Fourtakas)
  std::vector<Real> rho_hydro_;    // scratch: hydrostatic density at each particle's height
  std::vector<Real> p_over_rho2_;  // scratch: p/ρ²
  std::vector<Real> volume_;       // scratch: m/ρ
  std::vector<Eigen::Matrix<Real, 2, 2>> correction_;  // scratch: kernel correction L (when on)
  bool simd_ = true;
};

}  // namespace overtop::solver

#pragma once
// Structure-of-arrays particle storage. Fluid and wall particles share the arrays, told apart
// by `kind`; every field is permuted together after the cell sort.
#include <vector>

#include "snapshot.h"
#include "state_archive.h"
#include "types.h"

namespace overtop::solver {

// Which start-of-step arrays an integrator reads (velocity0 is read by every one).
struct StartOfStepArrays {
  bool position = true;
  bool density = true;
};

struct Particles {
  // State integrated in time.
  std::vector<Vec2> position;
  std::vector<Vec2> velocity;
  std::vector<Real> density;
  std::vector<Real> mass;
  std::vector<ParticleKind> kind;
  std::vector<Index> id;

  // Derived every evaluation.
  std::vector<Real> pressure;
  std::vector<Vec2> wall_velocity;   // walls: extrapolated ghost velocity (no slip)
  std::vector<Vec2> prescribed_velocity;      // walls: the wall's own motion
  std::vector<Vec2> prescribed_acceleration;  // walls: for the Adami (g − a_w) term
  std::vector<Real> kernel_sum;          // λ_i
  std::vector<Real> position_divergence; // ∇·r
  std::vector<Real> surface_weight;      // w_i ∈ [0, 1]
  std::vector<Real> nu_turbulent;        // ν_T
  std::vector<Real> nu_effective;        // ν_E
  std::vector<float> vorticity;          // output only (k_sps is derived from ν_T when drawn)
  std::vector<Index> neighbour_count;    // fluid + wall neighbours within the support

  // Time-derivatives.
  std::vector<Vec2> acceleration;
  std::vector<Real> density_rate;

  // Integrator storage (start-of-step values). An array the scheme's integrator never reads is
  // freed and stays empty (keep_start_of_step): Verlet's position0, ISPH's density0.
  std::vector<Vec2> position0;
  std::vector<Vec2> velocity0;
  std::vector<Real> density0;
  StartOfStepArrays start_of_step_kept;

  std::size_t size() const { return position.size(); }
  void add(const Vec2& x, const Vec2& v, Real rho, Real m, ParticleKind k);
  void resize(std::size_t n);
  void reserve(std::size_t n);
  // Reorder every field: new[i] = old[order[i]].
  void permute(const std::vector<Index>& order);
  // Frees the start-of-step arrays not in `kept`; resize and add leave them empty from then on.
  void keep_start_of_step(StartOfStepArrays kept);
  // Drop particles whose flag is set; keeps relative order.
  void remove_if(const std::vector<char>& flag);
  /// Every array, derived ones too: a step may read what the last one left (warm starts, the
  /// Verlet integrator's previous values), so a restart restores them all.
  void save_state(StateWriter& w) const;
  /// Throws RestartError when the arrays read back differ in length. A start-of-step array that
  /// is not kept is freed whatever the file holds.
  void restore_state(StateReader& r);
};

inline bool is_fluid(ParticleKind k) { return k == ParticleKind::Fluid; }

}  // namespace overtop::solver

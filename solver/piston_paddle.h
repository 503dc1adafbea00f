#pragma once
// Piston wavemaker: the paddle's target motion for regular waves (linear wavemaker theory, Biésel
// transfer function, cosine ramp-up), solitary waves (Goring 1978), first-order JONSWAP waves and
// a displacement time series; and active absorption, a linear correction of the paddle velocity
// from the elevation measured in front of it. Simulation moves the paddle's particles with it
// before each step, so the hook is the same for every scheme.
#include <optional>
#include <vector>

#include "active_absorption.h"
#include "spec.h"
#include "state_archive.h"
#include "wave_spectrum.h"

namespace overtop::solver {

/// Piston transfer function H/S (wave height over full stroke) of linear wavemaker theory
/// (Biésel & Suquet 1951; Dean & Dalrymple 1991, eq. 6.21): H/S = 2 (cosh 2kd − 1)/(sinh 2kd + 2kd).
/// Tends to kd in shallow water and to 2 in deep water.
Real piston_height_to_stroke(Real kd);

/// The paddle face at one instant, relative to its rest position.
struct PaddleMotion {
  Real x = 0.0;  // displacement, m
  Real u = 0.0;  // velocity, m/s
  Real a = 0.0;  // acceleration, m/s²
};

/// How far the face moves from rest (both ≥ 0, m); the bed is laid under the whole range.
struct PaddleTravel {
  Real back = 0.0, forward = 0.0;
};

class PistonPaddle {
 public:
  PistonPaddle(const WaveSpec& spec, Real g);

  /// The generating motion (no absorption) at time t (s).
  PaddleMotion target(Real t) const;
  /// Incident elevation (m) that the target motion sends past x = face + dx at time t.
  Real target_elevation(Real t, Real dx) const;
  /// The target motion's near field (evanescent modes, piston_near_field) `from_face` in front
  /// of the face at time t (m); regular and JONSWAP waves, 0 otherwise.
  Real target_near_field(Real t, Real from_face) const;
  /// Generating motion plus the absorption correction.
  PaddleMotion motion(Real t) const;

  /// Active absorption (Schäffer & Klopman 2000, per frequency; ActiveAbsorption): the reflected
  /// part of the elevation measured dx in front of the face, η_m − η_target, with η_target taken
  /// where the gauge is now (face_x + dx from the face's rest position: the gauge rides on the
  /// moving face), is turned into a velocity correction by a filter fitted to linear theory over
  /// the band the paddle generates (JONSWAP: the spectrum's frequency range; otherwise 0.5–3 / T),
  /// which passes no level offset. Drift correction: the correction stroke X_c leaks back to zero
  /// with time constant absorption_drift_time (default 10 periods) and is bounded by the travel
  /// the case builder lays for absorption (paddle_travel), where it saturates.
  /// Call once per step with that step's dt (s).
  void absorb(Real t, Real dt, Real eta_measured, Real dx, Real face_x = 0.0);

  /// Correction stroke X_c now (m) and its bound (m, 0 before absorption starts).
  Real correction_displacement() const { return correction_x_; }
  Real correction_limit() const { return correction_limit_; }
  /// Time (s) the correction spent held at its bound.
  Real saturated_time() const { return saturated_time_; }
  /// The absorber's filter (nullptr before the first absorb call).
  const ActiveAbsorption* absorber() const { return absorber_ ? &*absorber_ : nullptr; }

  /// Time scale of the motion (s): T, Tp, the solitary wave's duration, or the file's length.
  Real period() const { return period_; }
  /// Full stroke S (m) of the target (regular: the steady stroke; solitary: Goring's 2H/(κd)).
  Real stroke() const { return stroke_; }
  const std::vector<WaveComponent>& components() const { return components_; }

  /// The absorption state (filter, correction, delay line): what absorb() carries between steps.
  void save_state(StateWriter& w) const;
  void restore_state(StateReader& r);

 private:
  PaddleMotion regular(Real t) const;
  PaddleMotion solitary(Real t) const;
  PaddleMotion jonswap(Real t) const;
  PaddleMotion from_file(Real t) const;
  Real ramp(Real t, Real& dr, Real& ddr) const;
  void build_absorber(Real dx);  // the filter for a gauge dx in front of the face, and the bound

  WaveSpec spec_;
  Real g_;
  Real period_ = 0.0;
  Real stroke_ = 0.0;
  Real omega_ = 0.0, k_ = 0.0;             // regular
  Real kappa_ = 0.0, c_ = 0.0, t0_ = 0.0;  // solitary (Goring)
  std::vector<WaveComponent> components_;  // JONSWAP
  std::vector<Real> component_k_, component_stroke_;
  Real ramp_time_ = 0.0;
  mutable std::vector<Real> near_field_;  // ε F per component (regular: one) at near_field_at_
  mutable Real near_field_at_ = -1.0;
  // Absorption state.
  std::optional<ActiveAbsorption> absorber_;
  Real absorber_dx_ = -1.0;
  Real correction_x_ = 0.0, correction_u_ = 0.0, correction_a_ = 0.0;
  Real correction_limit_ = 0.0, saturated_time_ = 0.0;
};

/// Where absorption measures the elevation, in front of the face (m): one kernel support, as
/// close to the face as the kernel sum allows (the paddle's particles above the water do not
/// enter it; WaveGauge). Classic absorbers measure on the face (Schäffer & Klopman 2000): with the
/// gauge Δx out, the loop through it (the face's own wave is measured too) turns singular where
/// kΔx + ε ≈ π/2, which half a depth out (DualSPHysics's AWAS gauge, this project's earlier
/// choice) falls at 2–3 fp for kd ≈ 1 and made the flume ring; one support out (0.13 d at
/// d/dr0 = 20, h = 1.3 dr0) it is past the band. `depth` is kept for the callers.
Real absorption_gauge_offset(Real depth, Real support);

/// Travel range of the face for a spec (with absorption, twice the target's, since a fully
/// reflected wave asks the paddle for as much again).
PaddleTravel paddle_travel(const WaveSpec& spec, Real g);

/// The paddle drawn as a wall polyline (top → bottom, so its layers lie behind the face, on −x)
/// at rest, for geometry checks and drawing. Empty when the case has no paddle.
WallSpec paddle_wall(const CaseSpec& spec);
/// Bed level under the paddle: still level − depth (m).
Real paddle_bed_y(const CaseSpec& spec);

}  // namespace overtop::solver

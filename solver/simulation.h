#pragma once
// A running case: owns the State, the Scheme and the probes. What programs drive.
#include <atomic>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "integrity_check.h"
#include "piston_paddle.h"
#include "probes/probe.h"
#include "return_pump.h"
#include "scheme.h"
#include "snapshot.h"
#include "sph_context.h"
#include "spec.h"
#include "state.h"
#include "step_profile.h"

namespace overtop::solver {

// Whole-flow numbers written to diagnostics.csv at every output instant.
struct FlowDiagnostics {
  Real time = 0.0;
  Real dt = 0.0;
  Real kinetic_energy = 0.0;  // J per m of width, ½ Σ m |u|²
  Real fluid_volume = 0.0;    // m² (per m of width), Σ m/ρ
  Real max_speed = 0.0;       // m/s
  std::size_t fluid_particles = 0;
  std::int64_t removed = 0;
};

class Simulation {
 public:
  explicit Simulation(const CaseSpec& spec);
  ~Simulation();

  // Steps until state().time >= t (the first step at or past t: dt is never clipped), or
  // until `stop` is set, or a step fails. Returns the last step's report. Unless a step failed,
  // the output-only fields (kernel sum, vorticity, ...) are then up to date, whereas step() alone
  // may leave them stale.
  StepReport advance_to(Real t, const std::atomic<bool>* stop = nullptr);
  StepReport step();

  const State& state() const { return state_; }
  const CaseSpec& spec() const { return spec_; }
  const SphContext& context() const { return ctx_; }
  Real surface_viscosity() const { return nu_s_; }

  /// The wavemaker, or null when the case has none.
  const PistonPaddle* paddle() const { return paddle_.get(); }
  /// Current displacement of the paddle face from rest (m); 0 without a paddle.
  Real paddle_displacement() const { return paddle_now_.x; }
  /// Elevation (m) last measured in front of the paddle for absorption (0 when off).
  Real paddle_gauge_elevation() const { return paddle_eta_; }

  /// The return pump (ReturnPumpSpec), or null when the case has none.
  const ReturnPump* return_pump() const { return pump_.get(); }

  const std::vector<std::unique_ptr<Probe>>& probes() const { return probes_; }
  // One row per probe, in probes() order.
  std::vector<std::vector<Real>> sample_probes();
  FlowDiagnostics diagnostics() const;
  /// Wall seconds per stage over every step so far (both schemes; step_profile.h).
  const StepProfile& profile() const { return profile_; }
  void fill_snapshot(Snapshot& out) const;

  /// Everything later steps read, in binary (state_archive.h): the particles with every array,
  /// clock and counters, the scheme's kept lists, the paddle's absorption state, each probe's
  /// accumulators, the integrity check's dt floor and the profile. Wrap it with encode_restart.
  std::string save_state() const;
  /// Continues from save_state's bytes: this Simulation must have been built from the same
  /// spec (the restart file's case hash says so). Throws RestartError on bytes that do not fit.
  /// The steps that follow are the same, bit for bit, as those after save_state.
  void restore_state(std::string_view bytes);
  /// FNV-1a of the clock, counters and every particle array: equal digests, equal states bit
  /// for bit (summary.json's state_fnv1a64, what a resumed run is checked against).
  std::uint64_t state_digest() const;

 private:
  CaseSpec spec_;
  State state_;
  SphContext ctx_;
  Real nu_s_;
  std::unique_ptr<Scheme> scheme_;
  std::unique_ptr<IntegrityCheck> integrity_;
  std::vector<std::unique_ptr<Probe>> probes_;
  StepProfile profile_;

  // Wavemaker hooks, outside the schemes so that WCSPH and ISPH share them: before each step the
  // paddle's particles are put where the face is at the step's mid-time (estimated from the last
  // dt) with the face's velocity and acceleration, which the schemes read through
  // prescribed_velocity (continuity, Adami) and prescribed_acceleration (Adami's g − a_w); after
  // each step the damping zone relaxes the fluid velocity.
  void move_paddle();
  StepReport step_stages();  // step() without its own timing
  void put_clock_and_particles(StateWriter& w) const;
  void write_state(StateWriter& w) const;  // what save_state returns
  std::unique_ptr<PistonPaddle> paddle_;
  std::vector<Vec2> paddle_rest_;  // rest position by particle id (paddle particles only)
  PaddleMotion paddle_now_;
  Real paddle_eta_ = 0.0;
  Real first_dt_ = 0.0;  // the first step's dt, which sets the integrity check's dt floor
  Real still_level_ = 0.0;
  std::unique_ptr<ReturnPump> pump_;
};

}  // namespace overtop::solver

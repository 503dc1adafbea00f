#pragma once
// A running case: owns the State, the Scheme and the probes. What programs drive.
#include <atomic>
#include <memory>
#include <vector>

#include "integrity_check.h"
#include "probes/probe.h"
#include "scheme.h"
#include "snapshot.h"
#include "sph_context.h"
#include "spec.h"
#include "state.h"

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
  // until `stop` is set, or a step fails. Returns the last step's report.
  StepReport advance_to(Real t, const std::atomic<bool>* stop = nullptr);
  StepReport step();

  const State& state() const { return state_; }
  const CaseSpec& spec() const { return spec_; }
  const SphContext& context() const { return ctx_; }
  Real surface_viscosity() const { return nu_s_; }

  const std::vector<std::unique_ptr<Probe>>& probes() const { return probes_; }
  // One row per probe, in probes() order.
  std::vector<std::vector<Real>> sample_probes();
  FlowDiagnostics diagnostics() const;
  void fill_snapshot(Snapshot& out) const;

 private:
  CaseSpec spec_;
  State state_;
  SphContext ctx_;
  Real nu_s_;
  std::unique_ptr<Scheme> scheme_;
  std::unique_ptr<IntegrityCheck> integrity_;
  std::vector<std::unique_ptr<Probe>> probes_;
};

}  // namespace overtop::solver

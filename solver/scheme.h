#pragma once
// A time-integration scheme advances the State by one step. WCSPH and ISPH implement it.
#include <atomic>
#include <memory>

#include "spec.h"
#include "state.h"
#include "step_profile.h"
#include "step_report.h"

namespace overtop::solver {

class Scheme {
 public:
  virtual ~Scheme() = default;
  // Advances state by one adaptive step; state.time and state.step move on. Each stage's wall
  // time goes into `profile`.
  virtual StepReport step(State& state, StepProfile& profile) = 0;
  // Brings the output-only fields (update_output_fields) up to the current positions. It sorts
  // the particles as the next step would, so the steps that follow are the same as without it.
  virtual void update_output_fields(State& state) = 0;
  /// The start-of-step arrays its integrator reads; the others are freed (Particles).
  virtual StartOfStepArrays start_of_step_arrays() const = 0;
  /// A flag that ends a long stage within it (ISPH's Poisson solve): the step then returns
  /// StepStatus::Stopped with the state as at its start. Null: none.
  virtual void set_cancel(const std::atomic<bool>* /*cancel*/) {}
  /// What the scheme carries from one step to the next beyond the State (kept neighbour lists,
  /// a once-only conversion done or not), for restart files.
  virtual void save_state(StateWriter& w) const = 0;
  virtual void restore_state(StateReader& r) = 0;
};

std::unique_ptr<Scheme> make_scheme(const CaseSpec& spec, const State& initial);

}  // namespace overtop::solver

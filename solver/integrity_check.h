#pragma once
// After every step: non-finite values, fluid inside a wall, fluid out of the domain (removed and
// counted through open sides, a failure through closed ones), dt collapsing.
#include <vector>

#include "case_builder.h"
#include "spec.h"
#include "state.h"
#include "step_report.h"

namespace overtop::solver {

class IntegrityCheck {
 public:
  IntegrityCheck(const CaseSpec& spec, Real first_dt);
  // Removes fluid that left through an open side; returns a failed report on anything else.
  StepReport check(State& state) const;

 private:
  // Whether x lies within `distance` of any wall segment (the line itself, not its band).
  bool near_a_wall_line(const Vec2& x, Real distance) const;
  // Fluid particle i's verdict: OK, leaving through an open side, or a failure, whose report is
  // written only when `report` is given (the check looks in parallel, then reports the first).
  enum class Verdict { Ok, Leaving, Failed };
  Verdict inspect(const State& state, std::size_t i, StepReport* report) const;
  std::vector<WallBand> segments_;
  Box domain_;
  OpenSides open_;
  Real margin_;
  Real min_dt_;
};

}  // namespace overtop::solver

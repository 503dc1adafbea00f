#pragma once
// What one step (or an advance to an instant) reports back to the caller.
#include <string>

#include "types.h"

namespace overtop::solver {

enum class StepStatus { Ok, NonFinite, ParticleInWall, LeftDomain, TimeStepCollapsed, SolverDiverged, Stopped };

struct StepReport {
  StepStatus status = StepStatus::Ok;
  Real dt = 0.0;
  int iterations = 0;      // ISPH pressure solve
  Real residual = 0.0;     // ISPH pressure solve
  Real solve_seconds = 0.0;
  std::string message;     // what failed: time, step, particle id, field
  bool ok() const { return status == StepStatus::Ok; }
};

}  // namespace overtop::solver

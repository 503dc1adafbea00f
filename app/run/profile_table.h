#pragma once
// `overtop run --profile`: the run's stage profile (solver/step_profile.h) as a table for people,
// and as summary.json's stage_seconds.
#include <nlohmann/json.hpp>
#include <string>

#include "solver/step_profile.h"

namespace overtop::app {

/// One line per stage the run ran, in step order: wall s, share of the stages' sum, ms per step;
/// then the stages' sum against the measured step time.
std::string format_profile_table(const solver::StepProfile& profile);

/// {stage name: wall s} for every stage the run ran.
nlohmann::json stage_seconds_json(const solver::StepProfile& profile);

}  // namespace overtop::app

// The stage profile (solver/step_profile.h) on short runs of shipped presets, one per step
// shape: each stage a scheme lists runs as often as its step says, the stages' times are
// non-negative and add up to nearly all of the measured step time, and the app's table and
// summary.json object show exactly the stages that ran.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "app/preset/preset_loader.h"
#include "app/run/profile_table.h"
#include "solver/simulation.h"

using namespace overtop;
using solver::Stage;
using solver::StepProfile;

namespace {

constexpr int kSteps = 20;

StepProfile profile_of(const std::string& preset, const std::vector<std::string>& sets) {
  const auto loaded = app::load_preset(std::filesystem::path(OVERTOP_SOURCE_DIR) / "cases" / preset, sets);
  EXPECT_TRUE(loaded.ok()) << app::format_problems(loaded.problems);
  if (!loaded.ok()) return {};
  solver::Simulation sim(loaded.preset->spec);
  for (int i = 0; i < kSteps; ++i) EXPECT_TRUE(sim.step().ok());
  sim.advance_to(sim.state().time);  // the output fields, as at an output instant
  return sim.profile();
}

std::set<Stage> ran(const StepProfile& p) {
  std::set<Stage> s;
  for (std::size_t k = 0; k < solver::kStageCount; ++k)
    if (p.calls[k] > 0) s.insert(static_cast<Stage>(k));
  return s;
}

// Every second belongs to some stage: what the stages miss is the clock reads between them.
// 0.9 leaves room for a preemption between two stages on a loaded machine; the steps here take
// about a millisecond, and the gaps some 20 ns each.
void expect_covers_step_time(const StepProfile& p) {
  double sum = 0.0;
  for (std::size_t k = 0; k < solver::kStageCount; ++k) {
    EXPECT_GE(p.seconds[k], 0.0) << solver::kStageNames[k];
    if (static_cast<Stage>(k) != Stage::OutputFields) sum += p.seconds[k];
  }
  EXPECT_EQ(p.steps, kSteps);
  EXPECT_GT(p.step_seconds, 0.0);
  EXPECT_LE(sum, p.step_seconds);
  EXPECT_GE(sum, 0.9 * p.step_seconds);
}

const std::vector<std::string> kTinyDamBreak{"dr0=0.0146"};

}  // namespace

TEST(StepProfile, SymplecticWcsphRunsEachEvaluationStageTwiceAStep) {
  const StepProfile p = profile_of("dam_break.json", kTinyDamBreak);  // symplectic, SPS, surface viscosity
  EXPECT_EQ(ran(p), (std::set<Stage>{Stage::NeighbourSearch, Stage::EquationOfState, Stage::WallExtrapolation,
                                     Stage::KernelSumSps, Stage::SurfaceViscosity, Stage::Rates,
                                     Stage::TimeStep, Stage::Integration, Stage::Probes,
                                     Stage::IntegrityCheck, Stage::OutputFields}));
  for (Stage s : {Stage::NeighbourSearch, Stage::EquationOfState, Stage::WallExtrapolation, Stage::KernelSumSps,
                  Stage::SurfaceViscosity, Stage::Rates, Stage::Integration})
    EXPECT_EQ(p.stage_calls(s), 2 * kSteps) << solver::stage_name(s);
  EXPECT_EQ(p.stage_calls(Stage::TimeStep), kSteps);
  expect_covers_step_time(p);
}

TEST(StepProfile, VerletWcsphRunsEachStageOnceAStep) {
  const StepProfile p = profile_of("dam_break_1m.json", {"dr0=0.04"});  // Verlet, artificial viscosity
  for (Stage s : {Stage::NeighbourSearch, Stage::EquationOfState, Stage::WallExtrapolation, Stage::Rates,
                  Stage::TimeStep, Stage::Integration})
    EXPECT_EQ(p.stage_calls(s), kSteps) << solver::stage_name(s);
  EXPECT_EQ(p.stage_calls(Stage::PoissonSolve), 0);
  expect_covers_step_time(p);
}

TEST(StepProfile, IsphRunsItsProjectionStages) {
  const StepProfile p = profile_of("dam_break.json", {"dr0=0.0146", "solver.scheme=isph"});
  for (Stage s : {Stage::NeighbourSearch, Stage::WallExtrapolation, Stage::KernelSumSps, Stage::SurfaceViscosity,
                  Stage::TimeStep, Stage::FreeSurface, Stage::ViscousPrediction, Stage::PoissonAssembly,
                  Stage::PoissonSolve, Stage::PressureCorrection, Stage::Shifting})
    EXPECT_EQ(p.stage_calls(s), kSteps) << solver::stage_name(s);
  EXPECT_EQ(p.stage_calls(Stage::Integration), 2 * kSteps);  // to the intermediate and the end positions
  EXPECT_EQ(p.stage_calls(Stage::Rates), 0);
  EXPECT_EQ(p.stage_calls(Stage::EquationOfState), 0);
  expect_covers_step_time(p);
}

TEST(StepProfile, WaveStepRunsPaddleAndDampingZone) {
  const StepProfile p = profile_of("regular_waves.json", {"dr0=0.0075"});
  EXPECT_EQ(p.stage_calls(Stage::Paddle), kSteps);
  EXPECT_EQ(p.stage_calls(Stage::DampingZone), kSteps);
  expect_covers_step_time(p);
}

TEST(StepProfile, TableAndSummaryShowTheStagesThatRan) {
  StepProfile p;
  p.steps = 4;
  p.step_seconds = 1.0;
  p.seconds[static_cast<std::size_t>(Stage::Rates)] = 0.75;
  p.calls[static_cast<std::size_t>(Stage::Rates)] = 4;
  p.seconds[static_cast<std::size_t>(Stage::NeighbourSearch)] = 0.25;
  p.calls[static_cast<std::size_t>(Stage::NeighbourSearch)] = 4;
  const std::string table = app::format_profile_table(p);
  EXPECT_NE(table.find("rates"), std::string::npos) << table;
  EXPECT_NE(table.find("75.0 %"), std::string::npos) << table;
  EXPECT_NE(table.find("187.5000"), std::string::npos) << table;  // 0.75 s over 4 steps, in ms
  EXPECT_NE(table.find("neighbour_search"), std::string::npos) << table;
  EXPECT_EQ(table.find("poisson_solve"), std::string::npos) << table;
  const nlohmann::json j = app::stage_seconds_json(p);
  EXPECT_EQ(j.size(), 2u);
  EXPECT_DOUBLE_EQ(j.at("rates").get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(j.at("neighbour_search").get<double>(), 0.25);
}

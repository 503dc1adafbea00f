#pragma once
// Test helper for the physics tests: builds a shipped preset's case (cases/<preset> plus --set
// overrides, through the preset loader: the presets are the cases' single source of truth) and
// drives solver::Simulation directly — no run folder, no render thread, nothing else of app/ —
// sampling every probe and the flow diagnostics in memory at the preset's output instants, as
// `overtop run` does (the first step at or past each instant k·interval up to the duration,
// stamped with that step's own time). So a solver regression shows as a wrong number here, not
// as a mismatch in a CSV the app wrote, and the numbers are the ones the CSVs would hold before
// their 9-digit printing.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/preset/preset_loader.h"
#include "solver/simulation.h"
#include "tests/support/table.h"

namespace overtop::test {

struct SolverRun {
  // By probe name: "t [s]" and one column per probe column, named "<name> [<unit>]" as in the
  // run folder's probes/<name>.csv.
  std::map<std::string, Table> probes;
  // The whole-flow columns of diagnostics.csv (solver::FlowDiagnostics), under its names.
  Table diagnostics;
  std::unique_ptr<solver::Simulation> simulation;  // as the run left it (null if it did not load)
  double interval = 0.0;                           // s between output instants
  double wall_s = 0.0;                             // construction and stepping, s
  bool completed = false;

  const Table& probe(const std::string& name) const {
    auto it = probes.find(name);
    if (it == probes.end()) throw std::runtime_error("no probe '" + name + "'");
    return it->second;
  }
};

// Runs cases/<preset> with `sets` to its duration; fails the test (completed = false) if the
// preset does not load or a step fails, keeping what was sampled before.
inline SolverRun run_solver(const std::string& preset, const std::vector<std::string>& sets) {
  SolverRun run;
  const auto loaded = app::load_preset(std::filesystem::path(OVERTOP_SOURCE_DIR) / "cases" / preset, sets);
  if (!loaded.ok()) {
    ADD_FAILURE() << app::format_problems(loaded.problems);
    return run;
  }
  const solver::CaseSpec& spec = loaded.preset->spec;
  run.interval = loaded.preset->output.interval();
  const auto start = std::chrono::steady_clock::now();
  run.simulation = std::make_unique<solver::Simulation>(spec);
  solver::Simulation& sim = *run.simulation;

  std::vector<Table*> probe_tables;
  for (const auto& probe : sim.probes()) {
    Table& t = run.probes[probe->name()];
    t.header = {"t [s]"};
    for (const solver::ProbeColumn& c : probe->columns()) t.header.push_back(c.name + " [" + c.unit + "]");
    probe_tables.push_back(&t);
  }
  run.diagnostics.header = {"t [s]",           "dt [s]",        "kinetic_energy [J/m]", "fluid_volume [m^2]",
                            "max_speed [m/s]", "particles [-]", "removed [-]"};

  // The instants and the end test are app::run_case's, so the same steps are taken.
  for (long k = 0;; ++k) {
    const double instant = static_cast<double>(k) * run.interval;
    if (instant > spec.duration + 1e-12) break;
    const solver::StepReport report = sim.advance_to(instant);
    if (!report.ok()) {
      ADD_FAILURE() << preset << ": " << report.message;
      return run;
    }
    const double t = sim.state().time;
    const std::vector<std::vector<solver::Real>> rows = sim.sample_probes();
    for (std::size_t p = 0; p < rows.size(); ++p) {
      std::vector<double> values{t};
      values.insert(values.end(), rows[p].begin(), rows[p].end());
      probe_tables[p]->add_row(values);
    }
    const solver::FlowDiagnostics d = sim.diagnostics();
    run.diagnostics.add_row({t, d.dt, d.kinetic_energy, d.fluid_volume, d.max_speed,
                             static_cast<double>(d.fluid_particles), static_cast<double>(d.removed)});
  }
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.completed = true;
  return run;
}

}  // namespace overtop::test

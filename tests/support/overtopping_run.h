#pragma once
// Test helper for the overtopping cases: runs a shipped preset with --set overrides on the solver
// directly (tests/support/solver_run.h: no render, no files) and reads the preset's overtopping
// gate at every output instant and the final particles: the fluid volume landward of the gate,
// which is what has overtopped into the basin.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "coastal/overtopping_rate.h"
#include "solver/probes/overtopping_gate.h"
#include "solver/simulation.h"
#include "solver/structure.h"
#include "tests/support/solver_run.h"

namespace overtop::test {

struct OvertoppingRecord {
  std::vector<double> t, volume;  // the gate's series (s, m3/m)
  double final_gate = 0.0;        // m3/m
  double landward = 0.0;          // m3/m: Σ m/ρ of fluid with x > gate x at the end
  double particle_volume = 0.0;   // m3/m: dr0², the volume of one particle
  double period = 0.0, duration = 0.0, steady_from = 0.0;
  double crest_height = 0.0;
  std::size_t removed = 0;
  double returned = 0.0;          // m3/m the return pump put back (ReturnPump; 0 without one)
  double seaward_start = 0.0, seaward_end = 0.0;  // m3/m: Σ m/ρ of fluid with x <= gate x
  std::vector<double> toe_t, toe_eta;             // the "toe" wave gauge's series, if the case has one
  double wall_s = 0.0;
  bool completed = false;
};

inline OvertoppingRecord run_overtopping(const std::string& preset, const std::vector<std::string>& sets) {
  OvertoppingRecord r;
  const SolverRun run = run_solver(preset, sets);
  if (!run.completed) return r;
  const solver::Simulation& sim = *run.simulation;
  const solver::CaseSpec& spec = sim.spec();
  const solver::OvertoppingGate* gate = nullptr;
  for (const auto& probe : sim.probes())
    if (auto g = dynamic_cast<const solver::OvertoppingGate*>(probe.get())) gate = g;
  if (!gate) {
    ADD_FAILURE() << preset << " has no overtopping_gate";
    return r;
  }
  r.period = spec.waves.period;
  r.duration = spec.duration;
  r.crest_height = spec.structure ? spec.structure->crest_height : 0.0;
  r.particle_volume = spec.dr0 * spec.dr0;
  // The report's steady window (cases/README.md, "The overtopping report"): end of the ramp, plus
  // the front's travel to the toe at the linear group velocity, plus two periods.
  {
    const double g = spec.gravity.norm(), d = spec.waves.depth, w = 2.0 * solver::kPi / r.period;
    double k = w * w / g;
    for (int i = 0; i < 100; ++i) k = w * w / (g * std::tanh(k * d));
    const double cg = 0.5 * (w / k) * (1.0 + 2.0 * k * d / std::sinh(2.0 * k * d));
    const double ramp = spec.waves.ramp_time >= 0.0 ? spec.waves.ramp_time : 2.0 * r.period;
    const double toe = spec.structure ? spec.structure->toe_x : 0.0;
    r.steady_from = spec.waves.start_time + ramp + (toe - spec.waves.paddle_x) / cg + 2.0 * r.period;
  }
  // The gate's cumulative volume at every output instant (its sample's first column is volume()).
  const Table& series = run.probe(gate->name());
  r.t = series["t [s]"];
  r.volume = series["volume [m3/m]"];
  const solver::Particles& p = sim.state().particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (solver::is_fluid(p.kind[i]) && p.position[i][0] > gate->x()) r.landward += p.mass[i] / p.density[i];
  double total = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (solver::is_fluid(p.kind[i])) total += p.mass[i] / p.density[i];
  r.seaward_end = total - r.landward;
  r.seaward_start = run.diagnostics["fluid_volume [m^2]"].front();  // the basin starts empty
  r.returned = sim.return_pump() ? sim.return_pump()->returned_volume() : 0.0;
  if (run.probes.count("toe")) {
    r.toe_t = run.probe("toe")["t [s]"];
    r.toe_eta = run.probe("toe")["eta [m]"];
  }
  r.final_gate = gate->volume();
  r.removed = static_cast<std::size_t>(sim.state().removed);
  r.wall_s = run.wall_s;
  r.completed = true;
  return r;
}

inline coastal::OvertoppingRate steady_rate(const OvertoppingRecord& r) {
  return coastal::overtopping_rate(r.t, r.volume, r.period, r.steady_from, r.duration);
}

inline void print_record(const char* label, const OvertoppingRecord& r) {
  const coastal::OvertoppingRate rate = steady_rate(r);
  std::printf("%s: Rc %.3f m, gate %.6f m3/m, landward %.6f m3/m (%.1f particles), window %.2f-%.2f s, "
              "%d waves, %.6f m3/m per wave (%.1f particles), q %.3g m2/s, %zu removed, returned %.6f m3/m, %.0f s wall\n",
              label, r.crest_height, r.final_gate, r.landward, r.landward / r.particle_volume, rate.window_start,
              rate.window_end, rate.waves, rate.volume_per_wave, rate.volume_per_wave / r.particle_volume,
              rate.mean_discharge, r.removed, r.returned, r.wall_s);
}

// Issue 11's two checks on a low- and a high-crest run of the same flume (tolerance fixed there
// before any result): the gate's cumulative volume equals the fluid found landward of it at the
// end within 5 %, and the volume per wave falls as the crest rises. Not vacuous: the low crest
// must let tens of particles over.
inline void expect_gate_matches_basin_and_volume_falls(const OvertoppingRecord& low, const OvertoppingRecord& high) {
  print_record("low crest", low);
  print_record("high crest", high);
  ASSERT_TRUE(low.completed && high.completed);
  for (const OvertoppingRecord* r : {&low, &high}) {
    ASSERT_EQ(r->removed, 0u) << "the flume is closed: nothing may leave it";
    // What the return pump took from the basin was counted by the gate too.
    const double over = r->landward + r->returned;
    EXPECT_NEAR(r->final_gate, over, 0.05 * over + 1e-12) << "Rc = " << r->crest_height;
  }
  EXPECT_GT(low.landward + low.returned, 10.0 * low.particle_volume);
  const coastal::OvertoppingRate a = steady_rate(low), b = steady_rate(high);
  ASSERT_GE(a.waves, 1);
  EXPECT_GT(a.volume_per_wave, 0.0);
  EXPECT_LT(b.volume_per_wave, a.volume_per_wave);
}

}  // namespace overtop::test

// Solver speed: particle-steps per second (fluid + wall particles × steps / s) on the
// DualSPHysics dam break (cases/dam_break_1m.json) at about 20 000 and 200 000 particles,
// with its own settings (Verlet, artificial viscosity), with Verlet and laminar + SPS (the issue's
// second DualSPHysics figure, 361 wall s per simulated s) and with Overtop's default, symplectic
// with laminar + SPS; with DualSPHysics's settings again at t = 0.3 s, where the flow has spread;
// and with ISPH (laminar + SPS, its default shifting and Jacobi-preconditioned BiCGSTAB). Then the
// wave presets' settings (symplectic, SPS, surface viscosity, h = 2 dr0) on cases/solitary_slope.json
// at its default dr0 and at the validation's 1 cm.
// Second argument: OpenMP threads (1 and 2 for each case). Run with OMP_WAIT_POLICY=passive
// GOMP_SPINCOUNT=10000, as `overtop` sets for itself, so that threads wait between parallel
// regions as in a run (a short spin, then sleep).
// Besides particle-steps/s, each benchmark reports the share of the step's wall time of its three
// costliest stages (solver/step_profile.h), named in the counter.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

#include "app/preset/preset_loader.h"
#include "solver/simulation.h"

namespace {

using overtop::app::load_preset;

enum class Settings { VerletArtificial, VerletLaminarSps, SymplecticLaminarSps, Isph };

overtop::solver::CaseSpec preset(const std::string& file, const std::vector<std::string>& sets) {
  auto loaded = load_preset(std::string(OVERTOP_SOURCE_DIR) + "/cases/" + file, sets);
  if (!loaded.ok()) throw std::runtime_error("cannot load " + file);
  return loaded.preset->spec;
}

overtop::solver::CaseSpec dam_break_1m(double dr0, Settings settings) {
  std::vector<std::string> sets{"dr0=" + std::to_string(dr0)};
  if (settings != Settings::VerletArtificial) {
    sets.push_back("solver.viscosity=laminar_sps");
    sets.push_back("turbulence.model=sps");
  }
  if (settings == Settings::SymplecticLaminarSps) sets.push_back("solver.integrator=symplectic");
  if (settings == Settings::Isph) sets.push_back("solver.scheme=isph");
  return preset("dam_break_1m.json", sets);
}

// `from` s of simulated time first: the start-up (20 steps), or the splashing flow late in the run,
// where the flow has spread over the tank and each particle has more neighbours.
void run_steps(benchmark::State& state, const overtop::solver::CaseSpec& spec, double from = 0.0) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  overtop::solver::Simulation sim(spec);
  for (int i = 0; i < 20; ++i) sim.step();
  sim.advance_to(from);
  const overtop::solver::StepProfile start = sim.profile();
  std::int64_t steps = 0;
  for (auto _ : state) {
    sim.step();
    ++steps;
  }
  const double n = static_cast<double>(sim.state().particles.size());
  state.counters["particles"] = n;
  state.counters["particle_steps_per_s"] = benchmark::Counter(n * static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["dt_s"] = sim.state().last_dt;
  // The timed steps' three costliest stages, as shares of their whole-step time.
  const overtop::solver::StepProfile& end = sim.profile();
  const double whole = end.step_seconds - start.step_seconds;
  std::vector<std::size_t> order(overtop::solver::kStageCount);
  std::iota(order.begin(), order.end(), 0);
  auto spent = [&](std::size_t k) { return end.seconds[k] - start.seconds[k]; };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return spent(a) > spent(b); });
  for (std::size_t k : std::vector<std::size_t>(order.begin(), order.begin() + 3))
    if (whole > 0.0) state.counters["share_" + std::string(overtop::solver::kStageNames[k])] = spent(k) / whole;
}

double dr0_of(const benchmark::State& state) { return static_cast<double>(state.range(0)) / 100000.0; }

void BM_WcsphVerletArtificial(benchmark::State& state) {
  run_steps(state, dam_break_1m(dr0_of(state), Settings::VerletArtificial));
}
void BM_WcsphVerletLaminarSps(benchmark::State& state) {
  run_steps(state, dam_break_1m(dr0_of(state), Settings::VerletLaminarSps));
}
void BM_WcsphSymplecticLaminarSps(benchmark::State& state) {
  run_steps(state, dam_break_1m(dr0_of(state), Settings::SymplecticLaminarSps));
}
void BM_WcsphVerletArtificialAt0_3s(benchmark::State& state) {
  run_steps(state, dam_break_1m(dr0_of(state), Settings::VerletArtificial), 0.3);
}
void BM_IsphLaminarSps(benchmark::State& state) { run_steps(state, dam_break_1m(dr0_of(state), Settings::Isph)); }
// From the start, as the paddle begins its stroke: a step costs the same once the wave runs (the
// neighbour count hardly changes), and reaching it would take 7 000 steps at 1 cm.
void BM_WcsphWavesSolitarySlope(benchmark::State& state) {
  run_steps(state, preset("solitary_slope.json", {"dr0=" + std::to_string(dr0_of(state))}));
}

// Arguments: dr0 in units of 1e-5 m (1000 → 0.01 m, ≈ 23 000 particles; 316 → ≈ 210 000), threads.
void both_thread_counts(benchmark::internal::Benchmark* b, std::initializer_list<int> dr0s) {
  for (int dr0 : dr0s)
    for (int threads : {1, 2}) b->Args({dr0, threads});
  b->ArgNames({"dr0_1e-5m", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
}
BENCHMARK(BM_WcsphVerletArtificial)->Apply([](auto* b) { both_thread_counts(b, {1000, 316}); });
BENCHMARK(BM_WcsphVerletLaminarSps)->Apply([](auto* b) { both_thread_counts(b, {1000, 316}); });
BENCHMARK(BM_WcsphSymplecticLaminarSps)->Apply([](auto* b) { both_thread_counts(b, {1000, 316}); });
// 23 000 particles only: reaching 0.3 s takes about 10 000 steps.
BENCHMARK(BM_WcsphVerletArtificialAt0_3s)->Apply([](auto* b) { both_thread_counts(b, {1000}); });

// ISPH's step is dt_max = 1 ms here while the column starts to fall, 30× WCSPH's.
BENCHMARK(BM_IsphLaminarSps)->Apply([](auto* b) { both_thread_counts(b, {1000, 316}); });

// 2750 → the preset's 2.75 cm (10 636 particles), 1000 → 1 cm (about 67 000).
BENCHMARK(BM_WcsphWavesSolitarySlope)->Apply([](auto* b) { both_thread_counts(b, {2750, 1000}); });

}  // namespace

#pragma once
// Wall-clock seconds per named stage of a step, accumulated over a run, for both schemes: what
// summary.json's stage_seconds and `overtop run --profile` show, and what speed work is aimed
// with. Plain data; the solver never prints or writes it (the app does).
#include <array>
#include <chrono>
#include <cstdint>
#include <string_view>
#include <type_traits>

#include "types.h"

namespace overtop::solver {

// Every stage either scheme runs, in the order a step runs them. WCSPH: paddle, neighbour
// search, equation of state, wall extrapolation, kernel sum + SPS, surface viscosity, rates, time
// step, integration (twice for symplectic: its mid-point evaluation repeats the stages from the
// neighbour search to the rates). The kernel gradient correction, when on, runs before the rates. ISPH replaces the equation of state and the rates by its
// free-surface flag, viscous prediction, Poisson assembly and solve, pressure correction and
// shifting. Output fields run where advance_to stops, not in every step.
enum class Stage : std::uint8_t {
  Paddle,
  NeighbourSearch,
  EquationOfState,
  WallExtrapolation,
  KernelSumSps,
  SurfaceViscosity,
  KernelCorrection,
  Rates,
  TimeStep,
  FreeSurface,
  ViscousPrediction,
  PoissonAssembly,
  PoissonSolve,
  PressureCorrection,
  Shifting,
  Integration,
  DampingZone,
  Probes,
  IntegrityCheck,
  OutputFields,
};
inline constexpr std::size_t kStageCount = static_cast<std::size_t>(Stage::OutputFields) + 1;

// The stages' names in summary.json and the --profile table, in Stage order.
inline constexpr std::array<std::string_view, kStageCount> kStageNames{
    "paddle",          "neighbour_search",   "equation_of_state", "wall_extrapolation",
    "kernel_sum_sps",  "surface_viscosity",  "kernel_correction", "rates",   "time_step",
    "free_surface",    "viscous_prediction", "poisson_assembly",  "poisson_solve",
    "pressure_correction", "shifting",       "integration",       "damping_zone",
    "probes",          "integrity_check",    "output_fields"};

inline std::string_view stage_name(Stage s) { return kStageNames[static_cast<std::size_t>(s)]; }

struct StepProfile {
  std::array<Real, kStageCount> seconds{};       // wall s spent in each stage
  std::array<std::int64_t, kStageCount> calls{};  // 0: the run never ran that stage
  Real step_seconds = 0.0;  // wall s of whole steps (Simulation::step), which the stages divide
  std::int64_t steps = 0;

  Real stage_seconds(Stage s) const { return seconds[static_cast<std::size_t>(s)]; }
  std::int64_t stage_calls(Stage s) const { return calls[static_cast<std::size_t>(s)]; }

  // Runs f() as stage s and returns what it returns. A steady_clock read costs some 20 ns,
  // against a millisecond or more per stage on any case worth profiling: always on.
  template <class F>
  decltype(auto) time(Stage s, F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    if constexpr (std::is_void_v<std::invoke_result_t<F>>) {
      f();
      add(s, t0);
    } else {
      decltype(auto) r = f();
      add(s, t0);
      return r;
    }
  }

 private:
  void add(Stage s, std::chrono::steady_clock::time_point t0) {
    const auto k = static_cast<std::size_t>(s);
    seconds[k] += std::chrono::duration<Real>(std::chrono::steady_clock::now() - t0).count();
    ++calls[k];
  }
};

}  // namespace overtop::solver

// Active absorption (solver/active_absorption, PistonPaddle::absorb): the filter's response
// against linear theory at the wave's frequency, and the bound on the correction stroke. The
// closed-loop tests (reflection coefficient against a wall, mean position under irregular waves)
// are in tests/validation/active_absorption_validation_test.cpp: they miss their targets so far.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "coastal/linear_wave_theory.h"
#include "solver/active_absorption.h"
#include "solver/piston_paddle.h"
#include "solver/wave_spectrum.h"

using namespace overtop::solver;
namespace coastal = overtop::coastal;

namespace {

constexpr Real kG = 9.81;

}  // namespace

TEST(ActiveAbsorption, FilterFollowsLinearTheoryWhereTheWavesAre) {
  // The chain against the ideal −(ω/F) e^{−ikΔx} for regular waves of 1 Hz in d = 0.2 m, gauge
  // 0.1 m out (absorption_gauge_offset): exact at 1 Hz by construction (1e-9), and within 5 %
  // (complex) over ±15 % of it; tolerances set from the design, before the run.
  AbsorptionDesignSpec s;
  s.depth = 0.2;
  s.gauge_offset = 0.1;
  s.f_lo = 0.5;
  s.f_hi = 3.0;
  s.f_peak = 1.0;
  const ActiveAbsorption a(s);
  ASSERT_GE(a.taps(), 2);
  EXPECT_LT(std::abs(a.designed_response(1.0) / a.ideal_response(1.0) - 1.0), 1e-9);
  for (Real f = 0.85; f <= 1.15; f += 0.05) {
    const auto ideal = a.ideal_response(f);
    const auto got = a.designed_response(f);
    EXPECT_LT(std::abs(got / ideal - 1.0), 0.05) << "f = " << f;
  }
  // No level offset passes: the running mean's response vanishes like ω τ_m towards f = 0.
  EXPECT_LT(std::abs(a.designed_response(1e-6)), 1e-3 * std::abs(a.ideal_response(1.0)));
  // The shallow-water gain is what linear theory says only for kd → 0: at kd ≈ 1 (f ≈ 1.11 Hz
  // here) sqrt(g/d) is off the exact ω/F by more than 8 %.
  const Real w = 2 * kPi * 1.11, kd = coastal::wave_number(w, 0.2, kG) * 0.2;
  EXPECT_GT(std::abs(std::sqrt(kG / 0.2) / (w / piston_height_to_stroke(kd)) - 1.0), 0.08);
}

TEST(ActiveAbsorption, CorrectionStrokeIsBounded) {
  // A gauge stuck far off (a fault, not a wave) cannot push the face past the travel the case
  // builder laid for absorption: the correction saturates at correction_limit().
  WaveSpec spec;
  spec.type = WaveType::Regular;
  spec.height = 0.02;
  spec.period = 1.0;
  spec.depth = 0.2;
  spec.absorption = true;
  spec.absorption_drift_time = 1e6;
  PistonPaddle paddle(spec, kG);
  const Real dt = 1e-3;
  Real worst = 0.0;
  for (Real t = dt; t < 20.0; t += dt) {
    // A square wave of 5 cm at 0.7 Hz: in band, far beyond any real reflection.
    const Real eta = (std::fmod(t, 1.0 / 0.7) < 0.5 / 0.7 ? 0.05 : -0.05);
    paddle.absorb(t, dt, eta, 0.1, 0.0);
    worst = std::max(worst, std::abs(paddle.correction_displacement()));
  }
  ASSERT_GT(paddle.correction_limit(), 0.0);
  EXPECT_LE(worst, paddle.correction_limit() * (1.0 + 1e-12));
  EXPECT_GT(paddle.saturated_time(), 0.0);
}

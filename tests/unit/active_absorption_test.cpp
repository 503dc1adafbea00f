// Active absorption (solver/active_absorption, PistonPaddle::absorb): the filter's response
// against linear theory at the wave's frequency, and the bound on the correction stroke. The
// closed-loop tests (reflection coefficient against a wall, mean position under irregular waves)
// are in tests/validation/active_absorption_validation_test.cpp (about 20 s).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "coastal/linear_wave_theory.h"
#include "solver/active_absorption.h"
#include "solver/piston_near_field.h"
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

TEST(ActiveAbsorption, NearFieldOfThePiston) {
  // Evanescent modes in front of a piston (piston_near_field), against an independent sum of the
  // same modes (Dean & Dalrymple 1991, §6.2; 200 modes, plain bisection, in Python): kd = 1.2 in
  // d = 0.2 m, 0.091 at the face, 0.059 at 0.13 d, 0.020 at 0.5 d; kd = 2.5, 0.359 at the face.
  // Shallow water has almost none (kd = 0.3: 0.002). Tolerance 0.003 (the sum's truncation).
  auto eps = [](Real kd, Real x) {
    const Real k = kd / 0.2, w = std::sqrt(kG * k * std::tanh(kd));
    return piston_near_field(w, 0.2, x, kG);
  };
  EXPECT_NEAR(eps(1.2, 0.0), 0.091, 0.003);
  EXPECT_NEAR(eps(1.2, 0.026), 0.059, 0.003);
  EXPECT_NEAR(eps(1.2, 0.1), 0.020, 0.003);
  EXPECT_NEAR(eps(2.5, 0.0), 0.359, 0.003);
  EXPECT_NEAR(eps(0.3, 0.0), 0.002, 0.003);
  EXPECT_GT(eps(1.2, 0.0), eps(1.2, 0.026));  // it decays away from the face
}

TEST(ActiveAbsorption, FilterStateSurvivesARestart) {
  // A restart file carries the filter's state (PistonPaddle::save_state): a paddle restored
  // part-way answers the same gauge signal with the same motion, bit for bit.
  WaveSpec spec;
  spec.type = WaveType::Jonswap;
  spec.height = 0.01;
  spec.period = 0.6;
  spec.depth = 0.1;
  spec.components = 25;
  spec.absorption = true;
  PistonPaddle a(spec, kG), b(spec, kG);
  const Real dt = 3e-4;
  auto eta = [](Real t) { return 0.003 * std::sin(9.0 * t) + 0.001 * std::cos(23.0 * t) + 0.0005; };
  int n = 1;
  for (; n <= 4000; ++n) a.absorb(n * dt, dt, eta(n * dt), 0.02, a.motion(n * dt).x);
  StateWriter w;
  a.save_state(w);
  StateReader r(w.bytes());
  b.restore_state(r);
  for (; n <= 8000; ++n) {
    a.absorb(n * dt, dt, eta(n * dt), 0.02, a.motion(n * dt).x);
    b.absorb(n * dt, dt, eta(n * dt), 0.02, b.motion(n * dt).x);
    ASSERT_EQ(a.motion(n * dt).x, b.motion(n * dt).x) << "step " << n;
    ASSERT_EQ(a.motion(n * dt).u, b.motion(n * dt).u) << "step " << n;
  }
  EXPECT_NE(a.correction_displacement(), 0.0);
  // The bound's bookkeeping came across too.
  EXPECT_EQ(a.saturated_time(), b.saturated_time());
}

// Piston wavemaker: linear dispersion, the Biésel transfer function's limits, Goring's solitary
// stroke, and a continuous, ramped paddle motion whose velocity is the derivative of its
// displacement (the wall's continuity term and Adami's g − a_w read u and a directly).
#include <gtest/gtest.h>

#include <cmath>

#include "coastal/linear_wave_theory.h"
#include "solver/piston_paddle.h"

using namespace overtop::solver;
namespace coastal = overtop::coastal;

namespace {

constexpr Real kG = 9.81;

WaveSpec regular(Real H, Real T, Real d) {
  WaveSpec w;
  w.type = WaveType::Regular;
  w.height = H;
  w.period = T;
  w.depth = d;
  return w;
}

// u ≈ dx/dt and a ≈ du/dt by central differences over the whole motion.
void expect_consistent(const PistonPaddle& paddle, Real t_end, Real x_scale) {
  const Real h = 1e-5;
  for (Real t = 0.013; t < t_end; t += 0.0517) {
    const PaddleMotion m = paddle.target(t);
    const Real u = (paddle.target(t + h).x - paddle.target(t - h).x) / (2 * h);
    const Real a = (paddle.target(t + h).u - paddle.target(t - h).u) / (2 * h);
    EXPECT_NEAR(m.u, u, 1e-5 * x_scale / paddle.period() + 1e-7) << "t = " << t;
    EXPECT_NEAR(m.a, a, 1e-4 * x_scale / (paddle.period() * paddle.period()) + 1e-6) << "t = " << t;
  }
}

}  // namespace

TEST(WavePaddle, DispersionRelationIsSolved) {
  for (Real d : {0.05, 0.44, 5.0})
    for (Real T : {0.5, 1.0, 3.0, 10.0}) {
      const Real omega = 2 * kPi / T;
      const Real k = coastal::wave_number(omega, d, kG);
      EXPECT_NEAR(kG * k * std::tanh(k * d), omega * omega, 1e-10 * omega * omega);
    }
  // Deep and shallow limits: L → g T²/(2π), L → T sqrt(g d).
  EXPECT_NEAR(coastal::wavelength(1.0, 100.0, kG), kG / (2 * kPi), 1e-9);
  EXPECT_NEAR(coastal::wavelength(100.0, 0.1, kG), 100.0 * std::sqrt(kG * 0.1), 0.01 * 100.0 * std::sqrt(kG * 0.1));
}

TEST(WavePaddle, BieselTransferFunctionLimits) {
  EXPECT_NEAR(piston_height_to_stroke(1e-3), 1e-3, 1e-8);  // shallow: H/S = kd
  EXPECT_NEAR(piston_height_to_stroke(20.0), 2.0, 1e-9);   // deep: H/S = 2
  // The same function in its other common form, 4 sinh²(kd)/(sinh 2kd + 2kd).
  for (Real kd : {0.1, 0.8858, 2.0})
    EXPECT_NEAR(piston_height_to_stroke(kd), 4 * std::pow(std::sinh(kd), 2) / (std::sinh(2 * kd) + 2 * kd),
                1e-12);
}

TEST(WavePaddle, RegularStrokeRampAndContinuity) {
  const WaveSpec w = regular(0.01, 0.8, 0.1);
  const PistonPaddle paddle(w, kG);
  const Real k = coastal::wave_number(2 * kPi / 0.8, 0.1, kG);
  EXPECT_NEAR(paddle.stroke(), 0.01 / piston_height_to_stroke(k * 0.1), 1e-12);
  // At rest at t = 0, full amplitude after the two-period ramp.
  EXPECT_EQ(paddle.target(0.0).x, 0.0);
  EXPECT_NEAR(paddle.target(1e-6).u, 0.0, 1e-6);
  Real peak = 0.0;
  for (Real t = 1.6; t < 2.4; t += 1e-3) peak = std::max(peak, paddle.target(t).x);
  EXPECT_NEAR(peak, 0.5 * paddle.stroke(), 1e-4 * paddle.stroke());
  expect_consistent(paddle, 4.0, paddle.stroke());
  // The target elevation leads the displacement by a quarter period: η ∝ cos ωt, X ∝ sin ωt.
  EXPECT_NEAR(paddle.target_elevation(2.4, 0.0), 0.005, 1e-9);  // t = 3 T, after the ramp
  EXPECT_NEAR(paddle.target(2.4).x, 0.0, 1e-9);
}

TEST(WavePaddle, GoringSolitaryStroke) {
  WaveSpec w;
  w.type = WaveType::Solitary;
  w.depth = 1.0;
  w.height = 0.45;
  const PistonPaddle paddle(w, kG);
  // DESIGN §2: Goring's stroke for H/d = 0.45 is about 1.55 d; S = sqrt(16 H/(3 d)) d.
  EXPECT_NEAR(paddle.stroke(), std::sqrt(16.0 * 0.45 / 3.0), 1e-12);
  EXPECT_NEAR(paddle.stroke(), 1.55, 0.01);
  const PaddleMotion start = paddle.target(1e-9), end = paddle.target(2.0 * paddle.period());
  EXPECT_NEAR(start.x, 0.0, 0.01 * paddle.stroke());
  EXPECT_NEAR(end.x, paddle.stroke(), 0.01 * paddle.stroke());
  // The peak speed c H/(d + H) comes when the crest leaves the paddle.
  Real u_max = 0.0;
  for (Real t = 0.0; t < paddle.period(); t += 1e-3) u_max = std::max(u_max, paddle.target(t).u);
  EXPECT_NEAR(u_max, std::sqrt(kG * 1.45) * 0.45 / 1.45, 1e-3);
  expect_consistent(paddle, paddle.period(), paddle.stroke());
  // Travel is forward only, over one stroke.
  const PaddleTravel travel = paddle_travel(w, kG);
  EXPECT_EQ(travel.back, 0.0);
  EXPECT_NEAR(travel.forward, paddle.stroke(), 1e-12);
}

TEST(WavePaddle, FileMotionInterpolatesSmoothly) {
  WaveSpec w;
  w.type = WaveType::File;
  w.depth = 0.5;
  for (int i = 0; i <= 100; ++i) {
    w.file_time.push_back(0.02 * i);
    w.file_displacement.push_back(0.05 * std::sin(2 * kPi * 0.02 * i));
  }
  const PistonPaddle paddle(w, kG);
  for (Real t = 0.1; t < 1.9; t += 0.0731) {
    EXPECT_NEAR(paddle.target(t).x, 0.05 * std::sin(2 * kPi * t), 2e-5);
    EXPECT_NEAR(paddle.target(t).u, 0.05 * 2 * kPi * std::cos(2 * kPi * t), 3e-3);
  }
}

// Absorption (gain and delay per frequency, level offsets, the bound): active_absorption_test.cpp.

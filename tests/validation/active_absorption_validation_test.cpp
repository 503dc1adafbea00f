// Active absorption (solver/active_absorption, PistonPaddle::absorb) in a linear virtual flume
// (validation label: these miss the targets of issue #25 so far; figures in docs/validation.md):
// the paddle's reflection coefficient against a fully reflecting wall over the presets' kd range,
// and its mean position under irregular waves with a level offset, a falling level and noise.
//
// The virtual flume is linear theory for one frequency ω: what leaves the face is
// η_out(0, t) = (F(kd)/ω) U(t) + η_in(0, t) (the generated wave plus the incoming one reflected by
// the face as by a wall); the end wall L away sends it back, η_in(0, t) = η_out(0, t − 2L/c), and
// the gauge, dx in front of the moving face, sees η_out(0, t − x_g/c) + η_in(0, t + x_g/c).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <deque>

#include "coastal/linear_wave_theory.h"
#include "solver/active_absorption.h"
#include "solver/piston_paddle.h"
#include "solver/wave_spectrum.h"

using namespace overtop::solver;
namespace coastal = overtop::coastal;

namespace {

constexpr Real kG = 9.81;

// Linear interpolation in a uniformly sampled history starting at t = 0.
struct History {
  Real dt;
  std::vector<Real> v;
  Real at(Real t) const {
    if (t <= 0.0 || v.empty()) return 0.0;
    const Real s = t / dt;
    const std::size_t i = static_cast<std::size_t>(s);
    if (i + 1 >= v.size()) return v.back();
    return v[i] + (s - i) * (v[i + 1] - v[i]);
  }
};

// Amplitude of the component at ω in y(t) over the samples given (least squares on cos, sin).
Real amplitude(const std::vector<Real>& t, const std::vector<Real>& y, Real w) {
  Real cc = 0, ss = 0, cs = 0, yc = 0, ys = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Real c = std::cos(w * t[i]), s = std::sin(w * t[i]);
    cc += c * c, ss += s * s, cs += c * s, yc += y[i] * c, ys += y[i] * s;
  }
  const Real det = cc * ss - cs * cs;
  const Real a = (yc * ss - ys * cs) / det, b = (ys * cc - yc * cs) / det;
  return std::hypot(a, b);
}

// The paddle's reflection coefficient for regular waves of period T in depth d, gauge dx in front
// of the face, end wall 1.7 wavelengths away: amplitude of what the face sends back beyond the
// target over the amplitude of what arrives, in the steady state (last 10 of 60 periods).
Real paddle_reflection(Real kd, Real d, Real dx, Real H) {
  const Real k = kd / d;
  const Real w = std::sqrt(kG * k * std::tanh(kd));
  const Real T = 2 * kPi / w, c = w / k, L = 1.7 * 2 * kPi / k;
  WaveSpec spec;
  spec.type = WaveType::Regular;
  spec.height = H;
  spec.period = T;
  spec.depth = d;
  spec.absorption = true;
  PistonPaddle paddle(spec, kG);
  const Real gain = piston_height_to_stroke(kd) / w;
  const Real dt = T / 400.0;
  History out{dt, {0.0}};
  std::vector<Real> ts, back, in;
  PaddleMotion m;
  for (int n = 1; n <= 60 * 400; ++n) {
    const Real t = n * dt;
    const Real xg = m.x + dx;
    const Real eta_gauge = out.at(t - xg / c) + out.at(t + xg / c - 2 * L / c);
    paddle.absorb(t, dt, eta_gauge, dx, m.x);
    m = paddle.motion(t);
    const Real eta_in = out.at(t - 2 * L / c);
    const Real eta_out = gain * m.u + eta_in;
    out.v.push_back(eta_out);
    if (n > 50 * 400) {
      ts.push_back(t);
      back.push_back(eta_out - paddle.target_elevation(t, 0.0));
      in.push_back(eta_in);
    }
  }
  std::printf("  (T = %.3f s, saturated %.2f s, limit %.4f m, stroke %.4f m)\n", T, paddle.saturated_time(), paddle.correction_limit(), paddle.stroke());
  return amplitude(ts, back, w) / amplitude(ts, in, w);
}

}  // namespace

TEST(ActiveAbsorptionValidation, ReflectionCoefficientAgainstAFullyReflectingWall) {
  // Tolerance Kr ≤ 0.1 from issue #25, set before the run. kd range: the presets' peak
  // frequencies span kd = 0.88 (wave_absorption) to 1.45 (CLASH 103-015); 0.3–2.5 also holds the
  // JONSWAP components from about 0.5 to 1.6 fp. Depth 0.2 m, gauge 0.1 m out (half a depth,
  // absorption_gauge_offset), H = 0.02 m.
  for (Real kd : {0.3, 0.6, 0.9, 1.2, 1.45, 2.0, 2.5}) {
    const Real kr = paddle_reflection(kd, 0.2, 0.1, 0.02);
    std::printf("kd = %.2f: paddle Kr = %.4f\n", kd, kr);
    EXPECT_LE(kr, 0.1) << "kd = " << kd;
  }
}

TEST(ActiveAbsorptionValidation, IrregularFilterReflectionOverTheSpectrum) {
  // For a JONSWAP paddle the closed-loop reflection of the face at frequency f follows from the
  // filter's response H: with ρ = H / H_ideal, Kr(f) = |1 − ρ| / |1 + ρ e^{−2ikΔx}| (the residual
  // the gauge sees includes what the face sends back). Tolerances (issue #25, set before the run):
  // the spectrum's reflection coefficient sqrt(Σ Kr² S / Σ S) over f_lo..f_hi ≤ 0.1, and
  // Kr(f) ≤ 0.1 from 0.8 to 1.5 fp (about 75 % of the energy for γ = 3.3). Cases: the
  // irregular_waves preset (Tp 0.6 s, d 0.1 m, gauge 0.05 m) and the CLASH conditions (Tp 1.47
  // and 1.93 s, d 0.7 m, gauge 0.35 m); gauges half a depth out (absorption_gauge_offset).
  struct Case {
    Real tp, d, dx;
  };
  for (const Case& cs : {Case{0.6, 0.1, 0.05}, Case{1.468, 0.7, 0.35}, Case{1.929, 0.7, 0.35}}) {
    AbsorptionDesignSpec s;
    s.depth = cs.d;
    s.gauge_offset = cs.dx;
    s.f_lo = 0.5 / cs.tp;
    s.f_hi = 3.0 / cs.tp;
    s.f_peak = 1.0 / cs.tp;
    s.gamma = 3.3;
    const ActiveAbsorption a(s);
    Real num = 0.0, den = 0.0;
    for (Real r = 0.5; r <= 3.0; r += 0.01) {
      const Real f = r / cs.tp;
      const Real k = coastal::wave_number(2 * kPi * f, cs.d, kG);
      const auto rho = a.designed_response(f) / a.ideal_response(f);
      const Real kr = std::abs(1.0 - rho) / std::abs(1.0 + rho * std::exp(std::complex<Real>(0, -2 * k * cs.dx)));
      const Real sf = jonswap_shape(f, 1.0 / cs.tp, 3.3);
      num += kr * kr * sf;
      den += sf;
      if (r >= 0.8 && r <= 1.5) {
        EXPECT_LE(kr, 0.1) << "Tp = " << cs.tp << ", f/fp = " << r;
      }
    }
    const Real kr_spectrum = std::sqrt(num / den);
    std::printf("Tp = %.3f s, d = %.2f m: spectral Kr of the paddle %.4f\n", cs.tp, cs.d, kr_spectrum);
    EXPECT_LE(kr_spectrum, 0.1);
  }
}

TEST(ActiveAbsorptionValidation, MeanPaddlePositionStaysPutUnderIrregularWaves) {
  // 50 peak periods of the irregular_waves preset's sea (Hm0 0.01 m, Tp 0.6 s, d 0.1 m): the
  // gauge reads the target, a reflected sea of half its height, a 2 mm offset (20 % of Hm0: a
  // gauge bias or set-down), a level falling by 4 mm over the run (water going over a crest) and
  // 0.5 mm of noise. The paddle's mean position over the 50 periods must stay within 5 % of its
  // stroke (issue #25, set before the run). The former absorber (shallow-water gain on the raw
  // residual, 10-period leak) held a 2 mm offset at −sqrt(g/d)·2 mm·6 s ≈ −0.12 m.
  WaveSpec spec;
  spec.type = WaveType::Jonswap;
  spec.height = 0.01;
  spec.period = 0.6;
  spec.depth = 0.1;
  spec.components = 25;
  spec.absorption = true;
  PistonPaddle paddle(spec, kG);
  WaveSpec generating = spec;
  generating.absorption = false;
  const PaddleTravel travel = paddle_travel(generating, kG);
  const Real stroke = travel.back + travel.forward;
  ASSERT_GT(stroke, 0.0);
  PistonPaddle reflected_sea([&] {
    WaveSpec r = generating;
    r.height = 0.005;
    r.seed = 7;
    return r;
  }(), kG);
  const Real dx = 0.05, dt = 2e-4, t_end = 50 * spec.period;
  std::uint64_t lcg = 12345;
  Real sum_x = 0.0, sum_target = 0.0;
  long n = 0;
  PaddleMotion m;
  for (Real t = dt; t <= t_end; t += dt) {
    lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
    const Real noise = 0.0005 * (2.0 * static_cast<Real>(lcg >> 11) * 0x1.0p-53 - 1.0) * std::sqrt(3.0);
    // The reflected sea travels towards −x: its elevation at x is its "target" at −x.
    const Real eta = paddle.target_elevation(t, m.x + dx) + reflected_sea.target_elevation(t, -(m.x + dx)) +
                     0.002 - 0.004 * t / t_end + noise;
    paddle.absorb(t, dt, eta, dx, m.x);
    m = paddle.motion(t);
    sum_x += m.x;
    sum_target += paddle.target(t).x;
    ++n;
  }
  const Real mean = sum_x / n, mean_target = sum_target / n;
  std::printf("stroke %.4f m, mean position %.5f m (target alone %.5f m), correction now %.5f m, saturated %.2f s\n",
              stroke, mean, mean_target, paddle.correction_displacement(), paddle.saturated_time());
  EXPECT_LE(std::abs(mean), 0.05 * stroke);
  EXPECT_EQ(paddle.saturated_time(), 0.0);
}


// Active absorption (solver/active_absorption, PistonPaddle::absorb) against linear theory:
// the paddle's reflection coefficient against a fully reflecting wall over the presets' kd range
// and gauge offsets, in a dispersive virtual flume; the irregular-wave filter's reflection over
// the spectrum; and the paddle's mean position under irregular waves with a level offset, a
// falling level and noise. About 10 s; figures in docs/validation.md §4.
//
// Gauge offsets: the absorber measures one kernel support from the face
// (absorption_gauge_offset), dx/d = 2 h/d: 0.13 (d/dr0 = 20, h = 1.3 dr0: the seawall presets),
// 0.2 (d/dr0 = 20, h = 2 dr0: irregular_waves, and the seawalls at h = 2 dr0), 0.26 (d/dr0 = 10,
// h = 1.3 dr0: the CI-sized seawall), 0.4 (wave_absorption, d/dr0 = 10, h = 2 dr0).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <deque>

#include "coastal/linear_wave_theory.h"
#include "solver/active_absorption.h"
#include "solver/piston_near_field.h"
#include "solver/piston_paddle.h"
#include "solver/wave_spectrum.h"

using namespace overtop::solver;
namespace coastal = overtop::coastal;

namespace {

constexpr Real kG = 9.81;

// A dispersive linear flume from the face (x = 0) to a fully reflecting wall at x = L: the
// elevation as the flume's standing modes a_n cos(k_n x), k_n = nπ/L, each at its own ω_n of
// linear theory (ω² = g k tanh kd), so that every frequency travels at its own speed. The face
// moves at U(t); linearised, it is a wall at x = 0 through which the volume flux w(k) U enters,
// with w = (F(kd)/ω) c_g chosen so that each frequency leaves as the progressive wave of piston
// theory, η = (F/ω) U. The source's local (non-propagating) field stands for the face's near
// field: measured at dx/d = 0.13–0.26 for kd = 0.3–2.5 it is within 0.04 of piston theory's
// −iε (piston_near_field) in quadrature, with an in-phase part up to 0.1 at kd = 2.5, so nothing
// is added for it. A flume that sends every frequency at the wave's own speed (this test's
// earlier form) hides the loop's trouble away from the wave's frequency: half a depth out it
// passed at kd = 1.45–2.5 where this one rings.
class DispersiveFlume {
 public:
  DispersiveFlume(Real depth, Real length, Real k_max) : d_(depth), l_(length) {
    const int n_max = static_cast<int>(std::ceil(k_max * length / kPi));
    for (int n = 0; n <= n_max; ++n) {
      const Real k = n * kPi / length;
      Real w = 0.0, weight = depth;  // n = 0: the mean level, which rises by U d / L
      if (n > 0) {
        w = std::sqrt(kG * k * std::tanh(k * d_));
        const Real kd = k * d_;
        const Real transfer = kd > 20.0 ? 2.0 : piston_height_to_stroke(kd);
        const Real cg = 0.5 * (w / k) * (1.0 + (kd > 20.0 ? 0.0 : 2.0 * kd / std::sinh(2.0 * kd)));
        weight = transfer / w * cg;
      }
      k_.push_back(k);
      w_.push_back(w);
      source_.push_back(weight * (n == 0 ? 1.0 : 2.0) / length);
    }
    a_.assign(k_.size(), 0.0);
    v_.assign(k_.size(), 0.0);
  }
  // One step of dt with the face at velocity u: a' = v + s_n U, v' = −ω² a, exact for U held.
  void step(Real dt, Real u) {
    for (std::size_t n = 0; n < k_.size(); ++n) {
      const Real s = source_[n] * u;
      if (w_[n] == 0.0) {
        a_[n] += s * dt;
        continue;
      }
      const Real vt = v_[n] + s, c = std::cos(w_[n] * dt), sn = std::sin(w_[n] * dt);
      const Real a = a_[n] * c + vt / w_[n] * sn;
      v_[n] = -a_[n] * w_[n] * sn + vt * c - s;
      a_[n] = a;
    }
  }
  Real elevation(Real x) const {
    Real eta = 0.0;
    for (std::size_t n = 0; n < k_.size(); ++n) eta += a_[n] * std::cos(k_[n] * x);
    return eta;
  }

 private:
  Real d_, l_;
  std::vector<Real> k_, w_, source_, a_, v_;
};

// Complex amplitude (e^{iωt} convention) of the component at ω in y(t) (least squares).
std::complex<Real> phasor(const std::vector<Real>& t, const std::vector<Real>& y, Real w) {
  Real cc = 0, ss = 0, cs = 0, yc = 0, ys = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Real c = std::cos(w * t[i]), s = std::sin(w * t[i]);
    cc += c * c, ss += s * s, cs += c * s, yc += y[i] * c, ys += y[i] * s;
  }
  const Real det = cc * ss - cs * cs;
  const Real a = (yc * ss - ys * cs) / det, b = (ys * cc - yc * cs) / det;
  return {a, -b};  // a cos ωt + b sin ωt = Re((a − ib) e^{iωt})
}

// The paddle's reflection coefficient for regular waves of period T in depth d, gauge dx in front
// of the face, end wall 1.7 wavelengths away, in the dispersive flume: in the steady state (last
// 10 of 60 periods) two gauges in mid-flume separate the wave going to the wall, A_out e^{−ikx},
// from the one coming back, A_in e^{ikx}; the face's reflection is what leaves it beyond the
// target, |A_out − A_target| / |A_in|.
Real paddle_reflection(Real kd, Real d, Real dx, Real H, bool absorb = true) {
  const Real k = kd / d;
  const Real w = std::sqrt(kG * k * std::tanh(kd));
  const Real T = 2 * kPi / w, lambda = 2 * kPi / k, L = 1.7 * lambda;
  WaveSpec spec;
  spec.type = WaveType::Regular;
  spec.height = H;
  spec.period = T;
  spec.depth = d;
  spec.absorption = true;
  PistonPaddle paddle(spec, kG);
  const Real dt = T / 400.0;
  // Modes up to 12 times the wave's frequency (deep water: k ∝ ω²), past what the filter passes.
  DispersiveFlume flume(d, L, std::max(12.0 * k, 144.0 * w * w / kG));
  const Real x1 = 0.5 * L, x2 = 0.5 * L + 0.2 * lambda;
  std::vector<Real> ts, g1, g2, target;
  PaddleMotion m;
  for (int n = 1; n <= 60 * 400; ++n) {
    const Real t = n * dt;
    const Real eta_gauge = flume.elevation(m.x + dx);
    if (absorb) paddle.absorb(t, dt, eta_gauge, dx, m.x);
    m = paddle.motion(t - 0.5 * dt);  // the face's velocity over (t − dt, t]
    flume.step(dt, m.u);
    m = paddle.motion(t);
    if (n > 50 * 400) {
      ts.push_back(t);
      g1.push_back(flume.elevation(x1));
      g2.push_back(flume.elevation(x2));
      target.push_back(paddle.target_elevation(t, 0.0));
    }
  }
  const std::complex<Real> p1 = phasor(ts, g1, w), p2 = phasor(ts, g2, w);
  // p_j = A_out e^{−ikx_j} + A_in e^{ikx_j}, referred to x = 0.
  const std::complex<Real> e1(std::cos(k * x1), std::sin(k * x1)), e2(std::cos(k * x2), std::sin(k * x2));
  const std::complex<Real> det = std::conj(e1) * e2 - e1 * std::conj(e2);
  const std::complex<Real> a_out = (p1 * e2 - p2 * e1) / det, a_in = (std::conj(e1) * p2 - std::conj(e2) * p1) / det;
  const std::complex<Real> a_target = phasor(ts, target, w);
  std::printf("  (T = %.3f s, |A_out| %.5f, |A_in| %.5f, target %.5f, saturated %.2f s)\n", T, std::abs(a_out),
              std::abs(a_in), std::abs(a_target), paddle.saturated_time());
  return std::abs(a_out - a_target) / std::abs(a_in);
}

}  // namespace

TEST(ActiveAbsorptionValidation, DispersiveFlumeSendsThePistonWave) {
  // The flume itself (not the absorber): a still-standing absorber-free face in a flume 30
  // wavelengths long, read 2 wavelengths out before anything comes back, carries the target's
  // H/2 with its phase within 1 % (tolerance set before the run).
  for (Real kd : {0.3, 1.2, 2.5}) {
    const Real d = 0.2, k = kd / d, w = std::sqrt(kG * k * std::tanh(kd)), T = 2 * kPi / w, lambda = 2 * kPi / k;
    WaveSpec spec;
    spec.type = WaveType::Regular;
    spec.height = 0.02;
    spec.period = T;
    spec.depth = d;
    spec.ramp_time = T;
    const PistonPaddle paddle(spec, kG);
    DispersiveFlume flume(d, 30 * lambda, std::max(12.0 * k, 144.0 * w * w / kG));
    const Real dt = T / 400;
    std::vector<Real> ts, g, target;
    for (int n = 1; n <= 12 * 400; ++n) {
      const Real t = n * dt;
      flume.step(dt, paddle.motion(t - 0.5 * dt).u);
      if (n > 8 * 400) {
        ts.push_back(t);
        g.push_back(flume.elevation(2 * lambda));
        target.push_back(paddle.target_elevation(t, 2 * lambda));
      }
    }
    const auto ratio = phasor(ts, g, w) / phasor(ts, target, w);
    std::printf("kd = %.2f: flume / piston theory 2 wavelengths out %.4f%+.4fi\n", kd, ratio.real(), ratio.imag());
    EXPECT_LT(std::abs(ratio - 1.0), 0.01) << "kd = " << kd;
  }
}

TEST(ActiveAbsorptionValidation, ReflectionCoefficientAgainstAFullyReflectingWall) {
  // Tolerance Kr ≤ 0.1 from issue #25, set before the run. kd range: the presets' peak
  // frequencies span kd = 0.88 (wave_absorption) to 1.45 (CLASH 103-015); 0.3–2.5 also holds the
  // JONSWAP components from about 0.5 to 1.6 fp. Depth 0.2 m, H = 0.02 m, gauge offsets of the
  // presets (above). Half a depth out (the former offset) is printed for comparison only.
  for (Real dx_over_d : {0.13, 0.2, 0.26, 0.4, 0.5}) {
    for (Real kd : {0.3, 0.6, 0.9, 1.2, 1.45, 2.0, 2.5}) {
      const Real kr = paddle_reflection(kd, 0.2, dx_over_d * 0.2, 0.02);
      std::printf("dx/d = %.2f, kd = %.2f: paddle Kr = %.4f\n", dx_over_d, kd, kr);
      if (dx_over_d < 0.45) {
        EXPECT_LE(kr, 0.1) << "dx/d = " << dx_over_d << ", kd = " << kd;
      }
    }
  }
}

TEST(ActiveAbsorptionValidation, IrregularFilterReflectionOverTheSpectrum) {
  // For a JONSWAP paddle the closed-loop reflection of the face at frequency f follows from the
  // filter's response H: the gauge reads the face's own correction wave C (e^{−ikΔx} − iε) and the
  // incoming wave with its reflection off the face, R (e^{ikΔx} + e^{−ikΔx}); with ρ = H / H_ideal,
  // E = e^{−ikΔx} − iε, D = e^{ikΔx} + iε, Kr(f) = |1 − ρ| / |1 + ρ E/D| (ε: piston_near_field).
  // Tolerances (issue #25, set before the run): the spectrum's reflection coefficient
  // sqrt(Σ Kr² S / Σ S) over f_lo..f_hi ≤ 0.1, and Kr(f) ≤ 0.1 from 0.8 to 1.5 fp (about 75 % of
  // the energy for γ = 3.3). Cases: the irregular_waves preset (Tp 0.6 s, d 0.1 m) and the CLASH
  // conditions (Tp 1.47 and 1.93 s, d 0.7 m), gauges at dx/d = 0.13 and 0.2 (checked) and 0.26
  // (printed: there kΔx + ε reaches π/2, where the gauge stands at a node of the incoming wave
  // and its reflection off the face and cannot see it, at about 2 fp for d = 0.7 m).
  struct Case {
    Real tp, d, dx;
  };
  for (const Case& cs : {Case{0.6, 0.1, 0.013}, Case{1.468, 0.7, 0.091}, Case{1.929, 0.7, 0.091},
                         Case{0.6, 0.1, 0.02}, Case{1.468, 0.7, 0.14}, Case{1.929, 0.7, 0.14},
                         Case{0.6, 0.1, 0.026}, Case{1.468, 0.7, 0.182}, Case{1.929, 0.7, 0.182}}) {
    const bool checked = cs.dx / cs.d < 0.25;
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
      const Real eps = piston_near_field(2 * kPi * f, cs.d, cs.dx, kG);
      const std::complex<Real> e = std::exp(std::complex<Real>(0, -k * cs.dx)) - std::complex<Real>(0, eps);
      const std::complex<Real> dd = std::exp(std::complex<Real>(0, k * cs.dx)) + std::complex<Real>(0, eps);
      const Real kr = std::abs(1.0 - rho) / std::abs(1.0 + rho * e / dd);
      const Real sf = jonswap_shape(f, 1.0 / cs.tp, 3.3);
      num += kr * kr * sf;
      den += sf;
      if (checked && r >= 0.8 && r <= 1.5) {
        EXPECT_LE(kr, 0.1) << "Tp = " << cs.tp << ", dx/d = " << cs.dx / cs.d << ", f/fp = " << r;
      }
    }
    const Real kr_spectrum = std::sqrt(num / den);
    std::printf("Tp = %.3f s, d = %.2f m, dx/d = %.2f: spectral Kr of the paddle %.4f%s\n", cs.tp, cs.d, cs.dx / cs.d,
                kr_spectrum, checked ? "" : " (not checked)");
    if (checked) {
      EXPECT_LE(kr_spectrum, 0.1) << "Tp = " << cs.tp << ", dx/d = " << cs.dx / cs.d;
    }
  }
}

TEST(ActiveAbsorptionValidation, MeanPaddlePositionStaysPutUnderIrregularWaves) {
  // 50 peak periods of the irregular_waves preset's sea (Hm0 0.01 m, Tp 0.6 s, d 0.1 m): the
  // gauge reads the target, a reflected sea of half its height, a 2 mm offset (20 % of Hm0: a
  // gauge bias or set-down), a level falling by 4 mm over the run (water going over a crest) and
  // 0.5 mm of noise. The paddle's mean position over the 50 periods must stay within 5 % of its
  // stroke (issue #25, set before the run). The former absorber (shallow-water gain on the raw
  // residual, 10-period leak) held a 2 mm offset at −sqrt(g/d)·2 mm·6 s ≈ −0.12 m. Gauge one
  // support out as in the preset (dx = 0.02 m, h = 2 dr0, dr0 = 5 mm); the stroke is the target's
  // excursion range (paddle_travel without absorption).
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
  const Real dx = 0.02, dt = 2e-4, t_end = 50 * spec.period;
  std::uint64_t lcg = 12345;
  Real sum_x = 0.0, sum_target = 0.0;
  long n = 0;
  PaddleMotion m;
  for (Real t = dt; t <= t_end; t += dt) {
    lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
    const Real noise = 0.0005 * (2.0 * static_cast<Real>(lcg >> 11) * 0x1.0p-53 - 1.0) * std::sqrt(3.0);
    // The reflected sea travels towards −x: its elevation at x is its "target" at −x.
    const Real eta = paddle.target_elevation(t, m.x + dx) + paddle.target_near_field(t, dx) + reflected_sea.target_elevation(t, -(m.x + dx)) +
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


// Wavemaker at full size (validation label, not CI): regular waves over the whole 1.6 m flume,
// height within 10 % at 2.5 d and 2 L from the paddle and wavelength within 3 %; JONSWAP Hm0 and
// Tp at a gauge within 10 %. Tolerances from the wavemaker issue (#10), fixed before any result
// was seen.
#include <cmath>
#include <complex>

#include "solver/piston_paddle.h"
#include "solver/wave_spectrum.h"
#include "tests/support/run_support.h"

using namespace overtop::test;

namespace {

constexpr double kDepth = 0.1, kG = 9.81;

std::complex<double> harmonic(const Table& g, double period, double t0, int periods) {
  const auto& t = g["t [s]"];
  const auto& eta = g["eta [m]"];
  const double w = 2.0 * M_PI / period, t1 = t0 + periods * period;
  std::complex<double> sum = 0.0;
  double span = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i - 1] < t0 || t[i] > t1) continue;
    const double dt = t[i] - t[i - 1];
    sum += 0.5 * dt * (eta[i] * std::polar(1.0, -w * t[i]) + eta[i - 1] * std::polar(1.0, -w * t[i - 1]));
    span += dt;
  }
  return 2.0 * sum / span;
}

}  // namespace

TEST(WavesValidation, RegularWavesOverTwoWavelengths) {
  const double T = 0.55, H = 0.01;
  const auto dir = run_preset("regular_waves.json", {"output.fps=50"}, "validation_regular");
  const double L = overtop::solver::wavelength(T, kDepth, kG);
  const double k = 2.0 * M_PI / L;
  const double cg = 0.5 * L / T * (1.0 + 2.0 * k * kDepth / std::sinh(2.0 * k * kDepth));
  auto start = [&](double x) { return T + x / cg + 0.25 * T; };
  const double t0 = start(0.85);
  std::complex<double> a1, a4;
  for (const auto& [name, x] : {std::pair<std::string, double>{"g1", 0.25}, {"g4", 0.85}}) {
    const Table g = read_csv(dir / "probes" / (name + ".csv"));
    const std::complex<double> a = harmonic(g, T, t0, 2);
    (name == "g1" ? a1 : a4) = a;
    std::printf("validation regular: %s height %.5f m (target %.5f m)\n", name.c_str(), 2.0 * std::abs(a), H);
    EXPECT_NEAR(2.0 * std::abs(a), H, 0.10 * H) << name;
  }
  double phase = std::arg(a1 / a4);
  const double dx = 0.6;
  while (phase < k * dx - M_PI) phase += 2.0 * M_PI;
  while (phase > k * dx + M_PI) phase -= 2.0 * M_PI;
  std::printf("validation regular: wavelength %.4f m, linear %.4f m\n", 2.0 * M_PI * dx / phase, L);
  EXPECT_NEAR(2.0 * M_PI * dx / phase, L, 0.03 * L);
}

TEST(WavesValidation, JonswapHm0AndTpAtAGauge) {
  const double hm0 = 0.01, tp = 0.6;
  const auto dir = run_preset("irregular_waves.json", {"output.fps=50"}, "validation_jonswap");
  const Table g = read_csv(dir / "probes" / "g2.csv");
  // One repeat period of the synthesised sea (components on multiples of fp/10), after the
  // two-period ramp and the travel to the gauge at the group speed of the shortest waves kept.
  const double repeat = 10.0 * tp;
  const double t0 = 2.0 * tp + 3.0;
  const auto est = overtop::solver::estimate_spectrum(g["t [s]"], g["eta [m]"], t0, repeat, 1024, 3.0 / tp);
  std::printf("validation jonswap: Hm0 %.5f m (target %.5f), Tp %.3f s (target %.3f)\n", est.hm0, hm0, est.tp,
              tp);
  EXPECT_NEAR(est.hm0, hm0, 0.10 * hm0);
  EXPECT_NEAR(est.tp, tp, 0.10 * tp);
}

// Regular waves from the piston paddle on a flat bed (d/dr0 = 20): wave height within 10 % of
// the target at gauges 2.5 depths and 1.3 wavelengths from the paddle, and the wavelength from
// the phase lag between them within 3 % of linear dispersion. Tolerances from the wavemaker issue
// (#10), fixed before any result was seen. CI size: the flume is cut to 1.3 m with the damping
// zone over its last 1.5 L; the gauge 2 L away is read by the validation label at full length.
#include <cmath>
#include <complex>

#include "solver/piston_paddle.h"
#include "tests/support/run_support.h"

using namespace overtop::test;

namespace {

constexpr double kH = 0.01, kT = 0.55, kDepth = 0.1, kG = 9.81;

// Complex amplitude of the f = 1/T harmonic of η over [t0, t0 + n T] (trapezoid rule on the
// record's own instants). Its modulus is the wave amplitude; SPH gauge noise of a fraction of
// dr0 averages out, where a crest-to-trough reading would pick the noise's extremes.
std::complex<double> harmonic(const Table& g, double t0, int periods) {
  const auto& t = g["t [s]"];
  const auto& eta = g["eta [m]"];
  const double w = 2.0 * M_PI / kT, t1 = t0 + periods * kT;
  std::complex<double> sum = 0.0;
  double mean = 0.0, span = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i - 1] < t0 || t[i] > t1) continue;
    const double dt = t[i] - t[i - 1];
    mean += 0.5 * (eta[i] + eta[i - 1]) * dt;
    sum += 0.5 * dt * (eta[i] * std::polar(1.0, -w * t[i]) + eta[i - 1] * std::polar(1.0, -w * t[i - 1]));
    span += dt;
  }
  return 2.0 * sum / span;
}

}  // namespace

TEST(WavesRegular, HeightAndWavelengthMatchLinearTheory) {
  const auto dir = run_preset("regular_waves.json",
                              {"duration=2.9", "output.fps=50", "domain.max=[1.35, 0.25]",
                               "walls.0.points=[[0, 0], [1.3, 0], [1.3, 0.25]]", "fluid.0.box.max=[1.3, 0.1]",
                               "damping_zone.from_x=0.65", "damping_zone.to_x=1.3", "probes.5.x=1.2"},
                              "waves_regular");
  const double L = overtop::solver::wavelength(kT, kDepth, kG);
  const double cg = 0.5 * L / kT * (1.0 + 2.0 * 2.0 * M_PI / L * kDepth / std::sinh(4.0 * M_PI / L * kDepth));

  // Each gauge is read over the two periods after the end of the one-period ramp has reached it.
  auto window_start = [&](double x) { return kT + x / cg + 0.25 * kT; };
  for (const auto& [name, x] : {std::pair<std::string, double>{"g1", 0.25}, {"g3", 0.55}}) {
    const Table g = read_csv(dir / "probes" / (name + ".csv"));
    const double H = 2.0 * std::abs(harmonic(g, window_start(x), 2));
    std::printf("regular waves: %s (x = %.2f m) height %.5f m, target %.5f m (%+.1f %%)\n", name.c_str(), x,
                H, kH, 100.0 * (H / kH - 1.0));
    EXPECT_NEAR(H, kH, 0.10 * kH) << name;
  }

  // Phase lag between g1 (0.25 m) and g3 (0.55 m) over the same two periods.
  const Table g1 = read_csv(dir / "probes" / "g1.csv"), g3 = read_csv(dir / "probes" / "g3.csv");
  const double t0 = window_start(0.55);
  const double lag = std::arg(harmonic(g1, t0, 2) / harmonic(g3, t0, 2));  // k Δx modulo 2π
  const double dx = 0.3;
  // Δx is 0.7 L: take the branch of k Δx nearest linear theory.
  double phase = lag;
  while (phase < 2.0 * M_PI * dx / L - M_PI) phase += 2.0 * M_PI;
  while (phase > 2.0 * M_PI * dx / L + M_PI) phase -= 2.0 * M_PI;
  const double measured_L = 2.0 * M_PI * dx / phase;
  std::printf("regular waves: wavelength %.4f m, linear theory %.4f m (%+.1f %%)\n", measured_L, L,
              100.0 * (measured_L / L - 1.0));
  EXPECT_NEAR(measured_L, L, 0.03 * L);

  const auto summary = read_json(dir / "summary.json");
  std::printf("regular waves: Mansard & Funke incident %.5f m, reflection coefficient %.3f\n",
              summary["metrics"]["reflection"]["incident_height_m"].get<double>(),
              summary["metrics"]["reflection"]["reflection_coefficient"].get<double>());
}

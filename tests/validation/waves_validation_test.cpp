// Wavemaker at full size (validation label, not CI): regular waves over the whole 1.6 m flume,
// height within 10 % at 2.5 d, 5.5 d and 2 L from the paddle and wavelength from the phase lag
// within 3 %; JONSWAP Hm0 and Tp at a gauge within 10 %. Tolerances from the wavemaker issue
// (#10), fixed before any result was seen.
#include <cmath>
#include <numbers>

#include "coastal/linear_wave_theory.h"
#include "solver/wave_spectrum.h"
#include "tests/support/wave_records.h"

using namespace overtop::test;

namespace {

constexpr double kDepth = 0.1, kG = 9.81;

}  // namespace

// d/dr0 = 20, h = 2 dr0 (the preset as shipped). Not CI-sized: the flume must hold the gauges up
// to 2 L and a damping zone of 1.5 L, about 7 000 particles for 3.6 s, several minutes on one core.
TEST(WavesValidation, RegularWavesOverTwoWavelengths) {
  const double T = 0.55, H = 0.01;
  const auto dir = run_preset("regular_waves.json", {"output.fps=50"}, "validation_regular");
  const double L = overtop::coastal::wavelength(T, kDepth, kG);
  const double cg = overtop::coastal::group_velocity(2.0 * std::numbers::pi / T, kDepth, kG);
  // Every gauge is read over the same two periods, once the end of the one-period ramp has
  // reached the farthest (at the group velocity) and a quarter period more.
  const double t0 = T + 0.85 / cg + 0.25 * T, t1 = t0 + 2.0 * T;
  std::map<std::string, std::complex<double>> z;
  for (const auto& [name, x] : {std::pair<std::string, double>{"g1", 0.25}, {"g3", 0.55}, {"g4", 0.85}}) {
    z[name] = harmonic(read_csv(dir / "probes" / (name + ".csv")), T, t0, t1);
    const double h = 2.0 * std::abs(z[name]);
    std::printf("validation regular: %s (x = %.2f m = %.1f d = %.2f L) height %.5f m, target %.5f m (%+.1f %%)\n",
                name.c_str(), x, x / kDepth, x / L, h, H, 100.0 * (h / H - 1.0));
    EXPECT_NEAR(h, H, 0.10 * H) << name;
  }
  for (const auto& [far, dx] : {std::pair<std::string, double>{"g3", 0.3}, {"g4", 0.6}}) {
    const double measured = wavelength_from_phase_lag(z["g1"], z[far], dx, L);
    std::printf("validation regular: wavelength g1-%s %.4f m, linear %.4f m (%+.1f %%)\n", far.c_str(), measured,
                L, 100.0 * (measured / L - 1.0));
    EXPECT_NEAR(measured, L, 0.03 * L) << far;
  }
}

// At dr0 = 0.1/28 m (d/dr0 = 28, Hm0/dr0 = 2.8), finer than the preset's 5 mm: there the short
// components lose height on the way to the gauge and Hm0 reads 12.5 % low (tests/validation/
// README.md). 28 whole rows fill the 0.1 m depth, so the water stands at the paddle's design depth.
TEST(WavesValidation, JonswapHm0AndTpAtAGauge) {
  const double hm0 = 0.01, tp = 0.6;
  const auto dir =
      run_preset("irregular_waves.json", {"dr0=0.0035714285714285718", "output.fps=50"}, "validation_jonswap");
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

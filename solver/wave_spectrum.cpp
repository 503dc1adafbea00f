#include "wave_spectrum.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace overtop::solver {

Real jonswap_shape(Real f, Real fp, Real gamma) {
  if (f <= 0.0) return 0.0;
  const Real sigma = f <= fp ? 0.07 : 0.09;
  const Real r = std::exp(-(f - fp) * (f - fp) / (2.0 * sigma * sigma * fp * fp));
  return std::pow(f, -5.0) * std::exp(-1.25 * std::pow(fp / f, 4.0)) * std::pow(gamma, r);
}

std::vector<WaveComponent> jonswap_components(Real hm0, Real tp, Real gamma, int components,
                                              Real f_min_over_fp, Real f_max_over_fp, std::uint64_t seed,
                                              WaveSynthesis synthesis) {
  std::vector<WaveComponent> out;
  if (!(hm0 > 0.0 && tp > 0.0 && components > 0 && f_max_over_fp > f_min_over_fp)) return out;
  const Real fp = 1.0 / tp;
  const int per_fp = std::max(1, static_cast<int>(std::lround(components / (f_max_over_fp - f_min_over_fp))));
  const Real df = fp / per_fp;
  const int first = std::max(1, static_cast<int>(std::lround(f_min_over_fp * per_fp)));
  const int last = static_cast<int>(std::lround(f_max_over_fp * per_fp));
  std::mt19937_64 rng(seed);
  Real m0 = 0.0;
  for (int n = first; n <= last; ++n) {
    WaveComponent c;
    c.frequency = n * df;
    c.amplitude = std::sqrt(2.0 * jonswap_shape(c.frequency, fp, gamma) * df);
    // 53 random bits to [0, 1): the same on every platform, unlike uniform_real_distribution.
    c.phase = 2.0 * kPi * static_cast<Real>(rng() >> 11) * 0x1.0p-53;
    // The scale below comes from the expected amplitudes, so a random record keeps its own Hm0.
    m0 += 0.5 * c.amplitude * c.amplitude;
    if (synthesis == WaveSynthesis::RandomAmplitude) {
      const Real u = (static_cast<Real>(rng() >> 11) + 0.5) * 0x1.0p-53;  // (0, 1): −ln u is finite
      c.amplitude *= std::sqrt(-std::log(u));
    }
    out.push_back(c);
  }
  const Real scale = m0 > 0.0 ? hm0 / (4.0 * std::sqrt(m0)) : 0.0;
  for (WaveComponent& c : out) c.amplitude *= scale;
  return out;
}

SpectralEstimate estimate_spectrum(const std::vector<Real>& t, const std::vector<Real>& eta, Real t0,
                                   Real length, int samples, Real f_max) {
  SpectralEstimate est;
  if (t.size() < 2 || samples < 4 || !(length > 0.0)) return est;
  std::vector<Real> y(static_cast<std::size_t>(samples));
  const Real dt = length / samples;
  std::size_t k = 0;
  Real mean = 0.0;
  for (int s = 0; s < samples; ++s) {
    const Real ts = t0 + s * dt;
    while (k + 2 < t.size() && t[k + 1] < ts) ++k;
    const Real w = std::clamp((ts - t[k]) / (t[k + 1] - t[k]), 0.0, 1.0);
    y[static_cast<std::size_t>(s)] = eta[k] + w * (eta[k + 1] - eta[k]);
    mean += y[static_cast<std::size_t>(s)];
  }
  mean /= samples;
  const int m_max = std::min(samples / 2 - 1, static_cast<int>(std::floor(f_max * length)));
  Real best = -1.0;
  for (int m = 1; m <= m_max; ++m) {
    Real re = 0.0, im = 0.0;
    for (int s = 0; s < samples; ++s) {
      const Real phase = 2.0 * kPi * m * s / samples;
      re += (y[static_cast<std::size_t>(s)] - mean) * std::cos(phase);
      im -= (y[static_cast<std::size_t>(s)] - mean) * std::sin(phase);
    }
    // Amplitude of the cosine at f = m / length is 2|Y|/N; its variance is half its square.
    const Real amp2 = 4.0 * (re * re + im * im) / (static_cast<Real>(samples) * samples);
    est.m0 += 0.5 * amp2;
    if (amp2 > best) {
      best = amp2;
      est.tp = length / m;
    }
  }
  est.hm0 = 4.0 * std::sqrt(est.m0);
  return est;
}

}  // namespace overtop::solver

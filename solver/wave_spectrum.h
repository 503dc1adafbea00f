#pragma once
// JONSWAP spectrum and its first-order synthesis into wave components (seeded random phases,
// deterministic or random amplitudes), plus the spectral estimate of Hm0 and Tp from a gauge record.
#include <cstdint>
#include <vector>

#include "spec.h"
#include "types.h"

namespace overtop::solver {

/// One linear wave component: η = amplitude · cos(2π f t + phase).
struct WaveComponent {
  Real frequency = 0.0;  // Hz
  Real amplitude = 0.0;  // m
  Real phase = 0.0;      // rad
};

/// JONSWAP spectral shape (Hasselmann et al. 1973; Goda 2010 §2.3) without its scale:
/// f⁻⁵ exp(−5/4 (fp/f)⁴) γ^exp(−(f − fp)²/(2 σ² fp²)), σ = 0.07 for f ≤ fp, 0.09 above (1/Hz⁵).
Real jonswap_shape(Real f, Real fp, Real gamma);

/// Components on the frequencies n·Δf, Δf = fp/K (K = round(components / (f_max − f_min)·fp)),
/// between f_min and f_max; phases uniform in [0, 2π) from a 64-bit Mersenne Twister seeded with
/// `seed` (bits taken directly, so the phases are the same with every standard library). The
/// signal repeats after 1/Δf. Deterministic: amplitudes √(2 S Δf) scaled so that 4 √m0 = hm0
/// exactly. Random amplitude (Tucker, Challenor & Carter 1984): each of those amplitudes times
/// √E, E exponential with mean 1 from the same generator (drawn after the component's phase), so
/// a is Rayleigh with E[a²] = 2 S Δf and the *expected* 4 √m0 is hm0 (a record's own Hm0 varies
/// with the seed). The deterministic synthesis draws no amplitudes, so its phases are unchanged.
std::vector<WaveComponent> jonswap_components(Real hm0, Real tp, Real gamma, int components,
                                              Real f_min_over_fp, Real f_max_over_fp, std::uint64_t seed,
                                              WaveSynthesis synthesis = WaveSynthesis::Deterministic);

/// Spectral wave height and peak period of a record.
struct SpectralEstimate {
  Real hm0 = 0.0;  // m, 4 √m0
  Real tp = 0.0;   // s, 1 / frequency of the largest periodogram ordinate
  Real m0 = 0.0;   // m²
};

/// Periodogram of η(t) over [t0, t0 + length] (mean removed, resampled uniformly at `samples`
/// points by linear interpolation; t ascending). Frequencies are the multiples of 1/length, so a
/// record one repeat period long resolves every synthesised component exactly.
SpectralEstimate estimate_spectrum(const std::vector<Real>& t, const std::vector<Real>& eta, Real t0,
                                   Real length, int samples, Real f_max);

}  // namespace overtop::solver

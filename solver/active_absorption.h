#pragma once
// Active absorption at a piston wavemaker: from the reflected part of the elevation measured a
// distance in front of the face, the correction of the paddle velocity that cancels it, per
// frequency from linear theory. PistonPaddle feeds it once per step and adds its output to the
// generating motion.
#include <array>
#include <complex>
#include <vector>

#include "state_archive.h"
#include "types.h"

namespace overtop::solver {

struct AbsorptionDesignSpec {
  Real depth = 0.0;          // m, still-water depth at the paddle
  Real g = 9.81;             // m/s²
  Real gauge_offset = 0.0;   // m, from the face to where the elevation is measured
  Real f_lo = 0.0, f_hi = 0.0;  // Hz, the band the filter is fitted over
  Real f_peak = 0.0;            // Hz, the wave's frequency or the spectrum's peak
  Real gamma = 0.0;             // JONSWAP peak enhancement of the sea (0: regular waves at f_peak)
};

/// The absorber as a digital filter (Schäffer & Klopman 2000, §3, piston): for a reflected wave of
/// angular frequency ω measured at the gauge, the face needs ΔU = −(ω / F(kd)) e^{−i k Δx} η_R
/// (F = H/S, the Biésel transfer function; e^{−i k Δx} the wave's travel from the gauge to the
/// face at its own phase speed). In shallow water this is the familiar ΔU = −sqrt(g/d) η_R, which
/// is 10–15 % off at kd ≈ 1: so the filter is fitted to the exact response over the spectrum.
///
/// Signal chain, on a fixed grid of samples τ_s apart (a few hundred steps of the SPH):
///   1. the residual is box-averaged over each sample interval (anti-aliasing, SPH noise);
///   2. a running mean (time constant 4/f_lo) is subtracted, then a slower one (5×): a level offset
///      (set-down, gauge bias) or a level falling steadily (water going over a crest) is not a
///      reflected wave and must not move the paddle;
///   2b. a first-order low-pass at 2 f_peak, so that the face does not answer SPH noise and short
///      waves, for which the filter's phase is wrong (the loop through the gauge would ring);
///   3. a short causal FIR filter placed at the wave's travel time: for regular waves two taps,
///      exact (gain and delay of linear theory, less what steps 1, 2 and 4 do) at the wave's
///      frequency whatever kd; for JONSWAP waves four taps fitted over the spectrum, weighted by
///      √S, so that gain and delay follow linear theory across the peak;
///   4. its output is the velocity one sample ahead, interpolated linearly between samples.
/// The wave's travel time from gauge to face (≥ the 1.5 τ_s that steps 1 and 4 cost) is what
/// makes a causal filter possible.
class ActiveAbsorption {
 public:
  explicit ActiveAbsorption(const AbsorptionDesignSpec& spec);

  /// The residual η_measured − η_target (m) held over (t − dt, t] (s).
  void add(Real t, Real dt, Real residual);
  /// Correction velocity ΔU (m/s) at time t (piecewise linear between samples; 0 before any).
  Real velocity(Real t) const;

  /// ΔU/η_R of the ideal absorber at frequency f (Hz) (complex, e^{iωt} convention).
  std::complex<Real> ideal_response(Real f) const;
  /// What the filter chain (steps 1–4, fundamental component) does at frequency f.
  std::complex<Real> designed_response(Real f) const;

  Real sample_interval() const { return tau_; }

  /// The run-time state (samples, running means, delay line): what add() carries between steps.
  /// restore_state expects an absorber built from the same design.
  void save_state(StateWriter& w) const;
  void restore_state(StateReader& r);
  int taps() const { return static_cast<int>(h_.size()); }

 private:
  std::complex<Real> chain_factor(Real f) const;  // steps 1, 2 and 4
  std::complex<Real> high_pass(Real f, Real alpha) const;  // one running-mean removal

  AbsorptionDesignSpec spec_;
  Real tau_ = 0.0;      // s, sample interval
  Real alpha_ = 0.0;    // running-mean update weight per sample
  Real beta_ = 0.0;     // low-pass update weight per sample
  Real alpha_slow_ = 0.0;  // the second, slower running mean
  std::vector<Real> h_;  // FIR taps, h_[j] multiplies the sample j intervals back
  // Run-time state.
  long next_sample_ = 1;   // index of the sample interval being accumulated: ((n−1)τ, nτ]
  Real accumulated_ = 0.0; // ∫ residual dt over the current interval
  Real mean_ = 0.0, mean_slow_ = 0.0;
  std::array<Real, 1> smooth_{};  // the low-pass stages (kLowPassStages)
  bool mean_started_ = false;
  std::vector<Real> ring_;  // high-passed samples, newest at ring_[head_]
  std::size_t head_ = 0;
  long samples_ = 0;
  Real y_prev_ = 0.0, y_last_ = 0.0;  // outputs for the instants nτ and (n+1)τ
};

}  // namespace overtop::solver

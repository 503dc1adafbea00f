#include "active_absorption.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "coastal/linear_wave_theory.h"
#include "piston_near_field.h"
#include "piston_paddle.h"
#include "wave_spectrum.h"

namespace overtop::solver {

namespace {

using Complex = std::complex<Real>;

Real sinc(Real x) { return std::abs(x) < 1e-8 ? 1.0 : std::sin(x) / x; }

// Samples per period of the highest frequency generated; 12 keeps the box average and the linear
// interpolation within 3 % in amplitude there (both divided out at the peak anyway).
constexpr Real kSamplesPerShortestPeriod = 12.0;
// Time constant of the running mean in periods of f_lo (τ_m = 0.6 s for Tp = 0.6 s). The paddle's
// position is the integral of ΔU, so a level offset A moves it by about G A τ_m before the mean
// catches up (G ≈ sqrt(g/d), 10 s⁻¹ at d = 0.1 m): 4 periods held a 2 mm offset at several mm and
// saturated the correction; half a period keeps the mean position over 50 Tp at 0.2 mm
// (tests/validation/active_absorption_validation_test.cpp). Its phase lead, 0.3 rad at fp, is
// divided out at the peak (regular waves) or fitted over the band (JONSWAP).
constexpr Real kMeanPeriodsOfFlo = 0.5;
// A second, slower running mean (kSlowMeanFactor τ_m) removes what the first leaves of a level
// that falls steadily (β τ_m for a rate β, which would hold the paddle off its mean by
// G β τ_m τ_drift), and makes the position's response to a level step return to zero. Below
// f ≈ 1/(2π τ_m) the two stages lead by more than 90°: there the face reflects as much as a
// wall, or a little more (passive above 0.5 f_lo).
constexpr Real kSlowMeanFactor = 2.0;
// Taps of the irregular-wave filter, around the delay at the peak. Tried first: a long filter
// fitted over the whole band; with the short delay the gauge gives, a causal filter cannot follow
// ω/F and e^{−ikΔx} over a wide band without large errors and a phase past 90° out of band
// (Kr up to 2–4 there). Four taps fit gain, delay and their slopes where the energy is, and stay
// a smooth, passive response elsewhere.
constexpr int kIrregularTaps = 4;
// Corner of the first-order low-pass, in peak frequencies. Without it the taps' gain stays near
// the ideal's at high frequency, where the phase is wrong, and the loop through the gauge (the
// face's own outgoing wave is measured too) rings (closed-loop Kr up to 10 at 2–4 fp). Its lag at
// the peak, atan(1/2), is divided out by the taps.
constexpr Real kLowPassOverPeak = 2.0;
constexpr int kLowPassStages = 1;

}  // namespace

ActiveAbsorption::ActiveAbsorption(const AbsorptionDesignSpec& spec) : spec_(spec) {
  const Real d = spec.depth, g = spec.g, dx = spec.gauge_offset;
  if (!(d > 0.0 && g > 0.0 && spec.f_hi > spec.f_lo && spec.f_lo > 0.0 && spec.f_peak > 0.0)) return;
  // The fastest wave (the longest, c → sqrt(g d)) reaches the face soonest: the chain's own
  // 1.5 τ_s must fit well inside that travel time, or the filter would have to predict.
  const Real travel_min = dx / std::sqrt(g * d);
  tau_ = 1.0 / (kSamplesPerShortestPeriod * spec.f_hi);
  if (travel_min > 0.0) tau_ = std::min(tau_, travel_min / 3.0);
  alpha_ = 1.0 - std::exp(-tau_ / (kMeanPeriodsOfFlo / spec.f_lo));
  alpha_slow_ = 1.0 - std::exp(-tau_ / (kSlowMeanFactor * kMeanPeriodsOfFlo / spec.f_lo));
  beta_ = 1.0 - std::exp(-tau_ * 2.0 * kPi * kLowPassOverPeak * spec.f_peak);

  // What the taps must do at f: ideal(f) / chain(f). Its delay at the peak, k Δx/ω less the
  // chain's 1.5 τ_s, places the taps.
  auto target = [&](Real f) { return ideal_response(f) / chain_factor(f); };
  const Real wp = 2.0 * kPi * spec.f_peak;
  const Real kp = coastal::wave_number(wp, d, g);
  const Real delay = kp * dx / wp - 1.5 * tau_;
  const int j0 = std::max(0, static_cast<int>(std::floor(delay / tau_)));
  if (!(spec.gamma > 0.0)) {
    // Regular waves: two taps j0, j0 + 1 (a fractional delay and a gain) solve
    // h0 + h1 e^{−iωτ} = T e^{iω j0 τ} exactly at the wave's frequency.
    const Complex t = target(spec.f_peak) * std::exp(Complex(0.0, wp * j0 * tau_));
    const Complex z = std::exp(Complex(0.0, -wp * tau_));
    const Real h1 = t.imag() / z.imag();
    h_.assign(static_cast<std::size_t>(j0) + 2, 0.0);
    h_[static_cast<std::size_t>(j0)] = t.real() - h1 * z.real();
    h_[static_cast<std::size_t>(j0) + 1] = h1;
  } else {
    // Irregular waves: kIrregularTaps taps from j0 − 1, fitted by least squares over [f_lo, f_hi]
    // with weights √(S(f)/S(fp)) of the JONSWAP spectrum, so the error goes where the energy is not.
    const int first = std::max(0, j0 - 1);
    const int grid = 400;
    const Real s_peak = jonswap_shape(spec.f_peak, spec.f_peak, spec.gamma);
    Eigen::MatrixXd a(2 * grid, kIrregularTaps);
    Eigen::VectorXd b(2 * grid);
    for (int m = 0; m < grid; ++m) {
      const Real f = spec.f_lo + (spec.f_hi - spec.f_lo) * (m + 0.5) / grid;
      const Real w = 2.0 * kPi * f;
      const Real weight = std::sqrt(jonswap_shape(f, spec.f_peak, spec.gamma) / s_peak);
      const Complex t = target(f);
      for (int j = 0; j < kIrregularTaps; ++j) {
        a(2 * m, j) = weight * std::cos(w * (first + j) * tau_);
        a(2 * m + 1, j) = -weight * std::sin(w * (first + j) * tau_);
      }
      b(2 * m) = weight * t.real();
      b(2 * m + 1) = weight * t.imag();
    }
    const Eigen::VectorXd taps = a.colPivHouseholderQr().solve(b);
    h_.assign(static_cast<std::size_t>(first + kIrregularTaps), 0.0);
    for (int j = 0; j < kIrregularTaps; ++j) h_[static_cast<std::size_t>(first + j)] = taps(j);
  }
  ring_.assign(h_.size(), 0.0);
}

Complex ActiveAbsorption::ideal_response(Real f) const {
  if (!(f > 0.0)) return {0.0, 0.0};
  const Real w = 2.0 * kPi * f;
  const Real k = coastal::wave_number(w, spec_.depth, spec_.g);
  // F → 2 in deep water; past kd = 20 cosh and sinh overflow to inf/inf.
  const Real transfer = k * spec_.depth > 20.0 ? 2.0 : piston_height_to_stroke(k * spec_.depth);
  // The gauge reads the face's own correction wave too: C e^{−ikΔx} travelling out plus its near
  // field −iεC (C = (F/ω) ΔU; piston_near_field), and the incoming wave R with its reflection
  // off the face, R (e^{ikΔx} + e^{−ikΔx}). C = −R then needs ΔU = −(ω/F) r / (e^{ikΔx} + iε)
  // for the residual r; with ε = 0 this is the wave's travel e^{−ikΔx} to the face.
  const Real eps = piston_near_field(w, spec_.depth, spec_.gauge_offset, spec_.g);
  return -(w / transfer) / (std::exp(Complex(0.0, k * spec_.gauge_offset)) + Complex(0.0, eps));
}

// x_n − m_n with m_n = m_{n−1} + α (x_n − m_{n−1}): 1 − α / (1 − (1 − α) e^{−iωτ}).
Complex ActiveAbsorption::high_pass(Real f, Real alpha) const {
  const Complex z1 = std::exp(Complex(0.0, -2.0 * kPi * f * tau_));
  return 1.0 - alpha / (1.0 - (1.0 - alpha) * z1);
}

Complex ActiveAbsorption::chain_factor(Real f) const {
  const Real w = 2.0 * kPi * f;
  const Complex z1 = std::exp(Complex(0.0, -w * tau_));
  const Complex box = std::exp(Complex(0.0, -0.5 * w * tau_)) * sinc(0.5 * w * tau_);
  const Complex hp = high_pass(f, alpha_) * high_pass(f, alpha_slow_);
  const Complex low_pass = beta_ / (1.0 - (1.0 - beta_) * z1);
  const Real interpolation = sinc(0.5 * w * tau_) * sinc(0.5 * w * tau_);
  // The output of sample n is the velocity at (n + 1)τ: one interval of delay, e^{−iωτ}.
  return box * hp * std::pow(low_pass, kLowPassStages) * interpolation * z1;
}

Complex ActiveAbsorption::designed_response(Real f) const {
  const Real w = 2.0 * kPi * f;
  Complex fir(0.0, 0.0);
  for (std::size_t j = 0; j < h_.size(); ++j) fir += h_[j] * std::exp(Complex(0.0, -w * j * tau_));
  return fir * chain_factor(f);
}

void ActiveAbsorption::add(Real t, Real dt, Real residual) {
  if (h_.empty() || !(dt > 0.0)) return;
  Real from = t - dt;
  while (t >= next_sample_ * tau_) {
    const Real end = next_sample_ * tau_;
    accumulated_ += residual * std::max(0.0, end - std::max(from, end - tau_));
    from = end;
    const Real x = accumulated_ / tau_;
    accumulated_ = 0.0;
    if (!mean_started_) {
      mean_ = x;
      mean_started_ = true;
    } else {
      mean_ += alpha_ * (x - mean_);
      mean_slow_ += alpha_slow_ * ((x - mean_) - mean_slow_);
    }
    Real v = (x - mean_) - mean_slow_;
    for (Real& stage : smooth_) v = stage += beta_ * (v - stage);
    head_ = (head_ + 1) % ring_.size();
    ring_[head_] = v;
    Real y = 0.0;
    for (std::size_t j = 0; j < h_.size(); ++j) y += h_[j] * ring_[(head_ + ring_.size() - j) % ring_.size()];
    y_prev_ = y_last_;
    y_last_ = y;
    ++samples_;
    ++next_sample_;
  }
  accumulated_ += residual * std::max(0.0, t - std::max(from, (next_sample_ - 1) * tau_));
}

Real ActiveAbsorption::velocity(Real t) const {
  if (samples_ == 0) return 0.0;
  const Real t_prev = (next_sample_ - 1) * tau_;  // where y_prev_ applies; y_last_ one τ later
  return y_prev_ + (y_last_ - y_prev_) * std::clamp((t - t_prev) / tau_, 0.0, 1.0);
}

void ActiveAbsorption::save_state(StateWriter& w) const {
  w.put_tag("ABSF");
  w.put<std::uint64_t>(h_.size());
  w.put(tau_);
  w.put(next_sample_);
  w.put(accumulated_);
  w.put(mean_);
  w.put(mean_slow_);
  w.put(smooth_);
  w.put(mean_started_);
  w.put_vector(ring_);
  w.put<std::uint64_t>(head_);
  w.put(samples_);
  w.put(y_prev_);
  w.put(y_last_);
}

void ActiveAbsorption::restore_state(StateReader& r) {
  r.expect_tag("ABSF", "absorption filter");
  // The design is rebuilt from the preset, not read: a file whose filter has another length or
  // sample interval was made by another design.
  if (r.get<std::uint64_t>() != h_.size() || r.get<Real>() != tau_)
    r.fail("an absorption filter of another design (taps or sample interval)");
  r.get(next_sample_);
  r.get(accumulated_);
  r.get(mean_);
  r.get(mean_slow_);
  r.get(smooth_);
  r.get(mean_started_);
  r.get_vector(ring_);
  if (ring_.size() != h_.size()) r.fail("an absorption delay line of another length");
  const auto head = r.get<std::uint64_t>();
  if (!ring_.empty() && head >= ring_.size()) r.fail("an absorption delay line position past its end");
  head_ = static_cast<std::size_t>(head);
  r.get(samples_);
  r.get(y_prev_);
  r.get(y_last_);
}

}  // namespace overtop::solver

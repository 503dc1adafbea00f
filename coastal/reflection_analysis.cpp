#include "coastal/reflection_analysis.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "coastal/linear_wave_theory.h"

namespace overtop::coastal {

namespace {

using Complex = std::complex<double>;

std::vector<double> resample(const GaugeRecord& r, double t0, double dt, int samples) {
  std::vector<double> y(static_cast<std::size_t>(samples));
  std::size_t k = 0;
  double mean = 0.0;
  for (int s = 0; s < samples; ++s) {
    const double ts = t0 + s * dt;
    while (k + 2 < r.t.size() && r.t[k + 1] < ts) ++k;
    const double w = std::clamp((ts - r.t[k]) / (r.t[k + 1] - r.t[k]), 0.0, 1.0);
    y[static_cast<std::size_t>(s)] = r.eta[k] + w * (r.eta[k + 1] - r.eta[k]);
    mean += y[static_cast<std::size_t>(s)];
  }
  for (double& v : y) v -= mean / samples;
  return y;
}

}  // namespace

ReflectionReport separate_incident_reflected(const std::vector<GaugeRecord>& gauges, double depth, double g,
                                             double t0, double t1, double f_min, double f_max, int samples) {
  ReflectionReport report;
  if (gauges.size() != 3 || !(t1 > t0) || samples < 16 || !(depth > 0.0)) return report;
  for (const GaugeRecord& r : gauges)
    if (r.t.size() < 2 || r.t.front() > t0 || r.t.back() < t1) return report;
  const double length = t1 - t0;
  const double dt = length / samples;
  std::vector<std::vector<double>> y;
  for (const GaugeRecord& r : gauges) y.push_back(resample(r, t0, dt, samples));
  const double x0 = gauges[0].x;

  double m0_i = 0.0, m0_r = 0.0, best = -1.0;
  const int m_lo = std::max(1, static_cast<int>(std::ceil(f_min * length)));
  const int m_hi = std::min(samples / 2 - 1, static_cast<int>(std::floor(f_max * length)));
  for (int m = m_lo; m <= m_hi; ++m) {
    const double f = m / length;
    const double k = wave_number(2.0 * std::numbers::pi * f, depth, g);
    Complex B[3], a[3];
    for (int p = 0; p < 3; ++p) {
      Complex sum = 0.0;
      for (int s = 0; s < samples; ++s)
        sum += y[static_cast<std::size_t>(p)][static_cast<std::size_t>(s)] *
               std::polar(1.0, -2.0 * std::numbers::pi * m * s / samples);
      // With η = Re{Z e^{iωt}}, the transform (2/N) Σ η e^{−iωt} returns Z.
      B[p] = 2.0 / samples * sum;
      a[p] = std::polar(1.0, -k * (gauges[static_cast<std::size_t>(p)].x - x0));
    }
    // Normal equations of min Σ |B_p − Z_I a_p − Z_R conj(a_p)|² (Mansard & Funke 1980, eq. 6).
    Complex s12 = 0.0, r1 = 0.0, r2 = 0.0;
    for (int p = 0; p < 3; ++p) {
      s12 += std::conj(a[p]) * std::conj(a[p]);  // Σ conj(a) b with b = conj(a)
      r1 += std::conj(a[p]) * B[p];
      r2 += a[p] * B[p];
    }
    const double det = 9.0 - std::norm(s12);
    if (det < 0.9) continue;  // gauge spacing near a multiple of L/2 at this frequency
    const Complex zi = (3.0 * r1 - s12 * r2) / det;
    const Complex zr = (3.0 * r2 - std::conj(s12) * r1) / det;
    m0_i += 0.5 * std::norm(zi);
    m0_r += 0.5 * std::norm(zr);
    report.bins.push_back({f, 0.5 * std::norm(zi) * length, 0.5 * std::norm(zr) * length});
    if (std::norm(zi) > best) {
      best = std::norm(zi);
      report.peak_period = 1.0 / f;
    }
    ++report.frequencies;
  }
  if (report.frequencies == 0) return report;
  report.ok = true;
  report.incident_hm0 = 4.0 * std::sqrt(m0_i);
  report.reflected_hm0 = 4.0 * std::sqrt(m0_r);
  report.incident_height = 2.0 * std::sqrt(2.0 * m0_i);
  report.reflected_height = 2.0 * std::sqrt(2.0 * m0_r);
  report.reflection_coefficient = m0_i > 0.0 ? std::sqrt(m0_r / m0_i) : 0.0;
  report.window_start = t0;
  report.window_end = t1;
  // Moments of the incident spectrum: m_n = Σ f^n S Δf (Δf cancels in the ratios).
  double m_minus1 = 0.0, m2 = 0.0, s0 = 0.0;
  for (const SeparatedBin& b : report.bins) {
    s0 += b.incident;
    m_minus1 += b.incident / b.frequency;
    m2 += b.incident * b.frequency * b.frequency;
  }
  if (s0 > 0.0) {
    report.incident_tm10 = m_minus1 / s0;
    report.incident_tm02 = m2 > 0.0 ? std::sqrt(s0 / m2) : 0.0;
  }
  // A raw periodogram's peak jumps between bins for an irregular sea (each bin has two degrees of
  // freedom); the triangular weights keep a single line's peak on its own bin.
  const int n = static_cast<int>(report.bins.size());
  double best_smooth = -1.0;
  for (int i = 0; i < n; ++i) {
    double sum = 0.0, weight = 0.0;
    for (int j = -2; j <= 2; ++j) {
      if (i + j < 0 || i + j >= n) continue;
      const double w = 3.0 - std::abs(j);
      sum += w * report.bins[static_cast<std::size_t>(i + j)].incident;
      weight += w;
    }
    if (sum / weight > best_smooth) {
      best_smooth = sum / weight;
      report.incident_tp = 1.0 / report.bins[static_cast<std::size_t>(i)].frequency;
    }
  }
  return report;
}

}  // namespace overtop::coastal

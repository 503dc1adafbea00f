#pragma once
// Standing-wave (sloshing) measurements shared by the physics (CI-sized) and validation tests,
// from the two gauges' series however they were obtained (in memory, or a run folder's CSVs).
#include <algorithm>
#include <cmath>
#include <vector>

#include "tests/support/table.h"

namespace overtop::test {

constexpr double kTankLength = 0.5, kTankDepth = 0.25, kWaveAmplitude = 0.0125;

inline double linear_sloshing_period() {
  const double k = M_PI / kTankLength;  // first mode: wavelength 2L
  return 2.0 * M_PI / std::sqrt(9.81 * k * std::tanh(k * kTankDepth));
}

// The first mode from two gauges mirrored about mid-tank: (η_left − η_right)/2 keeps the odd
// modes (1, 3, …) and removes the even ones, among them the second harmonic that nonlinearity
// puts into a single gauge's record.
struct SloshingRecord {
  std::vector<double> t, eta;
};

// From standing_wave.json's left_gauge and right_gauge series ("t [s]", "eta [m]").
inline SloshingRecord sloshing_record(const Table& l, const Table& r) {
  SloshingRecord rec;
  rec.t = l["t [s]"];
  for (std::size_t i = 0; i < l.rows(); ++i) rec.eta.push_back(0.5 * (l["eta [m]"][i] - r["eta [m]"][i]));
  return rec;
}

// Mean period from every zero crossing (up and down, half a period apart).
inline double measured_period(const SloshingRecord& r) {
  std::vector<double> c;
  for (std::size_t i = 1; i < r.t.size(); ++i)
    if ((r.eta[i - 1] > 0.0) != (r.eta[i] > 0.0))
      c.push_back(r.t[i - 1] + (r.t[i] - r.t[i - 1]) * r.eta[i - 1] / (r.eta[i - 1] - r.eta[i]));
  if (c.size() < 2) return NAN;
  return 2.0 * (c.back() - c.front()) / static_cast<double>(c.size() - 1);
}

// Largest |η| within half_width of t: the crest or trough amplitude there.
inline double amplitude_near(const SloshingRecord& r, double t, double half_width) {
  double a = 0.0;
  for (std::size_t i = 0; i < r.t.size(); ++i)
    if (std::abs(r.t[i] - t) <= half_width) a = std::max(a, std::abs(r.eta[i]));
  return a;
}

}  // namespace overtop::test

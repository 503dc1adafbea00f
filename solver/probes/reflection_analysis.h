#pragma once
// Separation of incident and reflected waves from three wave gauges (Mansard & Funke 1980): at
// each frequency of the records' common Fourier transform, the three complex amplitudes B_p are
// fitted in the least-squares sense by an incident wave Z_I e^{−ik x_p} and a reflected one
// Z_R e^{+ik x_p}, with k from linear dispersion. Overtopping formulas want the incident height
// at the toe, which a single gauge in front of a reflecting wall cannot give.
#include <vector>

#include "solver/types.h"

namespace overtop::solver {

struct GaugeRecord {
  Real x = 0.0;           // m
  std::vector<Real> t;    // s, ascending
  std::vector<Real> eta;  // m
};

struct ReflectionReport {
  bool ok = false;
  Real incident_hm0 = 0.0;     // m, 4 √m0 of the incident spectrum
  Real reflected_hm0 = 0.0;    // m
  Real incident_height = 0.0;  // m, height of the regular wave with the incident energy, 2 √(2 m0)
  Real reflected_height = 0.0;
  Real reflection_coefficient = 0.0;          // √(m0_R / m0_I)
  Real peak_period = 0.0;                     // s, of the incident spectrum
  Real window_start = 0.0, window_end = 0.0;  // s
  int frequencies = 0;                        // bins used
};

/// Mansard & Funke over the window [t0, t1] (records resampled on `samples` points) and the band
/// [f_min, f_max] (Hz); bins where the gauge spacing makes the fit singular (Σ e^{2ikx} close to
/// 3, spacings near multiples of L/2) are skipped. depth in m, g in m/s².
ReflectionReport separate_incident_reflected(const std::vector<GaugeRecord>& gauges, Real depth, Real g,
                                             Real t0, Real t1, Real f_min, Real f_max, int samples = 2048);

}  // namespace overtop::solver

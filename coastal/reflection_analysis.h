#pragma once
// Separation of incident and reflected waves from three wave gauges (Mansard & Funke 1980): at
// each frequency of the records' common Fourier transform, the three complex amplitudes B_p are
// fitted in the least-squares sense by an incident wave Z_I e^{−ik x_p} and a reflected one
// Z_R e^{+ik x_p}, with k from linear dispersion. Overtopping formulas want the incident height
// at the toe, which a single gauge in front of a reflecting wall cannot give.
#include <vector>


namespace overtop::coastal {

struct GaugeRecord {
  double x = 0.0;           // m
  std::vector<double> t;    // s, ascending
  std::vector<double> eta;  // m
};

/// One frequency bin of the separation: the variance densities of the incident and reflected
/// waves (m²/Hz), |Z|²/2 over the bin width 1/(t1 − t0).
struct SeparatedBin {
  double frequency = 0.0;  // Hz
  double incident = 0.0;   // m²/Hz
  double reflected = 0.0;  // m²/Hz
};

struct ReflectionReport {
  bool ok = false;
  double incident_hm0 = 0.0;     // m, 4 √m0 of the incident spectrum
  double reflected_hm0 = 0.0;    // m
  double incident_height = 0.0;  // m, height of the regular wave with the incident energy, 2 √(2 m0)
  double reflected_height = 0.0;
  double reflection_coefficient = 0.0;          // √(m0_R / m0_I)
  double peak_period = 0.0;                     // s, of the incident spectrum (largest raw bin)
  // Spectral periods of the incident waves over the bins used (EurOtop 2018 §4.2 names):
  double incident_tp = 0.0;    // s, peak of the spectrum smoothed over five bins (weights 1 2 3 2 1)
  double incident_tm10 = 0.0;  // s, T_m-1,0 = m_-1 / m0, the period overtopping formulas use
  double incident_tm02 = 0.0;  // s, T_m02 = √(m0/m2), the mean zero-crossing period (Rice 1944)
  std::vector<SeparatedBin> bins;               // the bins used, ascending in frequency
  double window_start = 0.0, window_end = 0.0;  // s
  int frequencies = 0;                        // bins used
};

/// Mansard & Funke over the window [t0, t1] (records resampled on `samples` points) and the band
/// [f_min, f_max] (Hz); bins where the gauge spacing makes the fit singular (Σ e^{2ikx} close to
/// 3, spacings near multiples of L/2) are skipped. depth in m, g in m/s².
ReflectionReport separate_incident_reflected(const std::vector<GaugeRecord>& gauges, double depth, double g,
                                             double t0, double t1, double f_min, double f_max, int samples = 2048);

}  // namespace overtop::coastal

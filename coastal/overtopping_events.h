#pragma once
// Individual overtopping events from a gate's cumulative volume series, and the statistics the
// overtopping literature gives for a test (EurOtop 2018 §1.3, §5.5): the number of overtopping
// waves N_ow, P_ov = N_ow / N_w, the largest volume V_max and the sampling uncertainty of the mean
// discharge. Works the same for regular and irregular waves; the caller says how many waves N_w
// the window held.
#include <optional>
#include <vector>

namespace overtop::coastal {

/// One overtopping event: the net volume (m³ per m) that crossed the gate between its first rise
/// and the moment it stopped rising for the gap time.
struct OvertoppingEvent {
  double start = 0.0, end = 0.0;  // s
  double volume = 0.0;            // m³/m
};

/// The events in [window_start, window_end] of a cumulative volume series V(t) (t ascending). An
/// event opens when V has risen more than `min_volume` above the level it rests at (noise of a
/// few particles crossing back and forth stays below it), and closes once V has not risen by more
/// than min_volume / 4 for `min_gap` seconds; its volume is V at the close
/// minus the resting level (so water that flows back is not counted), and an event whose net
/// volume is then below min_volume / 2 (the water went back) is dropped. An event open at the window's
/// end closes there. The volumes of all events plus the sub-threshold creep add up to the series'
/// rise over the window.
std::vector<OvertoppingEvent> overtopping_events(const std::vector<double>& t, const std::vector<double>& volume,
                                                 double window_start, double window_end, double min_volume,
                                                 double min_gap);

/// Zero-down-crossings of η about its mean over [from, to], linearly interpolated between samples,
/// in time order (non-finite samples are skipped).
std::vector<double> zero_down_crossings(const std::vector<double>& t, const std::vector<double>& eta, double from,
                                        double to);

/// Events tied to waves, as a laboratory attributes each jump of its overtopping tank to the
/// incident wave that made it: the window is cut into waves at the toe gauge's zero-down-crossings,
/// moved by the lag at which the gate is quietest (the crossing at the toe and the overtopping at
/// the crest are a fraction of a period apart, which depends on the structure); each complete
/// wave's event is the gate's net rise across it, kept when it is at least min_volume / 2. One
/// wave's overtopping that arrives in spurts of particles is one event, so N_ow ≤ N_w always
/// holds, which a pause rule (overtopping_events) cannot promise.
struct WaveByWaveOvertopping {
  std::vector<OvertoppingEvent> events;  ///< at most one per wave
  int waves = 0;                         ///< complete waves in the window: N_w for P_ov
  double lag = 0.0;                      ///< s, from the toe's crossings to the waves' bounds at the gate
};

/// nullopt when the toe record gives fewer than two wave bounds inside the window. `mean_period`
/// (T_m, s) sets the lag's search range [0, T_m) and the reach T_m/4 of the quiet test.
std::optional<WaveByWaveOvertopping> wave_by_wave_overtopping(const std::vector<double>& gate_t,
                                                              const std::vector<double>& gate_volume,
                                                              const std::vector<double>& toe_t,
                                                              const std::vector<double>& toe_eta,
                                                              double window_start, double window_end,
                                                              double min_volume, double mean_period);

struct OvertoppingStatistics {
  int waves = 0;              // N_w, as given
  int overtopping_waves = 0;  // N_ow, the number of events
  double probability = 0.0;   // P_ov = N_ow / N_w (0 when N_w = 0)
  double max_volume = 0.0;    // V_max, m³/m (0 with no event)
  double event_volume = 0.0;  // Σ V_i, m³/m
  /// Standard error of q = ΣV / t over the window when the N_w waves are independent draws, each
  /// overtopping with its event's volume or with 0: the per-wave mean ΣV/N_w has the sample
  /// variance (ΣV²/N_w − (ΣV/N_w)²)/N_w, so SE(q) = sqrt(ΣV² − (ΣV)²/N_w) / t (m³/s per m).
  /// N_w is taken as at least N_ow. Wave groups correlate successive waves, so this is a lower bound.
  double q_standard_error = 0.0;
};

/// The statistics of `events` over a window of `window_length` seconds holding `waves` waves.
OvertoppingStatistics overtopping_statistics(const std::vector<OvertoppingEvent>& events, int waves,
                                             double window_length);

}  // namespace overtop::coastal

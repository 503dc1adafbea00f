#pragma once
// The overtopping report of one run: for an overtopping_gate probe, the volume per wave and
// mean discharge q over a steady window of a regular or JONSWAP wave train, with its sampling
// uncertainty, the individual overtopping events (N_ow, P_ov, V_max and their exceedance beside
// EurOtop's Weibull), the incident toe conditions from the Mansard & Funke separation, and the
// empirical formulas for the same conditions (EurOtop 2018, SPM/Weggel 1976). Written at the end
// of a run as `overtopping.md` and the `overtopping` block of summary.json. The measured numbers
// come from coastal/ (overtopping_rate, overtopping_events, reflection_analysis); this file
// chooses the window, the wave height and period and the formulas, and says which.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/preset/overtopping_formulas.h"
#include "coastal/eurotop.h"
#include "coastal/eurotop_volumes.h"
#include "coastal/overtopping_events.h"
#include "coastal/overtopping_rate.h"
#include "coastal/reflection_analysis.h"
#include "solver/spec.h"

namespace overtop::app {

/// The gate's time series as the run recorded it: time (s), cumulative volume (m³/m).
struct GateRecord {
  std::string name;
  std::vector<double> t, volume;
};

/// The steady window's rule in words, with its numbers, for the report.
std::string steady_window_rule(const coastal::SteadyWindow& w, double ramp_time, double travel_distance);

/// Everything the report says about one gate.
struct OvertoppingReport {
  std::string gate;
  double window_start = 0.0, window_end = 0.0;
  std::string window_rule;
  int waves = 0;
  double volume_per_wave = 0.0;  ///< m³/m
  double mean_q = 0.0;           ///< m³/s per m
  // Conditions at the toe.
  double wave_height = 0.0;      ///< m, H (and Hm0 = H for EurOtop)
  std::string wave_height_source;
  double wave_period = 0.0;      ///< s, T (and T_m-1,0 = T)
  double crest_freeboard = 0.0;  ///< Rc, m
  double toe_depth = 0.0;        ///< h, m
  double slope = 0.0;            ///< cot α; 0 vertical
  double g = 9.81;
  coastal::EurotopPrediction eurotop;
  coastal::EurotopPrediction eurotop_energy_equivalent;  ///< Hm0 = sqrt(2) H, for the convention's sensitivity
  // Weggel: q is absent when Q*0 is not given.
  std::optional<double> weggel_q;
  double weggel_q0_star = 0.0, weggel_alpha = 0.0, weggel_deepwater_height = 0.0, weggel_runup = 0.0;
  std::string weggel_source;

  // Issue 25: irregular waves, events and their distribution (filled for regular waves too).
  bool irregular = false;            ///< JONSWAP: wave_height is Hm0, wave_period T_m-1,0, both spectral
  double incident_hm0 = 0.0;         ///< m, of the separated incident spectrum (0: not measured)
  double incident_tp = 0.0;          ///< s, its smoothed peak
  double incident_tm10 = 0.0;        ///< s, its T_m-1,0
  double separation_depth = 0.0;     ///< m, the depth at the separation gauges
  double mean_wave_period = 0.0;     ///< s, T_m, the window over N_w
  std::string waves_source;          ///< how N_w was counted
  double q_standard_error = 0.0;     ///< m³/s per m
  double event_min_volume = 0.0, event_min_gap = 0.0;  ///< m³/m, s: the event detection's thresholds
  /// Events tied to the toe gauge's waves (coastal::wave_by_wave_overtopping), with that lag (s)
  /// from the toe's crossings to the waves' bounds at the gate; else split by pauses of event_min_gap.
  bool events_by_wave = false;
  double event_lag = 0.0;
  std::vector<coastal::OvertoppingEvent> events;
  coastal::OvertoppingStatistics statistics;
  coastal::OvertoppingVolumeDistribution eurotop_volumes;   ///< EurOtop's P_ov and b at EurOtop's q
  coastal::OvertoppingVolumeDistribution measured_weibull;  ///< EurOtop's b at the measured q and P_ov
  std::vector<std::string> charts;   ///< run-folder paths of the charts drawn
  // The flume's mean level at the toe and the paddle's mean position over the window, when the
  // run measures them (the wavemaker's water-level control, issue 25 parts 1–2).
  std::optional<double> toe_mean_level, paddle_mean_position;

  double dimensionless_q() const;     ///< q/sqrt(g H³)
  double relative_freeboard() const;  ///< Rc/H
};

/// The measured rate as coastal::overtopping_rate gives it.
struct MeasuredOvertopping {
  double window_start = 0.0, window_end = 0.0, volume_per_wave = 0.0, mean_q = 0.0;
  int waves = 0;
};

/// Conditions at the toe of the structure, for the formulas.
struct ToeConditions {
  double wave_height = 0.0, wave_period = 0.0, crest_freeboard = 0.0, toe_depth = 0.0, slope = 0.0, g = 9.81;
  std::string wave_height_source;
};

/// The report from the measured rate and the conditions: the formulas are evaluated here.
OvertoppingReport make_overtopping_report(const std::string& gate, const MeasuredOvertopping& measured,
                                          const std::string& window_rule, const ToeConditions& toe,
                                          const WeggelFormulaSpec& weggel);

/// summary.json's `overtopping` block (key names are an interface: scripts read them).
nlohmann::json overtopping_json(const OvertoppingReport& r);
/// overtopping.md: the numbers, the conventions and the window rule, for people.
std::string overtopping_markdown(const std::vector<OvertoppingReport>& reports, const std::string& case_name);

/// Every gate's report for a finished run: the structure and waves from `spec`, the incident
/// height from `metrics.reflection` when the run has Mansard & Funke gauges (else the target
/// height); with `reflection` (the separation itself) also the incident spectrum's Hm0, Tp and
/// T_m-1,0, which JONSWAP runs use as toe conditions; with `toe` (the toe gauge's record) the
/// events are counted wave by wave, else split by pauses. Empty when the case has no
/// overtopping_gate, no structure or neither regular nor JONSWAP waves.
std::vector<OvertoppingReport> run_overtopping_reports(const solver::CaseSpec& spec,
                                                       const std::vector<GateRecord>& gates,
                                                       const nlohmann::json& metrics, double end_time,
                                                       const WeggelFormulaSpec& weggel,
                                                       const coastal::ReflectionReport* reflection = nullptr,
                                                       const coastal::GaugeRecord* toe = nullptr);

/// The target spectrum's moments of a JONSWAP wave spec over its frequency range (the
/// deterministic components'): Hm0 (m), T_m-1,0 and T_m02 (s).
struct TargetSpectrum {
  double hm0 = 0.0, tm10 = 0.0, tm02 = 0.0;
};
TargetSpectrum jonswap_target(const solver::WaveSpec& w);

/// How many waves the report's window of a JONSWAP overtopping case will hold (the window over
/// the target spectrum's T_m02), and the window; nothing for other cases. Issue 25: a window of
/// fewer than 20 waves gets a warning before the run.
struct ExpectedWindow {
  double start = 0.0, end = 0.0;  // s
  int waves = 0;
  double mean_period = 0.0;       // s, T_m02 of the target
};
std::optional<ExpectedWindow> expected_overtopping_window(const solver::CaseSpec& spec);

}  // namespace overtop::app

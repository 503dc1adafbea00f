#pragma once
// The overtopping report of one run: for an overtopping_gate probe, the volume per wave and
// mean discharge q over a steady window of the regular-wave train, beside the empirical
// formulas for the same conditions (EurOtop 2018, SPM/Weggel 1976). Written at the end of a run
// as `overtopping.md` and the `overtopping` block of summary.json. The measured numbers come
// from coastal::overtopping_rate; this file chooses the window, the wave height and the
// formulas, and says which.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/preset/overtopping_formulas.h"
#include "coastal/eurotop.h"
#include "coastal/overtopping_rate.h"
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
/// height). Empty when the case has no overtopping_gate, no structure or no regular waves.
std::vector<OvertoppingReport> run_overtopping_reports(const solver::CaseSpec& spec,
                                                       const std::vector<GateRecord>& gates,
                                                       const nlohmann::json& metrics, double end_time,
                                                       const WeggelFormulaSpec& weggel);

}  // namespace overtop::app

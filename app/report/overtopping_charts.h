#pragma once
// The overtopping report's charts (issue 25), as plain ChartSpecs from a finished run's report,
// gate series and separation: the cumulative volume over time with the window and the events,
// the exceedance of the individual volumes beside EurOtop's Weibull, and the incident spectrum at
// the gauges against the target. run_case draws them into the run folder's charts/ after the
// render thread has gone (ImGui's context is global: one thread at a time).
#include <string>
#include <vector>

#include "app/report/overtopping_report.h"
#include "render/chart.h"

namespace overtop::app {

/// Chart size in pixels.
inline constexpr int kOvertoppingChartWidth = 960;
inline constexpr int kOvertoppingChartHeight = 540;

struct OvertoppingChart {
  std::string file;  ///< run-folder path, charts/….png
  render::ChartSpec spec;
};

/// V(t) of the gate, the analysis window shaded and each event's rise marked.
render::ChartSpec cumulative_volume_chart(const OvertoppingReport& r, const GateRecord& gate);
/// P(V_i > V) of the measured volumes (Weibull plotting positions i/(N_ow + 1), log y) beside
/// EurOtop's Weibull at its own q and, with the measured q and P_ov, the same shape.
render::ChartSpec volume_exceedance_chart(const OvertoppingReport& r);
/// The separated incident (and reflected) variance density against the preset's target: the
/// JONSWAP density scaled to its Hm0 over the frequency range, or for regular waves the line
/// H²/8 over the bin width at 1/T.
render::ChartSpec incident_spectrum_chart(const solver::WaveSpec& waves, const coastal::ReflectionReport& separation);

/// Every chart for the run: per gate the first two, then the spectrum when there is a separation.
std::vector<OvertoppingChart> overtopping_charts(const solver::CaseSpec& spec, const std::vector<OvertoppingReport>& reports,
                                                 const std::vector<GateRecord>& gates,
                                                 const coastal::ReflectionReport* separation);

}  // namespace overtop::app

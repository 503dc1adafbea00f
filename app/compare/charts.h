#pragma once
// The charts of a compare folder, as plain ChartSpecs built from the members' run folders
// (diagnostics.csv, probes/*.csv, summary.json): each noise metric against time, each probe's
// first column against time, and — for a sweep — each time-averaged metric against the swept
// value. Drawing them (through FrameRenderer::draw_chart) is the caller's business, so these
// can be tested without a GL context.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/io/csv_reader.h"
#include "app/preset/probe_reference.h"
#include "render/chart.h"

namespace overtop::app {

/// One noise metric: its diagnostics.csv column, its summary.json time average, and words.
struct NoiseMetric {
  std::string name;          // chart file stem: "noise_surface_velocity"
  std::string column;        // diagnostics.csv header: "surface_velocity_rms [m/s]"
  std::string summary_key;   // summary.json metrics key: "surface_velocity_rms_mean"
  std::string title;         // "Free-surface velocity noise"
  std::string axis;          // "surface velocity RMS deviation [m/s]"
  bool log_y = false;
};

/// The metrics compare charts and reports, in that order.
const std::vector<NoiseMetric>& noise_metrics();


/// What the charts need of one member.
struct ChartMember {
  std::string label;
  std::filesystem::path folder;        // its run folder
  std::optional<double> swept_value;   // x of the trade-off charts
  std::string swept_text;
  nlohmann::json metrics;              // summary.json "metrics"
  nlohmann::json overtopping = nullptr;  // summary.json "overtopping" (null when the run has none)
  std::optional<bool> surface_viscosity = std::nullopt;  // summary.json "surface_viscosity.enabled"
};

/// A chart and the file it goes to, relative to the compare folder ("charts/kinetic_energy.png").
struct NamedChart {
  std::string file;
  render::ChartSpec spec;
};

/// Chart size in pixels.
inline constexpr int kCompareChartWidth = 1280;
inline constexpr int kCompareChartHeight = 720;

struct CompareChartsSpec {
  std::string case_name;
  double noise_window_start = 0.0;   // s; shaded on the time charts
  std::vector<std::string> probes;   // probe names, in preset order
  std::vector<ProbeReference> references;  // measured data drawn on those probes' charts
  bool sweep = false;                // trade-off charts too
  std::string swept_key;             // x axis of the trade-off charts
  bool swept_nu_s = false;           // ν_S: log x, and ν_S = 0 drawn as a level line
};

/// The overtopping chart of a crest-height sweep: q/sqrt(g H³) against Rc/H (log y), the
/// members' points as one series per surface-viscosity setting, the EurOtop (2018) mean line for
/// the first member's conditions (regular waves: Hm0 = H, T_m-1,0 = T) and its ±1σ band, and
/// Weggel's points where the runs have them. Members with no `overtopping` block are left out;
/// a member with q = 0 cannot sit on the log axis and is left out too (the legend counts them).
render::ChartSpec overtopping_freeboard_chart(const std::string& case_name, const std::vector<ChartMember>& members);

/// Every chart of the compare folder (with charts/overtopping_q_vs_freeboard.png for a
/// structure.crest_height sweep). Missing files throw (the members' folders are complete
/// when this runs).
std::vector<NamedChart> compare_charts(const CompareChartsSpec& spec, const std::vector<ChartMember>& members);

}  // namespace overtop::app

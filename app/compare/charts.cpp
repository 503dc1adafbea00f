#include "app/compare/charts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "app/compare/plan.h"
#include "coastal/eurotop.h"

namespace overtop::app {
namespace fs = std::filesystem;

const std::vector<NoiseMetric>& noise_metrics() {
  // Kinetic energy and velocity noise of a tank at rest span decades as the noise grows or is
  // damped, so they are drawn on log axes; the others are counts and small fractions.
  static const std::vector<NoiseMetric> metrics = {
      {"noise_surface_velocity", "surface_velocity_rms [m/s]", "surface_velocity_rms_mean",
       "Free-surface velocity noise", "surface velocity RMS deviation [m/s]", true},
      {"noise_surface_pressure", "surface_pressure_rms [-]", "surface_pressure_rms_mean",
       "Free-surface pressure noise", "surface pressure RMS deviation / ρ₀gd [-]", false},
      {"detached", "detached [-]", "detached_mean", "Detached particles (fewer than 5 neighbours)",
       "detached particles [-]", false},
      {"surface_level_rms", "surface_level_rms [m]", "surface_level_rms_mean", "Roughness of the free surface",
       "surface level RMS about its mean [m]", false},
      {"kinetic_energy", "kinetic_energy [J/m]", "kinetic_energy_mean", "Kinetic energy", "kinetic energy [J/m]",
       true},
  };
  return metrics;
}

namespace {

const std::vector<double>& column(const CsvColumns& csv, const std::string& name, const fs::path& file) {
  auto it = csv.columns.find(name);
  if (it == csv.columns.end()) throw std::runtime_error(file.string() + ": no column \"" + name + "\"");
  return it->second;
}

// The averaging window as a grey band over the whole height of the data, so that a reader
// sees which part of the curves the report's means come from.
std::optional<render::Band> window_band(const std::vector<render::Series>& series, double start, bool log_y) {
  double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
  double t_end = std::numeric_limits<double>::lowest();
  for (const render::Series& s : series) {
    for (double y : s.ys)
      if (std::isfinite(y) && (!log_y || y > 0.0)) {
        lo = std::min(lo, y);
        hi = std::max(hi, y);
      }
    if (!s.xs.empty()) t_end = std::max(t_end, s.xs.back());
  }
  if (!(lo <= hi) || !(t_end > start)) return std::nullopt;
  render::Band band;
  band.xs = {start, t_end};
  band.lo = {lo, lo};
  band.hi = {hi, hi};
  band.label = "averaging window (report)";
  return band;
}

std::string window_text(double start) {
  std::ostringstream s;
  s << start;
  return "t ≥ " + s.str() + " s";
}

render::ChartSpec time_chart(const CompareChartsSpec& spec, const NoiseMetric& m,
                             const std::vector<ChartMember>& members) {
  render::ChartSpec chart;
  chart.title = m.title + " — " + spec.case_name;
  chart.x_label = "t [s]";
  chart.y_label = m.axis;
  chart.log_y = m.log_y;
  for (const ChartMember& member : members) {
    const fs::path file = member.folder / "diagnostics.csv";
    const CsvColumns csv = read_csv_columns(file, kMaxCsvBytes, NonFinite::Keep);  // a blown-up member writes nan
    render::Series s;
    s.label = member.label;
    s.xs = column(csv, "t [s]", file);
    s.ys = column(csv, m.column, file);
    chart.series.push_back(std::move(s));
  }
  chart.band = window_band(chart.series, spec.noise_window_start, chart.log_y);
  return chart;
}

render::ChartSpec probe_chart(const CompareChartsSpec& spec, const std::string& probe,
                              const std::vector<ChartMember>& members) {
  render::ChartSpec chart;
  chart.x_label = "t [s]";
  for (const ChartMember& member : members) {
    const fs::path file = member.folder / "probes" / (probe + ".csv");
    const CsvColumns csv = read_csv_columns(file, kMaxCsvBytes, NonFinite::Keep);  // a blown-up member writes nan
    if (csv.header.size() < 2) throw std::runtime_error(file.string() + ": no value column");
    const std::string& value = csv.header[1];
    chart.y_label = value;
    chart.title = "Probe " + probe + ": " + value.substr(0, value.find(" [")) + " — " + spec.case_name;
    render::Series s;
    s.label = member.label;
    s.xs = column(csv, "t [s]", file);
    s.ys = column(csv, value, file);
    chart.series.push_back(std::move(s));
  }
  for (const ProbeReference& r : spec.references)
    if (r.probe == probe) chart.series.push_back({r.label, r.times, r.values, render::SeriesStyle::Markers, std::nullopt});
  return chart;
}

render::ChartSpec tradeoff_chart(const CompareChartsSpec& spec, const NoiseMetric& m,
                                 const std::vector<ChartMember>& members) {
  render::ChartSpec chart;
  const bool numeric = std::all_of(members.begin(), members.end(),
                                   [](const ChartMember& c) { return c.swept_value.has_value(); });
  double lo = std::numeric_limits<double>::max(), hi = 0.0;
  for (const ChartMember& c : members)
    if (numeric && *c.swept_value > 0.0) {
      lo = std::min(lo, *c.swept_value);
      hi = std::max(hi, *c.swept_value);
    }
  // ν_S spans decades; any other key goes on a log axis only when its positive values do.
  const bool all_positive = numeric && std::all_of(members.begin(), members.end(), [](const ChartMember& c) {
                              return *c.swept_value > 0.0;
                            });
  chart.log_x = numeric && hi > 0.0 && (spec.swept_nu_s || (all_positive && hi >= 100.0 * lo));
  chart.x_label = spec.swept_nu_s ? "ν_S [m²/s]" : numeric ? spec.swept_key : spec.swept_key + " (member number)";
  chart.y_label = m.axis;
  chart.title = m.title + " against " + (spec.swept_nu_s ? std::string("ν_S") : spec.swept_key) + " (mean over " +
                window_text(spec.noise_window_start) + ") — " + spec.case_name;

  // Members that differ in surface viscosity as well as in the swept value (a crest-height
  // sweep runs both) get one line per setting, so that a line joins like with like.
  std::vector<std::pair<std::string, std::vector<std::size_t>>> groups;
  const bool by_sv = spec.swept_key == kCrestHeightKey &&
                     std::any_of(members.begin(), members.end(), [](const ChartMember& c) { return c.surface_viscosity.has_value(); });
  if (by_sv) {
    groups = {{"surface viscosity off, time average", {}}, {"surface viscosity on, time average", {}}};
    for (std::size_t k = 0; k < members.size(); ++k) groups[members[k].surface_viscosity.value_or(false) ? 1 : 0].second.push_back(k);
  } else {
    groups = {{"time average", {}}};
    for (std::size_t k = 0; k < members.size(); ++k) groups[0].second.push_back(k);
  }
  std::vector<double> level_values;  // members a log axis cannot place (ν_S = 0)
  for (const auto& [label, indices] : groups) {
    if (indices.empty()) continue;
    render::Series points;
    points.label = label;
    points.style = render::SeriesStyle::LineMarkers;
    for (std::size_t k : indices) {
      const ChartMember& c = members[k];
      const double y = c.metrics.value(m.summary_key, std::numeric_limits<double>::quiet_NaN());
      const double x = numeric ? *c.swept_value : static_cast<double>(k + 1);
      if (chart.log_x && x <= 0.0) {
        level_values.push_back(y);
        continue;
      }
      points.xs.push_back(x);
      points.ys.push_back(y);
    }
    // Sort by x so that the line joins neighbours, whatever order the values were given in.
    std::vector<std::size_t> order(points.xs.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return points.xs[a] < points.xs[b]; });
    render::Series sorted = points;
    for (std::size_t i = 0; i < order.size(); ++i) {
      sorted.xs[i] = points.xs[order[i]];
      sorted.ys[i] = points.ys[order[i]];
    }
    chart.series.push_back(std::move(sorted));
  }
  for (double y : level_values) {
    render::Series level;
    level.label = "surface viscosity off (ν_S = 0)";
    const double x0 = lo == hi ? lo / 2.0 : lo, x1 = lo == hi ? hi * 2.0 : hi;
    level.xs = {x0, x1};
    level.ys = {y, y};
    chart.series.push_back(std::move(level));
  }
  return chart;
}

// The chart module puts its legend at the top right, inside the plot; lines that reach up
// there would run under it. So the y range gets headroom of the legend's height above the data
// (the margins below mirror chart.cpp's layout: title, tick labels, axis label, line height).
void make_room_for_legend(render::ChartSpec& chart) {
  std::size_t entries = 0;
  double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
  auto take = [&](const std::vector<double>& ys) {
    for (double y : ys)
      if (std::isfinite(y) && (!chart.log_y || y > 0.0)) {
        const double v = chart.log_y ? std::log10(y) : y;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  };
  for (const render::Series& s : chart.series) {
    take(s.ys);
    entries += s.label.empty() ? 0 : 1;
  }
  if (chart.band) {
    take(chart.band->lo);
    take(chart.band->hi);
    entries += chart.band->label.empty() ? 0 : 1;
  }
  if (entries == 0 || !(lo <= hi)) return;
  const float f = render::chart_font_sizes(kCompareChartWidth, kCompareChartHeight)[0];
  const double plot_h = kCompareChartHeight - 5.5 * f;
  const double legend_h = 1.25 * f * static_cast<double>(entries) + 2.0 * f;
  const double fraction = std::min(0.6, legend_h / plot_h);
  double span = hi - lo;
  if (!(span > 0.0)) span = chart.log_y ? 1.0 : std::max(std::fabs(hi), 1.0) * 0.1;
  const double bottom = lo - 0.04 * span;
  const double top = bottom + (hi + 0.02 * span - bottom) / (1.0 - fraction);
  chart.y_range = chart.log_y ? std::array<double, 2>{std::pow(10.0, bottom), std::pow(10.0, top)}
                              : std::array<double, 2>{bottom, top};
}

std::string metric_stem(const NoiseMetric& m) {
  const std::string& key = m.summary_key;
  const std::string suffix = "_mean";
  return key.size() > suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0
             ? key.substr(0, key.size() - suffix.size())
             : key;
}

}  // namespace

render::ChartSpec overtopping_freeboard_chart(const std::string& case_name, const std::vector<ChartMember>& members) {
  render::ChartSpec chart;
  chart.log_y = true;
  chart.x_label = "relative freeboard Rc/H [-]";
  chart.y_label = "q / sqrt(g H³) [-]";
  render::Series off, on, unknown, weggel;
  off.label = "SPH, surface viscosity off";
  on.label = "SPH, surface viscosity on";
  unknown.label = "SPH";
  weggel.label = "SPM/Weggel (1976), ACES (empirical)";
  for (render::Series* s : {&off, &on, &unknown, &weggel}) s->style = render::SeriesStyle::Markers;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const nlohmann::json* reference = nullptr;
  double x_lo = std::numeric_limits<double>::max(), x_hi = std::numeric_limits<double>::lowest();
  int not_shown = 0;
  auto number = [&](const nlohmann::json& j, const char* key) {
    return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : nan;
  };
  for (const ChartMember& m : members) {
    if (!m.overtopping.is_object()) continue;
    if (!reference) reference = &m.overtopping;
    const double x = number(m.overtopping, "relative_freeboard");
    const double y = number(m.overtopping, "dimensionless_q");
    if (!std::isfinite(x)) continue;
    x_lo = std::min(x_lo, x);
    x_hi = std::max(x_hi, x);
    if (!(y > 0.0)) {
      ++not_shown;
    } else {
      render::Series& s = !m.surface_viscosity ? unknown : *m.surface_viscosity ? on : off;
      s.xs.push_back(x);
      s.ys.push_back(y);
    }
    const double yw = m.overtopping.contains("weggel") ? number(m.overtopping["weggel"], "dimensionless_q") : nan;
    if (yw > 0.0 && (weggel.xs.empty() || std::find(weggel.xs.begin(), weggel.xs.end(), x) == weggel.xs.end())) {
      weggel.xs.push_back(x);
      weggel.ys.push_back(yw);
    }
  }
  chart.title = "Overtopping against relative freeboard — " + case_name;
  if (not_shown > 0) chart.title += " (" + std::to_string(not_shown) + " run(s) with q = 0 not shown)";
  for (render::Series* s : {&off, &on, &unknown, &weggel})
    if (!s->xs.empty()) chart.series.push_back(*s);
  if (!reference || !(x_lo <= x_hi)) return chart;

  // EurOtop's mean line and band for the first member's conditions, over the swept range with a
  // margin: the formula at each Rc/H of the grid, everything else held.
  coastal::EurotopConditions c;
  c.hm0 = number(*reference, "wave_height_m");
  c.tm10 = number(*reference, "wave_period_s");
  c.toe_depth = number(*reference, "toe_depth_m");
  c.cot_alpha = std::isfinite(number(*reference, "structure_slope_cot")) ? number(*reference, "structure_slope_cot") : 0.0;
  c.g = std::isfinite(number(*reference, "gravity_m_per_s2")) ? number(*reference, "gravity_m_per_s2") : 9.81;
  if (!(c.hm0 > 0.0 && c.tm10 > 0.0)) return chart;
  const double span = std::max(x_hi - x_lo, 0.5);
  const double a = std::max(0.0, x_lo - 0.1 * span), b = x_hi + 0.1 * span;
  render::Series line;
  render::Band band;
  std::vector<std::string> equations;
  constexpr int kSamples = 81;
  for (int i = 0; i < kSamples; ++i) {
    const double x = a + (b - a) * i / (kSamples - 1);
    c.crest_freeboard = x * c.hm0;
    const coastal::EurotopPrediction p = coastal::eurotop_mean_overtopping(c);
    line.xs.push_back(x);
    line.ys.push_back(p.dimensionless);
    band.xs.push_back(x);
    band.lo.push_back(p.dimensionless_lower);
    band.hi.push_back(p.dimensionless_upper);
    if (std::find(equations.begin(), equations.end(), p.equation) == equations.end()) equations.push_back(p.equation);
  }
  std::string eqs;
  for (const std::string& e : equations) eqs += (eqs.empty() ? "" : "/") + e;
  std::ostringstream cond;
  cond << "H = " << c.hm0 << " m, T = " << c.tm10 << " s";
  line.label = "EurOtop (2018) eq " + eqs + " (empirical), Hm0 = H, T_m-1,0 = T: " + cond.str();
  line.colour = render::Rgba8{0, 0, 0, 255};
  band.label = "EurOtop ±1σ of the coefficients";
  chart.series.push_back(std::move(line));
  chart.band = std::move(band);
  return chart;
}

std::vector<NamedChart> compare_charts(const CompareChartsSpec& spec, const std::vector<ChartMember>& members) {
  std::vector<NamedChart> charts;
  if (members.empty()) return charts;
  for (const NoiseMetric& m : noise_metrics())
    charts.push_back({"charts/" + m.name + ".png", time_chart(spec, m, members)});
  for (const std::string& probe : spec.probes)
    charts.push_back({"charts/probe_" + probe + ".png", probe_chart(spec, probe, members)});
  if (spec.sweep)
    for (const NoiseMetric& m : noise_metrics())
      charts.push_back({"charts/tradeoff_" + metric_stem(m) + ".png", tradeoff_chart(spec, m, members)});
  if (spec.sweep && spec.swept_key == kCrestHeightKey)
    charts.push_back({"charts/overtopping_q_vs_freeboard.png", overtopping_freeboard_chart(spec.case_name, members)});
  for (NamedChart& c : charts) make_room_for_legend(c.spec);
  return charts;
}

}  // namespace overtop::app

#include "app/report/overtopping_charts.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>

#include "solver/wave_spectrum.h"

namespace overtop::app {

render::ChartSpec cumulative_volume_chart(const OvertoppingReport& r, const GateRecord& gate) {
  render::ChartSpec c;
  c.title = "Overtopping at gate \"" + r.gate + "\": " + std::to_string(r.statistics.overtopping_waves) + " events in " +
            std::to_string(r.statistics.waves) + " waves, q = " + fmt::format("{:.3g}", r.mean_q) + " m³/s per m";
  c.x_label = "t [s]";
  c.y_label = "cumulative volume V [m³/m]";
  render::Series v{"gate volume", gate.t, gate.volume, render::SeriesStyle::Line, std::nullopt};
  double lo = 0.0, hi = 0.0;
  for (double x : gate.volume) {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  if (hi <= lo) hi = lo + 1e-6;
  render::Band window;
  window.xs = {r.window_start, r.window_end};
  window.lo = {lo, lo};
  window.hi = {hi, hi};
  window.label = "analysis window";
  c.band = window;
  c.series.push_back(std::move(v));
  // Each event drawn from its start to its end at the level it reached.
  render::Series ends{"event ends", {}, {}, render::SeriesStyle::Markers, std::nullopt};
  for (const coastal::OvertoppingEvent& e : r.events) {
    const auto it = std::lower_bound(gate.t.begin(), gate.t.end(), e.end);
    if (it == gate.t.end()) continue;
    ends.xs.push_back(e.end);
    ends.ys.push_back(gate.volume[static_cast<std::size_t>(it - gate.t.begin())]);
  }
  if (!ends.xs.empty()) c.series.push_back(std::move(ends));
  return c;
}

render::ChartSpec volume_exceedance_chart(const OvertoppingReport& r) {
  render::ChartSpec c;
  c.title = "Individual overtopping volumes at gate \"" + r.gate + "\" (N_ow = " + std::to_string(r.statistics.overtopping_waves) +
            ")";
  c.x_label = "volume per event V [m³/m]";
  c.y_label = "P(V_i > V) among overtopping waves [-]";
  c.log_y = true;
  std::vector<double> volumes;
  for (const coastal::OvertoppingEvent& e : r.events) volumes.push_back(e.volume);
  std::sort(volumes.begin(), volumes.end(), std::greater<>());
  render::Series measured{"SPH events (i/(N_ow+1))", {}, {}, render::SeriesStyle::Markers, std::nullopt};
  const double n = static_cast<double>(volumes.size());
  for (std::size_t i = 0; i < volumes.size(); ++i) {
    measured.xs.push_back(volumes[i]);
    measured.ys.push_back((static_cast<double>(i) + 1.0) / (n + 1.0));
  }
  double v_top = volumes.empty() ? 0.0 : volumes.front();
  for (const coastal::OvertoppingVolumeDistribution* d : {&r.eurotop_volumes, &r.measured_weibull})
    if (d->ok) v_top = std::max(v_top, d->max_volume(std::max(2.0, d->probability * r.waves)) * 1.2);
  if (volumes.empty()) c.title += ": no overtopping in " + std::to_string(r.waves) + " waves";
  if (!(v_top > 0.0)) {
    c.x_range = std::array<double, 2>{0.0, 1.0};
    c.y_range = std::array<double, 2>{1e-3, 1.0};
    return c;
  }
  const auto curve = [&](const coastal::OvertoppingVolumeDistribution& d, const std::string& label) {
    render::Series s{label, {}, {}, render::SeriesStyle::Line, std::nullopt};
    for (int i = 0; i <= 200; ++i) {
      const double v = v_top * i / 200.0;
      const double p = d.exceedance(v);
      if (p < 1e-4) break;
      s.xs.push_back(v);
      s.ys.push_back(p);
    }
    return s;
  };
  if (r.eurotop_volumes.ok)
    c.series.push_back(curve(r.eurotop_volumes, "EurOtop (2018) Weibull at its q (b = " + fmt::format("{:.3g}", r.eurotop_volumes.b) +
                                                    ", empirical)"));
  if (r.measured_weibull.ok) c.series.push_back(curve(r.measured_weibull, "EurOtop's shape at the measured q and P_ov"));
  if (!measured.xs.empty()) c.series.push_back(std::move(measured));
  c.y_range = std::array<double, 2>{std::min(1e-2, 0.5 / (n + 1.0)), 1.0};
  return c;
}

render::ChartSpec incident_spectrum_chart(const solver::WaveSpec& waves, const coastal::ReflectionReport& separation) {
  render::ChartSpec c;
  c.title = "Incident spectrum at the gauges: Hm0 = " + fmt::format("{:.3g}", separation.incident_hm0) + " m, Tp = " +
            fmt::format("{:.3g}", separation.incident_tp) + " s, T_m-1,0 = " + fmt::format("{:.3g}", separation.incident_tm10) +
            " s";
  c.x_label = "f [Hz]";
  c.y_label = "variance density S(f) [m²/Hz]";
  render::Series incident{"incident (Mansard & Funke)", {}, {}, render::SeriesStyle::Line, std::nullopt};
  render::Series reflected{"reflected", {}, {}, render::SeriesStyle::Line, std::nullopt};
  for (const coastal::SeparatedBin& b : separation.bins) {
    incident.xs.push_back(b.frequency);
    incident.ys.push_back(b.incident);
    reflected.xs.push_back(b.frequency);
    reflected.ys.push_back(b.reflected);
  }
  if (waves.type == solver::WaveType::Jonswap && waves.period > 0.0) {
    // The JONSWAP density scaled so that its integral over the preset's range is Hm0²/16.
    const double fp = 1.0 / waves.period;
    const double f0 = waves.f_min_over_fp * fp, f1 = waves.f_max_over_fp * fp;
    const int n = 400;
    double integral = 0.0;
    for (int i = 0; i < n; ++i) integral += solver::jonswap_shape(f0 + (i + 0.5) * (f1 - f0) / n, fp, waves.gamma) * (f1 - f0) / n;
    const double scale = integral > 0.0 ? waves.height * waves.height / 16.0 / integral : 0.0;
    render::Series target{"target JONSWAP (Hm0 = " + fmt::format("{:.3g}", waves.height) + " m, Tp = " +
                              fmt::format("{:.3g}", waves.period) + " s, γ = " + fmt::format("{:.3g}", waves.gamma) + ")",
                          {}, {}, render::SeriesStyle::Line, std::nullopt};
    for (int i = 0; i <= n; ++i) {
      const double f = f0 + i * (f1 - f0) / n;
      target.xs.push_back(f);
      target.ys.push_back(scale * solver::jonswap_shape(f, fp, waves.gamma));
    }
    c.series.push_back(std::move(target));
  } else if (waves.type == solver::WaveType::Regular && waves.period > 0.0 && separation.window_end > separation.window_start) {
    // A sine of height H holds H²/8 in the one bin of width 1/(record length) at 1/T.
    const double df = 1.0 / (separation.window_end - separation.window_start);
    c.series.push_back({"target (H = " + fmt::format("{:.3g}", waves.height) + " m at 1/T)", {1.0 / waves.period},
                        {waves.height * waves.height / 8.0 / df}, render::SeriesStyle::Markers, std::nullopt});
  }
  c.series.push_back(std::move(incident));
  c.series.push_back(std::move(reflected));
  return c;
}

std::vector<OvertoppingChart> overtopping_charts(const solver::CaseSpec& spec, const std::vector<OvertoppingReport>& reports,
                                                 const std::vector<GateRecord>& gates,
                                                 const coastal::ReflectionReport* separation) {
  std::vector<OvertoppingChart> charts;
  for (const OvertoppingReport& r : reports)
    for (const GateRecord& g : gates)
      if (g.name == r.gate) {
        charts.push_back({"charts/overtopping_" + r.gate + "_volume.png", cumulative_volume_chart(r, g)});
        charts.push_back({"charts/overtopping_" + r.gate + "_exceedance.png", volume_exceedance_chart(r)});
      }
  if (!reports.empty() && separation && separation->ok && !separation->bins.empty())
    charts.push_back({"charts/incident_spectrum.png", incident_spectrum_chart(spec.waves, *separation)});
  return charts;
}

}  // namespace overtop::app

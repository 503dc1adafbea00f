#include "app/report/overtopping_report.h"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "coastal/overtopping_rate.h"
#include "coastal/weggel.h"
#include "solver/wave_spectrum.h"

namespace overtop::app {
namespace {

// A JSON number, or null for what is not finite (an empty window gives 0/0 ratios).
nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string number(double v) { return fmt::format("{:.4g}", v); }

void append_events_markdown(std::ostringstream& s, const OvertoppingReport& r) {
  s << "### Toe conditions, waves and events\n\n| quantity | value |\n|---|---|\n";
  if (r.incident_hm0 > 0.0)
    s << "| incident Hm0 | " << number(r.incident_hm0) << " m (Mansard & Funke, in " << number(r.separation_depth)
      << " m of water) |\n"
      << "| incident Tp | " << number(r.incident_tp) << " s (peak of the spectrum smoothed over five bins) |\n"
      << "| incident T_m-1,0 | " << number(r.incident_tm10) << " s |\n";
  else
    s << "| incident spectrum | not measured (no Mansard & Funke gauges, or the separation failed) |\n";
  if (r.toe_mean_level) s << "| mean level at the toe | " << number(*r.toe_mean_level) << " m |\n";
  if (r.paddle_mean_position) s << "| paddle's mean position | " << number(*r.paddle_mean_position) << " m |\n";
  s << "| waves N_w | " << r.waves << " (T_m = " << number(r.mean_wave_period) << " s: " << r.waves_source << ") |\n"
    << "| mean q ± 1 standard error | " << number(r.mean_q) << " ± " << number(r.q_standard_error) << " m³/s per m |\n"
    << "| overtopping waves N_ow | " << r.statistics.overtopping_waves << " |\n"
    << "| P_ov = N_ow/N_w | " << number(r.statistics.probability)
    << (r.events_by_wave ? fmt::format(" (N_w = {} complete waves between the toe gauge's zero-down-crossings, "
                                       "moved {:.3g} s to where the gate is quietest)",
                                       r.statistics.waves, r.event_lag)
                         : std::string())
    << " |\n"
    << "| V_max | " << number(r.statistics.max_volume) << " m³/m |\n"
    << "| Σ event volumes | " << number(r.statistics.event_volume) << " m³/m (the gate's rise over the window: "
    << number(r.mean_q * (r.window_end - r.window_start)) << " m³/m) |\n";
  if (r.eurotop_volumes.ok)
    s << "| EurOtop P_ov, N_ow | " << number(r.eurotop_volumes.probability) << ", "
      << number(r.eurotop_volumes.probability * r.waves) << " |\n"
      << "| EurOtop Weibull a, b | " << number(r.eurotop_volumes.a) << " m³/m, " << number(r.eurotop_volumes.b) << " |\n"
      << "| EurOtop V_max | " << number(r.eurotop_volumes.max_volume(r.eurotop_volumes.probability * r.waves))
      << " m³/m |\n";
  else
    s << "| EurOtop volume distribution | " << r.eurotop_volumes.note << " |\n";
  s << "\n";
  if (r.waves > 0 && r.statistics.overtopping_waves == 0)
    s << "**No overtopping in " << r.waves << " waves.**\n\n";
  for (const std::string& c : r.charts) s << "![" << c << "](" << c << ")\n\n";
}

// EurOtop's inputs from the toe conditions: Hm0 = H and T_m-1,0 = T for regular waves.
coastal::EurotopConditions eurotop_conditions(const ToeConditions& toe, double g) {
  coastal::EurotopConditions c;
  c.hm0 = toe.wave_height;
  c.tm10 = toe.wave_period;
  c.crest_freeboard = toe.crest_freeboard;
  c.toe_depth = toe.toe_depth;
  c.cot_alpha = toe.slope;
  c.g = g;
  return c;
}

}  // namespace

std::string steady_window_rule(const coastal::SteadyWindow& w, double ramp_time, double travel_distance) {
  return "from the end of the paddle's ramp (" + fmt::format("{:.3g}", ramp_time) + " s) + the wave front's travel from " +
         "the paddle to the toe (" + fmt::format("{:.3g}", std::max(0.0, travel_distance)) + " m at the linear group " +
         "velocity " + fmt::format("{:.3g}", w.group_velocity) + " m/s for the paddle depth: " + fmt::format("{:.3g}", w.travel_time) +
         " s) + two periods, to the last whole period before the end of the run";
}

double OvertoppingReport::dimensionless_q() const {
  return wave_height > 0.0 ? mean_q / std::sqrt(g * wave_height * wave_height * wave_height) : 0.0;
}
double OvertoppingReport::relative_freeboard() const { return wave_height > 0.0 ? crest_freeboard / wave_height : 0.0; }

OvertoppingReport make_overtopping_report(const std::string& gate, const MeasuredOvertopping& measured,
                                          const std::string& window_rule, const ToeConditions& toe,
                                          const WeggelFormulaSpec& weggel) {
  OvertoppingReport r;
  r.gate = gate;
  r.window_start = measured.window_start;
  r.window_end = measured.window_end;
  r.window_rule = window_rule;
  r.waves = measured.waves;
  r.volume_per_wave = measured.volume_per_wave;
  r.mean_q = measured.mean_q;
  r.wave_height = toe.wave_height;
  r.wave_height_source = toe.wave_height_source;
  r.wave_period = toe.wave_period;
  r.crest_freeboard = toe.crest_freeboard;
  r.toe_depth = toe.toe_depth;
  r.slope = toe.slope;
  r.g = toe.g;

  // Regular waves into formulas fitted to irregular ones: Hm0 = H, T_m-1,0 = T (see
  // eurotop_overtopping.h); the energy-equivalent Hm0 = sqrt(2) H is reported beside it.
  coastal::EurotopConditions c = eurotop_conditions(toe, toe.g);
  r.eurotop = coastal::eurotop_mean_overtopping(c);
  c.hm0 = std::sqrt(2.0) * toe.wave_height;
  r.eurotop_energy_equivalent = coastal::eurotop_mean_overtopping(c);

  // Weggel (1976) as ACES: H0 deshoaled from the toe, run-up by Ahrens & Titus from the toe
  // height, no wind.
  r.weggel_alpha = weggel.alpha.value_or(coastal::weggel_alpha_from_slope(toe.slope));
  r.weggel_q0_star = weggel.q0_star.value_or(0.0);
  if (toe.wave_height > 0.0 && toe.wave_period > 0.0 && toe.toe_depth > 0.0) {
    r.weggel_deepwater_height = coastal::weggel_deepwater_height(toe.wave_height, toe.wave_period, toe.toe_depth, toe.g);
    r.weggel_runup = coastal::ahrens_titus_runup(toe.wave_height, toe.wave_period, toe.toe_depth, toe.slope, toe.g);
  }
  std::string alpha_source = weggel.alpha ? "alpha from the preset" : "alpha from ACES's slope approximation 0.06 - 0.0143 ln(sin theta)";
  if (weggel.q0_star && r.weggel_deepwater_height > 0.0) {
    coastal::WeggelInputs in;
    in.deepwater_height = r.weggel_deepwater_height;
    in.freeboard = toe.crest_freeboard;
    in.runup = r.weggel_runup;
    in.q0_star = *weggel.q0_star;
    in.alpha = r.weggel_alpha;
    in.cot_theta = toe.slope;
    in.g = toe.g;
    r.weggel_q = coastal::weggel_regular(in);
    r.weggel_source = "Q*0 from the preset: " + weggel.source + "; " + alpha_source;
  } else {
    r.weggel_source = "no Weggel q: Q*0 not given (overtopping_formulas.weggel.q0_star; SPM 1984 figs 7-24..7-34, "
                      "not public); " + alpha_source;
  }
  return r;
}

nlohmann::json overtopping_json(const OvertoppingReport& r) {
  nlohmann::json j;
  j["gate"] = r.gate;
  j["window_start_s"] = r.window_start;
  j["window_end_s"] = r.window_end;
  j["window_rule"] = r.window_rule;
  j["waves"] = r.waves;
  j["volume_per_wave_m3_per_m"] = r.volume_per_wave;
  j["mean_q_m3_per_s_per_m"] = r.mean_q;
  j["mean_q_l_per_s_per_m"] = r.mean_q * 1000.0;
  j["wave_height_m"] = r.wave_height;
  j["wave_height_source"] = r.wave_height_source;
  j["wave_period_s"] = r.wave_period;
  j["crest_freeboard_m"] = r.crest_freeboard;
  j["toe_depth_m"] = r.toe_depth;
  j["structure_slope_cot"] = r.slope;
  j["gravity_m_per_s2"] = r.g;
  j["dimensionless_q"] = finite_or_null(r.dimensionless_q());
  j["relative_freeboard"] = finite_or_null(r.relative_freeboard());
  j["conventions"] = "regular waves: Hm0 = H, T_m-1,0 = T";
  j["eurotop"] = {{"equation", r.eurotop.equation},
                  {"q_m3_per_s_per_m", finite_or_null(r.eurotop.q)},
                  {"q_lower", finite_or_null(r.eurotop.q_lower)},
                  {"q_upper", finite_or_null(r.eurotop.q_upper)},
                  {"dimensionless_q", finite_or_null(r.eurotop.dimensionless)},
                  {"note", r.eurotop.note},
                  {"q_energy_equivalent_hm0_m3_per_s_per_m", finite_or_null(r.eurotop_energy_equivalent.q)}};
  j["weggel"] = {{"q_m3_per_s_per_m", r.weggel_q ? nlohmann::json(*r.weggel_q) : nlohmann::json(nullptr)},
                 {"Q0_star", r.weggel_q0_star > 0.0 ? nlohmann::json(r.weggel_q0_star) : nlohmann::json(nullptr)},
                 {"alpha", r.weggel_alpha},
                 {"source", r.weggel_source},
                 {"deepwater_height_m", r.weggel_deepwater_height},
                 {"runup_m", r.weggel_runup},
                 {"dimensionless_q", r.weggel_q && r.wave_height > 0.0
                                         ? finite_or_null(*r.weggel_q / std::sqrt(r.g * std::pow(r.wave_height, 3)))
                                         : nlohmann::json(nullptr)}};
  if (r.irregular) {
    j["conventions"] = "irregular waves: Hm0 and T_m-1,0 of the incident spectrum";
    j["eurotop"]["q_energy_equivalent_hm0_m3_per_s_per_m"] = nullptr;  // a regular-wave convention
  }
  // Issue 25: toe conditions, wave count, sampling uncertainty, events and their distribution.
  j["wave_type"] = r.irregular ? "jonswap" : "regular";
  j["incident_hm0_m"] = r.incident_hm0 > 0.0 ? nlohmann::json(r.incident_hm0) : nlohmann::json(nullptr);
  j["incident_tp_s"] = r.incident_tp > 0.0 ? nlohmann::json(r.incident_tp) : nlohmann::json(nullptr);
  j["incident_tm10_s"] = r.incident_tm10 > 0.0 ? nlohmann::json(r.incident_tm10) : nlohmann::json(nullptr);
  j["mean_wave_period_s"] = r.mean_wave_period;
  j["waves_source"] = r.waves_source;
  j["mean_q_standard_error_m3_per_s_per_m"] = r.q_standard_error;
  j["overtopping_waves"] = r.statistics.overtopping_waves;
  j["overtopping_probability"] = r.statistics.probability;
  j["max_volume_m3_per_m"] = r.statistics.max_volume;
  j["event_volume_m3_per_m"] = r.statistics.event_volume;
  nlohmann::json volumes = nlohmann::json::array();
  for (const coastal::OvertoppingEvent& e : r.events) volumes.push_back(e.volume);
  j["event_volumes_m3_per_m"] = volumes;
  j["event_detection"] = {{"min_volume_m3_per_m", r.event_min_volume},
                          {"min_gap_s", r.event_min_gap},
                          {"method", r.events_by_wave ? "wave_by_wave" : "pause"},
                          {"lag_s", r.events_by_wave ? nlohmann::json(r.event_lag) : nlohmann::json(nullptr)}};
  j["event_waves"] = r.statistics.waves;
  const auto distribution = [](const coastal::OvertoppingVolumeDistribution& d, double n_ow) {
    nlohmann::json v;
    v["ok"] = d.ok;
    v["overtopping_probability"] = d.ok ? nlohmann::json(d.probability) : nlohmann::json(nullptr);
    v["weibull_a_m3_per_m"] = d.ok ? nlohmann::json(d.a) : nlohmann::json(nullptr);
    v["weibull_b"] = d.ok ? nlohmann::json(d.b) : nlohmann::json(nullptr);
    v["max_volume_m3_per_m"] = d.ok ? finite_or_null(d.max_volume(n_ow)) : nlohmann::json(nullptr);
    v["note"] = d.note;
    return v;
  };
  j["eurotop_volumes"] = distribution(r.eurotop_volumes, r.eurotop_volumes.probability * r.waves);
  j["eurotop_volumes"]["overtopping_waves"] = r.eurotop_volumes.ok ? nlohmann::json(r.eurotop_volumes.probability * r.waves)
                                                                  : nlohmann::json(nullptr);
  j["measured_weibull"] = distribution(r.measured_weibull, r.statistics.overtopping_waves);
  if (r.toe_mean_level) j["toe_mean_level_m"] = *r.toe_mean_level;
  if (r.paddle_mean_position) j["paddle_mean_position_m"] = *r.paddle_mean_position;
  j["charts"] = r.charts;
  return j;
}

std::string overtopping_markdown(const std::vector<OvertoppingReport>& reports, const std::string& case_name) {
  std::ostringstream s;
  s << "# Overtopping — " << case_name << "\n\n"
    << "Measured by the SPH run's overtopping gate(s), beside **empirical formulas** for the same conditions "
       "(EurOtop 2018 mean discharge; SPM/Weggel 1976 as ACES implements it). The formulas are fits to "
       "laboratory data, not measurements of this case.\n\n";
  for (const OvertoppingReport& r : reports) {
    s << "## Gate `" << r.gate << "`\n\n"
      << "| quantity | value |\n|---|---|\n"
      << "| steady window | " << fmt::format("{:.4g}", r.window_start) << " – " << fmt::format("{:.4g}", r.window_end) << " s (" << r.waves
      << " whole waves) |\n"
      << "| volume per wave | " << fmt::format("{:.4g}", r.volume_per_wave) << " m³/m |\n"
      << "| mean q | " << fmt::format("{:.4g}", r.mean_q) << " m³/s per m = " << fmt::format("{:.4g}", 1000.0 * r.mean_q) << " l/s per m |\n"
      << (r.irregular ? "| spectral height Hm0 | " : "| wave height H | ") << fmt::format("{:.4g}", r.wave_height) << " m ("
      << r.wave_height_source << ") |\n"
      << (r.irregular ? "| period T_m-1,0 | " : "| period T | ") << fmt::format("{:.4g}", r.wave_period) << " s |\n"
      << "| crest freeboard Rc | " << fmt::format("{:.4g}", r.crest_freeboard) << " m |\n"
      << "| toe depth h | " << fmt::format("{:.4g}", r.toe_depth) << " m |\n"
      << "| structure | " << (r.slope > 0.0 ? "smooth slope 1:" + fmt::format("{:.3g}", r.slope) : std::string("vertical wall"))
      << " |\n"
      << "| Rc/H | " << fmt::format("{:.4g}", r.relative_freeboard()) << " |\n"
      << "| q/sqrt(g H³) | " << fmt::format("{:.4g}", r.dimensionless_q()) << " |\n\n"
      << "| empirical formula | q [m³/s per m] | band | notes |\n|---|---|---|---|\n"
      << "| EurOtop (2018) eq " << r.eurotop.equation << " | " << fmt::format("{:.4g}", r.eurotop.q) << " | " << fmt::format("{:.4g}", r.eurotop.q_lower)
      << " – " << fmt::format("{:.4g}", r.eurotop.q_upper) << " (±1σ of the coefficients) | " << r.eurotop.note << " |\n"
      << (r.irregular ? std::string()
                      : "| EurOtop, energy-equivalent Hm0 = √2·H | " + fmt::format("{:.4g}", r.eurotop_energy_equivalent.q) +
                            " | " + fmt::format("{:.4g}", r.eurotop_energy_equivalent.q_lower) + " – " +
                            fmt::format("{:.4g}", r.eurotop_energy_equivalent.q_upper) +
                            " | sensitivity to the Hm0 convention |\n")
      << "| SPM/Weggel (1976), ACES | " << (r.weggel_q ? fmt::format("{:.4g}", *r.weggel_q) : std::string("–")) << " | – | Q*0 = "
      << (r.weggel_q0_star > 0.0 ? fmt::format("{:.4g}", r.weggel_q0_star) : std::string("not given")) << ", α = " << fmt::format("{:.4g}", r.weggel_alpha)
      << ", H0 = " << fmt::format("{:.4g}", r.weggel_deepwater_height) << " m, run-up R = " << fmt::format("{:.4g}", r.weggel_runup) << " m; "
      << r.weggel_source << " |\n\n";
    if (r.waves == 0)
      s << "**No whole wave in the steady window**: the run ends before " << fmt::format("{:.4g}", r.window_start + r.wave_period)
        << " s, so nothing was measured; lengthen `duration`.\n\n";
    else if (r.eurotop.q > 0.0)
      s << "Measured q over EurOtop's mean: " << fmt::format("{:.3g}", r.mean_q / r.eurotop.q) << ".\n\n";
    s << "Steady window: " << r.window_rule << ".\n\n";
    append_events_markdown(s, r);
  }
  const bool irregular = !reports.empty() && reports.front().irregular;
  s << "## Conventions\n\n";
  if (irregular)
    s << "- Irregular (JONSWAP) waves: EurOtop's formulas take the spectral **Hm0 = 4·sqrt(m0)** and "
         "**T_m-1,0 = m-1/m0** of the incident spectrum, from the Mansard & Funke (1980) separation at the "
         "preset's three gauges when it has them, else the preset's target spectrum; no shoaling correction is "
         "made between the gauges and the toe, so place them in the toe's depth. The number of waves N_w is "
         "the window over the mean zero-crossing period T_m02 = sqrt(m0/m2) of the same spectrum.\n";
  else
    s << "- EurOtop's formulas are written for irregular waves (spectral Hm0 and T_m-1,0 at the toe). These runs "
         "have regular waves, so **Hm0 = H** (the regular wave height) and **T_m-1,0 = T** (its period). For a "
         "sine wave the energy-equivalent spectral height is 4·sqrt(m0) = √2·H; the table gives that value too, "
         "to show how much the choice matters. Either way the comparison is an order-of-magnitude check.\n"
      << "- H is the incident height from the Mansard & Funke (1980) separation when the run has three gauges for "
         "it, otherwise the preset's target height at the paddle; no shoaling correction is made between there "
         "and the toe.\n";
  s << "- Individual events, one per wave at most: with a toe gauge the window is cut into waves at its "
       "zero-down-crossings, moved by the lag (searched over one T_m) at which the gate sees the least flow "
       "across the cuts, and a wave's event is the gate's net rise across it, kept when it is half a particle "
       "(0.45·dr0², m³/m) or more; P_ov counts these complete waves as N_w. Without a toe gauge an event opens "
       "when the gate's cumulative volume has risen by a particle (0.9·dr0²) above its resting level and closes "
       "when it has not risen for 0.2·T_m, which can split one wave's spurts into several events. Either way "
       "water that flows back is not counted. The standard error of q treats the N_w waves as "
       "independent (each overtopping with its event's volume or not at all); wave groups correlate successive "
       "waves, so the true sampling uncertainty is larger.\n"
    << "- EurOtop's volume distribution (smooth slopes): P_ov = exp(−(sqrt(−ln 0.02)·Rc/Ru2%)²) with Ru2% from "
       "eqs 5.1/5.2, Weibull shape b = 0.73 + 55 (q/(g Hm0 T_m-1,0))^0.8 and scale a = q T_m/(P_ov Γ(1 + 1/b)); "
       "V_max = a (ln N_ow)^(1/b). Drawn at EurOtop's q and, with the measured q and P_ov, to compare the "
       "shape alone.\n"
    << "- The ±1σ band moves a and b together by one standard deviation the way that raises (a + σa, b − σb) "
       "or lowers (a − σa, b + σb) q, as the reference CSV's design columns do.\n"
    << "- Smooth slopes: the smaller of eqs 5.10 and 5.11; vertical walls: 7.1 when h/Hm0 > 4, else 7.5 "
       "(h²/(Hm0 L_m-1,0) >= 0.23) or 7.7/7.8 (impulsive); all influence factors γ = 1.\n"
    << "- Weggel: H0 deshoaled from the toe by linear theory, run-up on an infinitely high smooth slope by "
       "Ahrens & Titus (1985), no wind (Cw = 1).\n";
  return s.str();
}

TargetSpectrum jonswap_target(const solver::WaveSpec& w) {
  TargetSpectrum t;
  const std::vector<solver::WaveComponent> comps =
      solver::jonswap_components(w.height, w.period, w.gamma, w.components, w.f_min_over_fp, w.f_max_over_fp, w.seed);
  double m0 = 0.0, m_1 = 0.0, m2 = 0.0;
  for (const solver::WaveComponent& c : comps) {
    const double v = 0.5 * c.amplitude * c.amplitude;
    m0 += v;
    m_1 += v / c.frequency;
    m2 += v * c.frequency * c.frequency;
  }
  if (m0 > 0.0) {
    t.hm0 = 4.0 * std::sqrt(m0);
    t.tm10 = m_1 / m0;
    t.tm02 = std::sqrt(m0 / m2);
  }
  return t;
}

std::optional<ExpectedWindow> expected_overtopping_window(const solver::CaseSpec& spec) {
  if (!spec.structure || spec.waves.type != solver::WaveType::Jonswap || !(spec.waves.period > 0.0) ||
      !(spec.waves.depth > 0.0))
    return std::nullopt;
  bool gate = false;
  for (const solver::ProbeSpec& p : spec.probes) gate = gate || p.type == solver::ProbeType::OvertoppingGate;
  if (!gate) return std::nullopt;
  const double period = spec.waves.period;
  const double ramp = spec.waves.start_time + (spec.waves.ramp_time < 0.0 ? 2.0 * period : spec.waves.ramp_time);
  const coastal::SteadyWindow w = coastal::steady_window(ramp, spec.structure->toe_x - spec.waves.paddle_x, period,
                                                         spec.waves.depth, spec.duration, spec.gravity.norm());
  ExpectedWindow e;
  e.start = w.start;
  e.end = w.end;
  e.mean_period = jonswap_target(spec.waves).tm02;
  e.waves = e.mean_period > 0.0 ? static_cast<int>(std::lround(std::max(0.0, w.end - w.start) / e.mean_period)) : 0;
  return e;
}

std::vector<OvertoppingReport> run_overtopping_reports(const solver::CaseSpec& spec,
                                                       const std::vector<GateRecord>& gates,
                                                       const nlohmann::json& metrics, double end_time,
                                                       const WeggelFormulaSpec& weggel,
                                                       const coastal::ReflectionReport* reflection,
                                                       const coastal::GaugeRecord* toe_record) {
  std::vector<OvertoppingReport> reports;
  const bool irregular = spec.waves.type == solver::WaveType::Jonswap;
  if (!spec.structure || !(spec.waves.type == solver::WaveType::Regular || irregular) || !(spec.waves.period > 0.0))
    return reports;
  const solver::StructureSpec& st = *spec.structure;
  const double g = spec.gravity.norm();
  const double period = spec.waves.period;  // T, or Tp for JONSWAP
  const double ramp = spec.waves.start_time + (spec.waves.ramp_time < 0.0 ? 2.0 * period : spec.waves.ramp_time);
  const double travel = st.toe_x - spec.waves.paddle_x;
  const coastal::SteadyWindow window = coastal::steady_window(ramp, travel, period, spec.waves.depth, end_time, g);
  const std::string window_rule = steady_window_rule(window, ramp, travel);
  const bool separated = reflection && reflection->ok && reflection->incident_hm0 > 0.0;

  ToeConditions toe;
  toe.wave_period = period;
  toe.crest_freeboard = st.crest_height;
  toe.toe_depth = st.still_water_level - st.bed_level;
  toe.slope = st.kind == solver::StructureKind::SlopingWall ? st.slope : 0.0;
  toe.g = g;
  toe.wave_height = spec.waves.height;
  toe.wave_height_source = "target height at the paddle: the run has no Mansard & Funke gauges";
  if (metrics.contains("reflection")) {
    const nlohmann::json& refl = metrics["reflection"];
    const double incident = refl.value("incident_height_m", 0.0);
    if (refl.value("ok", false) && incident > 0.0) {
      toe.wave_height = incident;
      toe.wave_height_source = "incident height from Mansard & Funke (1980), gauges " + refl["gauges"].dump();
    } else {
      toe.wave_height_source = "target height at the paddle: the Mansard & Funke separation failed";
    }
  }
  // JONSWAP: the spectral Hm0 and T_m-1,0 of the incident waves (else of the target spectrum).
  const TargetSpectrum target = irregular ? jonswap_target(spec.waves) : TargetSpectrum{};
  double mean_period = period;
  std::string waves_source = "whole periods T of the regular waves";
  if (irregular) {
    if (separated) {
      toe.wave_height = reflection->incident_hm0;
      toe.wave_period = reflection->incident_tm10;
      toe.wave_height_source = "incident Hm0 and T_m-1,0 from Mansard & Funke (1980), gauges " +
                               (metrics.contains("reflection") ? metrics["reflection"]["gauges"].dump() : std::string("[]"));
      mean_period = reflection->incident_tm02;
      waves_source = "window / T_m02 of the incident spectrum";
    } else {
      toe.wave_height = target.hm0;
      toe.wave_period = target.tm10;
      toe.wave_height_source = "the preset's target spectrum (Hm0, T_m-1,0): no Mansard & Funke separation";
      mean_period = target.tm02;
      waves_source = "window / T_m02 of the target spectrum";
    }
  }

  for (const solver::ProbeSpec& p : spec.probes) {
    if (p.type != solver::ProbeType::OvertoppingGate) continue;
    for (const GateRecord& g_rec : gates) {
      if (g_rec.name != p.name) continue;
      const coastal::OvertoppingRate rate =
          coastal::overtopping_rate(g_rec.t, g_rec.volume, period, window.start, window.end);
      MeasuredOvertopping m;
      m.window_start = rate.window_start;
      m.window_end = rate.window_end;
      m.volume_per_wave = rate.volume_per_wave;
      m.mean_q = rate.mean_discharge;
      m.waves = rate.waves;
      const double length = rate.window_end - rate.window_start;
      if (irregular) {
        // N_w counted from the spectrum's mean period, not from whole Tp (the window's quantum).
        m.waves = mean_period > 0.0 ? static_cast<int>(std::lround(length / mean_period)) : 0;
        m.volume_per_wave = m.waves > 0 ? m.mean_q * length / m.waves : 0.0;
      }
      OvertoppingReport r = make_overtopping_report(p.name, m, window_rule, toe, weggel);
      r.irregular = irregular;
      if (separated) {
        r.incident_hm0 = reflection->incident_hm0;
        r.incident_tp = reflection->incident_tp;
        r.incident_tm10 = reflection->incident_tm10;
        r.separation_depth = spec.reflection.depth > 0.0 ? spec.reflection.depth : spec.waves.depth;
      }
      if (irregular) r.eurotop_energy_equivalent = r.eurotop;  // the √2 H convention is for regular waves
      r.mean_wave_period = mean_period;
      r.waves_source = waves_source;
      // Events: the gate counts whole particles (m/ρ ≈ dr0² each), so one particle that stays over
      // is the smallest event; one that jitters back and forth nets zero and is dropped. With a toe
      // gauge each wave is one event at most (N_w then counts the complete waves at the toe);
      // without one a pause of 0.2 T_m separates the overtopping of successive waves.
      r.event_min_volume = 0.9 * spec.dr0 * spec.dr0;
      r.event_min_gap = 0.2 * mean_period;
      int event_waves = r.waves;
      const std::optional<coastal::WaveByWaveOvertopping> by_wave =
          toe_record && length > 0.0
              ? coastal::wave_by_wave_overtopping(g_rec.t, g_rec.volume, toe_record->t, toe_record->eta,
                                                  rate.window_start, rate.window_end, r.event_min_volume, mean_period)
              : std::nullopt;
      if (by_wave) {
        r.events = by_wave->events;
        r.events_by_wave = true;
        r.event_lag = by_wave->lag;
        event_waves = by_wave->waves;
      } else if (length > 0.0) {
        r.events = coastal::overtopping_events(g_rec.t, g_rec.volume, rate.window_start, rate.window_end,
                                               r.event_min_volume, r.event_min_gap);
      }
      r.statistics = coastal::overtopping_statistics(r.events, event_waves, length);
      r.q_standard_error = r.statistics.q_standard_error;
      const coastal::EurotopConditions c = eurotop_conditions(toe, g);
      r.eurotop_volumes = coastal::eurotop_volume_distribution(c, r.eurotop.q, mean_period);
      const coastal::OvertoppingVolumeDistribution at_measured =
          coastal::eurotop_volume_distribution(c, r.mean_q, mean_period);
      r.measured_weibull = coastal::weibull_volumes(r.mean_q, mean_period, r.statistics.probability, at_measured.b);
      if (r.measured_weibull.ok) r.measured_weibull.note = "EurOtop's b at the measured q; the measured P_ov";
      reports.push_back(std::move(r));
    }
  }
  return reports;
}

}  // namespace overtop::app

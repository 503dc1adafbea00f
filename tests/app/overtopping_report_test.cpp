// The overtopping report from hand-made numbers (no simulation): the steady window, the
// summary.json block's key names and values, the formulas it quotes and overtopping.md.
#include "app/report/overtopping_charts.h"
#include "app/report/overtopping_report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "coastal/eurotop.h"
#include "coastal/weggel.h"

namespace overtop::app {
namespace {

TEST(OvertoppingReport, SteadyWindowRuleSaysItsNumbers) {
  const coastal::SteadyWindow w = coastal::steady_window(3.0, 6.0, 1.5, 0.3, 30.0, 9.81);
  const std::string rule = steady_window_rule(w, 3.0, 6.0);
  EXPECT_NE(rule.find("two periods"), std::string::npos) << rule;
  EXPECT_NE(rule.find("(3 s)"), std::string::npos) << rule;
  EXPECT_NE(rule.find("6 m"), std::string::npos) << rule;
}

TEST(OvertoppingReport, SummaryBlockHasTheInterfaceKeys) {
  MeasuredOvertopping m{10.0, 20.0, 2.0e-3, 1.0e-3, 5};
  ToeConditions toe;
  toe.wave_height = 0.1;
  toe.wave_period = 2.0;
  toe.crest_freeboard = 0.05;
  toe.toe_depth = 0.25;
  toe.slope = 3.0;
  toe.wave_height_source = "target height";
  WeggelFormulaSpec weggel;
  weggel.q0_star = 0.025;
  weggel.source = "ACES User's Guide example 6";
  const OvertoppingReport r = make_overtopping_report("gate", m, "rule", toe, weggel);
  const nlohmann::json j = overtopping_json(r);
  for (const char* key : {"gate", "window_start_s", "window_end_s", "waves", "volume_per_wave_m3_per_m",
                          "mean_q_m3_per_s_per_m", "mean_q_l_per_s_per_m", "wave_height_m", "wave_period_s",
                          "crest_freeboard_m", "dimensionless_q", "relative_freeboard", "eurotop", "weggel"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"equation", "q_m3_per_s_per_m", "q_lower", "q_upper"})
    EXPECT_TRUE(j["eurotop"].contains(key)) << key;
  for (const char* key : {"q_m3_per_s_per_m", "Q0_star", "alpha", "source"})
    EXPECT_TRUE(j["weggel"].contains(key)) << key;
  EXPECT_EQ(j["gate"], "gate");
  EXPECT_EQ(j["waves"], 5);
  EXPECT_DOUBLE_EQ(j["mean_q_l_per_s_per_m"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["relative_freeboard"].get<double>(), 0.5);
  EXPECT_NEAR(j["dimensionless_q"].get<double>(), 1e-3 / std::sqrt(9.81 * 1e-3), 1e-15);

  // The formulas it quotes are the formulas, with Hm0 = H and T_m-1,0 = T.
  coastal::EurotopConditions c;
  c.hm0 = 0.1;
  c.tm10 = 2.0;
  c.crest_freeboard = 0.05;
  c.toe_depth = 0.25;
  c.cot_alpha = 3.0;
  const coastal::EurotopPrediction e = coastal::eurotop_smooth_slope(c);
  EXPECT_EQ(j["eurotop"]["equation"], e.equation);
  EXPECT_DOUBLE_EQ(j["eurotop"]["q_m3_per_s_per_m"].get<double>(), e.q);
  EXPECT_LT(j["eurotop"]["q_lower"].get<double>(), e.q);
  EXPECT_GT(j["eurotop"]["q_upper"].get<double>(), e.q);
  coastal::WeggelInputs in;
  in.deepwater_height = coastal::weggel_deepwater_height(0.1, 2.0, 0.25, 9.81);
  in.runup = coastal::ahrens_titus_runup(0.1, 2.0, 0.25, 3.0, 9.81);
  in.freeboard = 0.05;
  in.q0_star = 0.025;
  in.alpha = coastal::weggel_alpha_from_slope(3.0);
  in.cot_theta = 3.0;
  EXPECT_DOUBLE_EQ(j["weggel"]["q_m3_per_s_per_m"].get<double>(), coastal::weggel_regular(in));
  EXPECT_DOUBLE_EQ(j["weggel"]["alpha"].get<double>(), in.alpha);
  EXPECT_NE(j["weggel"]["source"].get<std::string>().find("example 6"), std::string::npos);

  const std::string md = overtopping_markdown({r}, "sloping");
  EXPECT_NE(md.find("empirical formulas"), std::string::npos);
  EXPECT_NE(md.find("Hm0 = H"), std::string::npos);
  EXPECT_NE(md.find("Steady window: rule"), std::string::npos);
  EXPECT_EQ(md.find("experiment"), std::string::npos);  // formulas, never "experiments"
}

TEST(OvertoppingReport, NoQ0StarGivesNoWeggelQAndSaysWhy) {
  ToeConditions toe;
  toe.wave_height = 0.1;
  toe.wave_period = 2.0;
  toe.crest_freeboard = 0.05;
  toe.toe_depth = 0.25;
  const OvertoppingReport r = make_overtopping_report("gate", {}, "rule", toe, {});
  const nlohmann::json j = overtopping_json(r);
  EXPECT_TRUE(j["weggel"]["q_m3_per_s_per_m"].is_null());
  EXPECT_TRUE(j["weggel"]["Q0_star"].is_null());
  EXPECT_NE(j["weggel"]["source"].get<std::string>().find("not given"), std::string::npos);
  EXPECT_DOUBLE_EQ(j["weggel"]["alpha"].get<double>(), 0.06);  // vertical wall: ACES's α
}

solver::CaseSpec sloping_case() {
  solver::CaseSpec spec;
  spec.waves.type = solver::WaveType::Regular;
  spec.waves.height = 0.08;
  spec.waves.period = 1.2;
  spec.waves.depth = 0.4;
  spec.waves.ramp_time = 2.4;
  spec.waves.paddle_x = 0.0;
  solver::StructureSpec s;
  s.kind = solver::StructureKind::SlopingWall;
  s.toe_x = 4.0;
  s.crest_height = 0.06;
  s.slope = 3.0;
  s.still_water_level = 0.4;
  s.bed_level = 0.1;
  spec.structure = s;
  solver::ProbeSpec gate;
  gate.name = "crest";
  gate.type = solver::ProbeType::OvertoppingGate;
  spec.probes.push_back(gate);
  return spec;
}

// A gate series that gains 3e-3 m³/m per period after t = 2 s, as a steady train would.
GateRecord steady_gate(double period) {
  GateRecord g{"crest", {}, {}};
  for (int k = 0; k <= 400; ++k) {
    const double t = 0.05 * k;
    g.t.push_back(t);
    g.volume.push_back(t < 2.0 ? 0.0 : 3e-3 * (t - 2.0) / period);
  }
  return g;
}

TEST(OvertoppingReport, RunReportUsesTheStructureAndTheTargetHeightWithoutGauges) {
  const solver::CaseSpec spec = sloping_case();
  const std::vector<OvertoppingReport> reports =
      run_overtopping_reports(spec, {steady_gate(1.2)}, nlohmann::json::object(), 20.0, {});
  ASSERT_EQ(reports.size(), 1u);
  const OvertoppingReport& r = reports[0];
  EXPECT_EQ(r.gate, "crest");
  EXPECT_DOUBLE_EQ(r.toe_depth, 0.3);
  EXPECT_DOUBLE_EQ(r.crest_freeboard, 0.06);
  EXPECT_DOUBLE_EQ(r.slope, 3.0);
  EXPECT_DOUBLE_EQ(r.wave_height, 0.08);
  EXPECT_NE(r.wave_height_source.find("target"), std::string::npos);
  EXPECT_GT(r.waves, 0);
  EXPECT_NEAR(r.volume_per_wave, 3e-3, 1e-9);
  EXPECT_NEAR(r.mean_q, 3e-3 / 1.2, 1e-9);
  EXPECT_GE(r.window_start, 2.4 + 2.0 * 1.2);  // past the ramp and two periods
}

TEST(OvertoppingReport, RunReportTakesTheIncidentHeightFromMansardFunke) {
  const nlohmann::json metrics = {
      {"reflection", {{"ok", true}, {"incident_height_m", 0.075}, {"gauges", {"g1", "g2", "g3"}}}}};
  const std::vector<OvertoppingReport> reports =
      run_overtopping_reports(sloping_case(), {steady_gate(1.2)}, metrics, 20.0, {});
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_DOUBLE_EQ(reports[0].wave_height, 0.075);
  EXPECT_NE(reports[0].wave_height_source.find("Mansard & Funke"), std::string::npos);
}

TEST(OvertoppingReport, NoStructureNoReport) {
  solver::CaseSpec spec = sloping_case();
  spec.structure.reset();
  EXPECT_TRUE(run_overtopping_reports(spec, {steady_gate(1.2)}, {}, 20.0, {}).empty());
}

// Issue 25: a JONSWAP run takes Hm0 and T_m-1,0 of the separated incident spectrum as toe
// conditions, counts N_w over T_m02, finds the gate's events and their statistics.
solver::CaseSpec jonswap_case() {
  solver::CaseSpec spec = sloping_case();
  spec.dr0 = 0.01;
  spec.waves.type = solver::WaveType::Jonswap;
  spec.waves.height = 0.08;
  spec.waves.period = 1.2;
  return spec;
}

coastal::ReflectionReport separation() {
  coastal::ReflectionReport r;
  r.ok = true;
  r.incident_hm0 = 0.07;
  r.incident_tp = 1.25;
  r.incident_tm10 = 1.1;
  r.incident_tm02 = 0.9;
  r.window_start = 5.0;
  r.window_end = 20.0;
  for (int k = 1; k <= 40; ++k) r.bins.push_back({0.1 * k, 1e-4 / k, 1e-5 / k});
  return r;
}

// Three overtopping events of 2, 1 and 4 litres per metre after the window starts.
GateRecord three_events() {
  GateRecord g{"crest", {}, {}};
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.02 * k;
    double v = 0.0;
    for (const auto& [start, volume] : {std::pair{9.0, 2e-3}, std::pair{12.0, 1e-3}, std::pair{15.5, 4e-3}})
      v += volume * std::clamp((t - start) / 0.3, 0.0, 1.0);
    g.t.push_back(t);
    g.volume.push_back(v);
  }
  return g;
}

TEST(OvertoppingReport, JonswapRunUsesTheIncidentSpectrumAndCountsEvents) {
  const nlohmann::json metrics = {{"reflection", {{"ok", true}, {"incident_height_m", 0.07}, {"gauges", {"g1", "g2", "g3"}}}}};
  const coastal::ReflectionReport sep = separation();
  const std::vector<OvertoppingReport> reports =
      run_overtopping_reports(jonswap_case(), {three_events()}, metrics, 20.0, {}, &sep);
  ASSERT_EQ(reports.size(), 1u);
  const OvertoppingReport& r = reports[0];
  EXPECT_TRUE(r.irregular);
  EXPECT_DOUBLE_EQ(r.wave_height, 0.07);
  EXPECT_DOUBLE_EQ(r.wave_period, 1.1);  // T_m-1,0 for EurOtop
  EXPECT_DOUBLE_EQ(r.incident_tp, 1.25);
  EXPECT_DOUBLE_EQ(r.mean_wave_period, 0.9);
  const double length = r.window_end - r.window_start;
  EXPECT_EQ(r.waves, static_cast<int>(std::lround(length / 0.9)));
  ASSERT_EQ(r.statistics.overtopping_waves, 3);
  EXPECT_NEAR(r.statistics.max_volume, 4e-3, 1e-12);
  EXPECT_NEAR(r.statistics.probability, 3.0 / r.waves, 1e-12);
  EXPECT_NEAR(r.mean_q, 7e-3 / length, 1e-9);
  EXPECT_GT(r.q_standard_error, 0.0);
  EXPECT_TRUE(r.eurotop_volumes.ok) << r.eurotop_volumes.note;
  EXPECT_TRUE(r.measured_weibull.ok);
  EXPECT_NEAR(r.measured_weibull.probability, r.statistics.probability, 1e-12);

  nlohmann::json j = overtopping_json(r);
  EXPECT_EQ(j["wave_type"], "jonswap");
  EXPECT_EQ(j["overtopping_waves"], 3);
  EXPECT_EQ(j["event_volumes_m3_per_m"].size(), 3u);
  EXPECT_TRUE(j["eurotop"]["q_energy_equivalent_hm0_m3_per_s_per_m"].is_null());
  EXPECT_FALSE(j.contains("toe_mean_level_m"));  // only when the run measures it
  OvertoppingReport with_level = r;
  with_level.toe_mean_level = 0.398;
  with_level.paddle_mean_position = 0.004;
  j = overtopping_json(with_level);
  EXPECT_DOUBLE_EQ(j["toe_mean_level_m"].get<double>(), 0.398);
  EXPECT_DOUBLE_EQ(j["paddle_mean_position_m"].get<double>(), 0.004);
  const std::string md = overtopping_markdown({with_level}, "irregular");
  EXPECT_NE(md.find("mean level at the toe | 0.398 m"), std::string::npos) << md;
  EXPECT_NE(md.find("overtopping waves N_ow | 3"), std::string::npos) << md;
  EXPECT_NE(md.find("Irregular (JONSWAP) waves"), std::string::npos);

  const render::ChartSpec exceedance = volume_exceedance_chart(r);
  EXPECT_TRUE(exceedance.log_y);
  ASSERT_FALSE(exceedance.series.empty());
  const render::Series& measured = exceedance.series.back();
  EXPECT_EQ(measured.xs, (std::vector<double>{r.events[2].volume, r.events[0].volume, r.events[1].volume}));
  EXPECT_EQ(measured.ys, (std::vector<double>{0.25, 0.5, 0.75}));
  const render::ChartSpec spectrum = incident_spectrum_chart(jonswap_case().waves, sep);
  // The target's integral over the preset's range is Hm0²/16 (midpoint rule: 0.5 %).
  const render::Series& target = spectrum.series.front();
  double m0 = 0.0;
  for (std::size_t i = 1; i < target.xs.size(); ++i)
    m0 += 0.5 * (target.ys[i] + target.ys[i - 1]) * (target.xs[i] - target.xs[i - 1]);
  EXPECT_NEAR(4.0 * std::sqrt(m0), 0.08, 0.005 * 0.08);
}

TEST(OvertoppingReport, WithAToeGaugeEachWaveIsOneEventAtMost) {
  // Every wave (T = 0.9 s at the toe gauge) sends its water over in two spurts 0.35 s apart: the
  // pause rule (0.2 T_m = 0.18 s) sees two events a wave, P_ov near 2; tied to the toe's waves,
  // one each.
  GateRecord gate{"crest", {}, {}};
  coastal::GaugeRecord toe;
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.02 * k;
    double v = 0.0;
    for (double start = 0.5; start < 20.0; start += 0.9)
      for (double spurt : {0.0, 0.35}) v += 5e-4 * std::clamp((t - start - spurt) / 0.06, 0.0, 1.0);
    gate.t.push_back(t);
    gate.volume.push_back(v);
    toe.t.push_back(t);
    toe.eta.push_back(0.04 * std::cos(2.0 * M_PI * t / 0.9));
  }
  const coastal::ReflectionReport sep = separation();
  const OvertoppingReport by_pause = run_overtopping_reports(jonswap_case(), {gate}, {}, 20.0, {}, &sep).at(0);
  EXPECT_FALSE(by_pause.events_by_wave);
  EXPECT_GT(by_pause.statistics.probability, 1.5);
  const OvertoppingReport r = run_overtopping_reports(jonswap_case(), {gate}, {}, 20.0, {}, &sep, &toe).at(0);
  EXPECT_TRUE(r.events_by_wave);
  const double length = r.window_end - r.window_start;
  // Complete waves between crossings 0.9 s apart inside the window: one fewer than the crossings.
  EXPECT_NEAR(r.statistics.waves, length / 0.9, 1.0);
  EXPECT_EQ(r.statistics.overtopping_waves, r.statistics.waves);
  EXPECT_DOUBLE_EQ(r.statistics.probability, 1.0);
  for (const coastal::OvertoppingEvent& e : r.events) EXPECT_NEAR(e.volume, 1e-3, 1e-12);
  const nlohmann::json j = overtopping_json(r);
  EXPECT_EQ(j["event_detection"]["method"], "wave_by_wave");
  EXPECT_TRUE(j["event_detection"]["lag_s"].is_number());
  EXPECT_EQ(j["event_waves"], r.statistics.waves);
  EXPECT_EQ(overtopping_json(by_pause)["event_detection"]["method"], "pause");
  EXPECT_TRUE(overtopping_json(by_pause)["event_detection"]["lag_s"].is_null());
  const std::string md = overtopping_markdown({r}, "spurts");
  EXPECT_NE(md.find("complete waves between the toe gauge's zero-down-crossings"), std::string::npos) << md;
}

TEST(OvertoppingReport, NoOvertoppingIsZerosAndSaysHowManyWaves) {
  GateRecord flat{"crest", {}, {}};
  for (int k = 0; k <= 1000; ++k) {
    flat.t.push_back(0.02 * k);
    flat.volume.push_back(0.0);
  }
  const coastal::ReflectionReport sep = separation();
  const std::vector<OvertoppingReport> reports = run_overtopping_reports(jonswap_case(), {flat}, {}, 20.0, {}, &sep);
  ASSERT_EQ(reports.size(), 1u);
  const nlohmann::json j = overtopping_json(reports[0]);
  EXPECT_EQ(j["mean_q_m3_per_s_per_m"], 0.0);
  EXPECT_EQ(j["overtopping_waves"], 0);
  EXPECT_EQ(j["overtopping_probability"], 0.0);
  EXPECT_EQ(j["max_volume_m3_per_m"], 0.0);
  EXPECT_EQ(j["mean_q_standard_error_m3_per_s_per_m"], 0.0);
  const std::string md = overtopping_markdown(reports, "flat");
  EXPECT_NE(md.find("**No overtopping in " + std::to_string(reports[0].waves) + " waves.**"), std::string::npos) << md;
  EXPECT_NE(volume_exceedance_chart(reports[0]).title.find("no overtopping in"), std::string::npos);
}

}  // namespace
}  // namespace overtop::app

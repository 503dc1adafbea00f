#include "app/compare/report.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

namespace overtop::app {

const std::vector<ReportRow>& report_rows() {
  static const std::vector<ReportRow> rows = {
      {"surface_velocity_rms_mean", "m/s",
       "free-surface velocity noise: RMS over surface particles of each one's velocity minus a linear fit of its "
       "neighbours'"},
      {"surface_pressure_rms_mean", "-", "free-surface pressure noise, the same for pressure, over ρ₀ g d"},
      {"detached_mean", "-", "particles with fewer than 5 neighbours (spray, or noise that threw them off)"},
      {"surface_level_rms_mean", "m", "RMS of the surface height about its mean level (ripples the noise makes)"},
      {"kinetic_energy_mean", "J/m", "kinetic energy per metre of width (a tank at rest should have none)"},
      {"max_speed_in_window", "m/s", "largest particle speed in the window"},
      {"mean_q_m3_per_s_per_m", "m³/s per m", "mean overtopping discharge q over the steady window (first overtopping gate)", true},
      {"volume_per_wave_m3_per_m", "m³/m", "overtopping volume per wave over the steady window (first overtopping gate)", true},
      {"fluid_volume_change", "-", "fluid volume at the end over the start, minus 1"},
      {"fluid_particles_final", "-", "fluid particles at the end (particles leave through open sides)"},
      {"steps", "-", "time steps taken"},
      {"wall_time_s", "s", "wall time spent stepping and recording this member"},
  };
  return rows;
}

namespace {

nlohmann::json value_of(const nlohmann::json& summary, const std::string& key) {
  if (summary.contains(key)) return summary[key];
  if (summary.contains("metrics") && summary["metrics"].contains(key)) return summary["metrics"][key];
  return nullptr;
}

std::string number_text(const nlohmann::json& v) {
  if (!v.is_number()) return "–";
  if (v.is_number_integer() || v.is_number_unsigned()) return std::to_string(v.get<long long>());
  return fmt::format("{:.4g}", v.get<double>());
}

std::string ratio_text(const nlohmann::json& r) {
  if (!r.is_number()) return "";
  return fmt::format(" (×{:.3g})", r.get<double>());
}

std::string inline_code(const std::string& s) { return "`" + s + "`"; }

}  // namespace

nlohmann::json compare_report_json(const CompareReportSpec& spec, const std::vector<ReportMember>& members) {
  nlohmann::json report;
  report["case"] = spec.case_name;
  report["command"] = spec.command;
  report["kind"] = spec.kind;
  if (!spec.swept_key.empty()) report["swept_key"] = spec.swept_key;
  report["sets"] = spec.sets;
  report["noise_window_start_s"] = spec.noise_window_start;
  report["status"] = spec.status;
  if (!spec.message.empty()) report["message"] = spec.message;
  report["wall_time_s"] = spec.wall_time_s;
  report["frames"] = spec.frames;
  report["video"] = spec.video ? nlohmann::json("compare.mp4") : nlohmann::json(nullptr);
  if (!spec.video_note.empty()) report["video_note"] = spec.video_note;
  report["ranks"] = spec.ranks;
  report["charts"] = spec.charts;

  nlohmann::json list = nlohmann::json::array();
  for (const ReportMember& m : members) {
    nlohmann::json j;
    j["label"] = m.label;
    j["folder"] = m.folder;
    j["overrides"] = m.overrides;
    if (!m.swept_text.empty()) j["swept_value"] = m.swept_text;
    j["status"] = m.summary.value("status", "failed");
    if (m.summary.contains("message")) j["message"] = m.summary["message"];
    if (m.summary.contains("surface_viscosity")) j["surface_viscosity"] = m.summary["surface_viscosity"];
    list.push_back(j);
  }
  report["members"] = list;

  nlohmann::json table = nlohmann::json::array();
  for (const ReportRow& row : report_rows()) {
    nlohmann::json values = nlohmann::json::array(), ratios = nlohmann::json::array();
    for (const ReportMember& m : members) values.push_back(value_of(m.summary, row.key));
    if (row.only_when_present &&
        std::none_of(values.begin(), values.end(), [](const nlohmann::json& v) { return v.is_number(); }))
      continue;
    for (const nlohmann::json& v : values) {
      const nlohmann::json& first = values.front();
      const bool usable = v.is_number() && first.is_number() && first.get<double>() != 0.0;
      ratios.push_back(usable ? nlohmann::json(v.get<double>() / first.get<double>()) : nlohmann::json(nullptr));
    }
    table.push_back({{"metric", row.key}, {"unit", row.unit}, {"values", values}, {"ratios", ratios}});
  }
  report["table"] = table;
  return report;
}

std::string compare_report_markdown(const nlohmann::json& report) {
  std::ostringstream md;
  const std::string name = report.value("case", "");
  const auto& members = report["members"];
  md << "# Compare: " << name << "\n\n";
  md << inline_code(report.value("command", "")) << "\n\n";
  const int ranks = report.value("ranks", 1);
  md << members.size() << " runs of the same preset, from the same initial particles, "
     << (ranks > 1 ? fmt::format("spread over {} MPI ranks (each member whole on one rank)", ranks)
                   : std::string("advanced together output instant by output instant"))
     << ". Status: " << report.value("status", "");
  if (report.contains("message")) md << " (" << report["message"].get<std::string>() << ")";
  md << ". Wall time of the whole compare: " << number_text(report["wall_time_s"]) << " s";
  if (report.value("frames", 0) > 0) md << "; " << report["frames"].get<int>() << " frames in `compare.mp4`";
  md << ".\n\n";
  if (report.contains("video_note")) md << report["video_note"].get<std::string>() << ".\n\n";

  md << "## Members\n\n";
  for (std::size_t k = 0; k < members.size(); ++k) {
    const auto& m = members[k];
    md << k + 1 << ". **" << m["label"].get<std::string>() << "** — `" << m["folder"].get<std::string>()
       << "/` — " << m["status"].get<std::string>();
    if (m.contains("message")) md << " (" << m["message"].get<std::string>() << ")";
    std::vector<std::string> overrides = m["overrides"].get<std::vector<std::string>>();
    if (!overrides.empty()) {
      md << " — overrides:";
      for (const std::string& o : overrides) md << " " << inline_code("--set " + o);
    }
    md << "\n";
  }
  const auto sets = report["sets"].get<std::vector<std::string>>();
  if (!sets.empty()) {
    md << "\nEvery member also had:";
    for (const std::string& s : sets) md << " " << inline_code("--set " + s);
    md << "\n";
  }

  const std::string window = fmt::format("{:g}", report.value("noise_window_start_s", 0.0));
  md << "\n## How to read it\n\n"
     << "Each noise value is a time average over the preset's noise window (t ≥ " << window
     << " s, shaded on the charts) of what the member's `diagnostics.csv` holds at every output instant; "
     << "it is the `metrics` block of the member's `summary.json`. In brackets: the ratio to member 1 "
     << "(×0.5 = half of member 1's value). Free-surface noise shows as velocity and pressure deviations "
     << "of surface particles from a smooth (linear) fit of their neighbours, as detached particles and as "
     << "kinetic energy in water that should be at rest; surface viscosity should make them smaller while "
     << "the volume change stays near zero. The time series are in `charts/`, the pictures in "
     << "`compare.mp4`; each member's own folder is complete, as `overtop run` writes it.\n\n";

  md << "| metric | unit |";
  for (std::size_t k = 0; k < members.size(); ++k) md << " " << k + 1 << ": " << members[k]["label"].get<std::string>() << " |";
  md << "\n| --- | --- |";
  for (std::size_t k = 0; k < members.size(); ++k) md << " ---: |";
  md << "\n";
  for (const auto& row : report["table"]) {
    md << "| " << row["metric"].get<std::string>() << " | " << row["unit"].get<std::string>() << " |";
    for (std::size_t k = 0; k < row["values"].size(); ++k)
      md << " " << number_text(row["values"][k]) << (k > 0 ? ratio_text(row["ratios"][k]) : "") << " |";
    md << "\n";
  }
  md << "\nWhat the rows are:\n\n";
  for (const ReportRow& r : report_rows()) md << "- `" << r.key << "` [" << r.unit << "]: " << r.meaning << "\n";
  return md.str();
}

}  // namespace overtop::app

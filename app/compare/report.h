#pragma once
// report.json and report.md of a compare folder: one table — metric, each member's value, and
// its ratio to the first member — built from the members' summary.json files, plus what the
// members were. Plain functions of plain data, so they are tested without running anything.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace overtop::app {

struct ReportMember {
  std::string label;
  std::string folder;                   // relative to the compare folder: "runs/sv-off"
  std::vector<std::string> overrides;   // its own --set arguments
  std::string swept_text;
  nlohmann::json summary;               // its summary.json
};

struct CompareReportSpec {
  std::string case_name;
  std::string command;                  // the command line, for people
  std::string kind;                     // "surface_viscosity_on_off" | "nu_s_sweep" | "key_sweep"
  std::string swept_key;
  std::vector<std::string> sets;        // the user's --set, applied to every member
  double noise_window_start = 0.0;      // s
  std::string status;                   // "completed" | "interrupted" | "failed"
  std::string message;
  double wall_time_s = 0.0;             // the whole compare
  int frames = 0;                       // frames of compare.mp4
  bool video = true;
  std::string video_note;               // why there is no compare.mp4, when one was asked for
  int ranks = 1;                        // MPI ranks the members were spread over
  std::vector<std::string> charts;      // files, relative to the compare folder
};

/// One table row: a summary key, its unit, and what it means.
struct ReportRow {
  std::string key;     // "surface_velocity_rms_mean", "wall_time_s", "steps" …
  std::string unit;
  std::string meaning;
  bool only_when_present = false;  // left out of the table when no member has it (overtopping)
};
const std::vector<ReportRow>& report_rows();

/// report.json: {"case", "command", "kind", "swept_key", "members": [...], "table": [{"metric",
/// "unit", "values": [...], "ratios": [...]}], "wall_time_s", "frames", "status", ...}.
/// A ratio is null where the first member's value is 0 or a value is missing.
nlohmann::json compare_report_json(const CompareReportSpec& spec, const std::vector<ReportMember>& members);

/// report.md from report.json: what ran, how to read it, and the table.
std::string compare_report_markdown(const nlohmann::json& report);

}  // namespace overtop::app

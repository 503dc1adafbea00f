#include "app/compare/outputs.h"

#include <fstream>
#include <stdexcept>

#include "app/compare/charts.h"
#include "app/compare/report.h"
#include "app/io/atomic_file.h"
#include "render/frame.h"
#include "render/frame_renderer.h"
#include "render/png_writer.h"

namespace overtop::app {
namespace {

namespace fs = std::filesystem;

void write_text(const fs::path& path, const std::string& text) { write_file_atomically(path, text); }

nlohmann::json read_json_file(const fs::path& path) {
  std::ifstream f(path);
  if (!f) return nlohmann::json::object();
  try {
    return nlohmann::json::parse(f);
  } catch (const std::exception&) {
    return nlohmann::json::object();
  }
}

const char* kind_name(CompareKind k) {
  switch (k) {
    case CompareKind::SurfaceViscosityOnOff: return "surface_viscosity_on_off";
    case CompareKind::SurfaceViscositySweep: return "nu_s_sweep";
    case CompareKind::KeySweep: return "key_sweep";
  }
  return "";
}

}  // namespace

void write_compare_outputs(const ComparePlan& plan, const CompareOptions& options,
                           const std::vector<fs::path>& folders, const CompareRunInfo& info,
                           CompareOutcome& outcome) {
  const Preset& base = plan.base;
  std::vector<ChartMember> chart_members;
  std::vector<ReportMember> report_members;
  for (std::size_t k = 0; k < plan.members.size(); ++k) {
    const CompareMember& m = plan.members[k];
    nlohmann::json summary = read_json_file(folders[k] / "summary.json");
    if (summary.empty())  // a member that never started (the study was stopped before its turn)
      summary = {{"status", "not run"}, {"message", "the compare stopped before this member started"}};
    ChartMember cm{m.label, folders[k], m.swept_value, m.swept_text,
                   summary.contains("metrics") ? summary["metrics"] : nlohmann::json::object()};
    if (summary.contains("overtopping")) cm.overtopping = summary["overtopping"];
    if (summary.contains("surface_viscosity") && summary["surface_viscosity"].contains("enabled"))
      cm.surface_viscosity = summary["surface_viscosity"]["enabled"].get<bool>();
    chart_members.push_back(std::move(cm));
    report_members.push_back({m.label, fs::relative(folders[k], outcome.folder).generic_string(), m.overrides,
                              m.swept_text, summary});
  }
  CompareChartsSpec charts_spec;
  charts_spec.case_name = base.spec.name;
  charts_spec.noise_window_start = base.spec.noise_window_start;
  for (const auto& p : base.spec.probes) charts_spec.probes.push_back(p.name);
  charts_spec.references = base.references;
  charts_spec.sweep = plan.is_sweep();
  charts_spec.swept_key = plan.swept_key;
  charts_spec.swept_nu_s = plan.kind == CompareKind::SurfaceViscositySweep;

  // Drawn after every render thread (and its GL and ImGui contexts) has gone, so that only one
  // thread ever uses ImGui's global context at a time.
  std::vector<std::string> chart_files;
  std::string chart_problem;
  try {
    const std::vector<NamedChart> charts = compare_charts(charts_spec, chart_members);
    fs::create_directories(outcome.folder / "charts");
    render::FrameRenderer chart_renderer(kCompareChartWidth, kCompareChartHeight);
    render::Frame frame;
    for (const NamedChart& c : charts) {
      chart_renderer.draw_chart(c.spec, kCompareChartWidth, kCompareChartHeight, frame);
      render::write_png((outcome.folder / c.file).string(), frame);
      chart_files.push_back(c.file);
    }
  } catch (const std::exception& e) {
    chart_problem = std::string("charts failed: ") + e.what();
  }

  CompareReportSpec report_spec;
  report_spec.case_name = base.spec.name;
  report_spec.command = options.command;
  report_spec.kind = kind_name(plan.kind);
  report_spec.swept_key = plan.swept_key;
  report_spec.sets = plan.sets;
  report_spec.noise_window_start = base.spec.noise_window_start;
  report_spec.status = status_name(outcome.status);
  report_spec.message = outcome.message;
  if (!chart_problem.empty())
    report_spec.message += (report_spec.message.empty() ? "" : "; ") + chart_problem;
  report_spec.wall_time_s = info.wall_time_s;
  report_spec.frames = info.frames;
  report_spec.video = info.video;
  report_spec.video_note = info.video_note;
  report_spec.ranks = info.ranks;
  report_spec.charts = chart_files;
  const nlohmann::json report = compare_report_json(report_spec, report_members);
  write_text(outcome.folder / "report.json", report.dump(2) + "\n");
  write_text(outcome.folder / "report.md", compare_report_markdown(report));

  if (!chart_problem.empty() && outcome.status == RunStatus::Completed) {
    outcome.status = RunStatus::Failed;
    outcome.message = chart_problem;
  }
}

}  // namespace overtop::app

#include "app/gui/gui_state.h"

#include <fmt/format.h>

#include <algorithm>

#include "app/preset/camera_view.h"
#include "app/run/run_case.h"
#include "render/probe_readout.h"
#include "solver/enum_names.h"
#include "solver/spec.h"

namespace overtop::app {

namespace {

// A JSON number for --set that reads back as the same double ({fmt}'s shortest round trip).
std::string json_number(double v) { return fmt::format("{}", v); }

// edit_sets()'s line for surface viscosity, which the split view replaces per member.
constexpr std::size_t kSurfaceViscositySet = 2;

}  // namespace

GuiState::GuiState(std::vector<std::string> sets, bool real_time) : sets_(std::move(sets)), real_time_(real_time) {}

std::vector<std::string> GuiState::edit_sets() const {
  std::vector<std::string> s;
  s.push_back(fmt::format("solver.scheme={}", solver::name_of(solver::kSchemeNames, edits_.scheme)));
  s.push_back("dr0=" + json_number(edits_.dr0));
  s.push_back(std::string("surface_viscosity.enabled=") + (edits_.surface_viscosity ? "true" : "false"));
  if (edits_.nu_s_edited) s.push_back("surface_viscosity.nu=" + json_number(edits_.nu_s));
  return s;
}

std::optional<Preset> GuiState::load(const std::vector<std::string>& extra) {
  std::vector<std::string> all = sets_;
  all.insert(all.end(), extra.begin(), extra.end());
  LoadResult r = load_preset(preset_file_, all);
  if (!r.ok()) {
    error_ = format_problems(r.problems);
    return std::nullopt;
  }
  // As `run` prints them, but once per change: a restart reloads the same preset.
  std::string warnings = format_warnings(r.warnings);
  if (warnings != warnings_) std::fprintf(stderr, "%s", warnings.c_str());
  warnings_ = std::move(warnings);
  return std::move(r.preset);
}

bool GuiState::open(const std::string& path) {
  const std::string previous = preset_file_;
  preset_file_ = path;
  std::optional<Preset> p = load({});
  if (!p) {
    preset_file_ = previous;
    return false;
  }
  error_.clear();
  const solver::CaseSpec& spec = p->spec;
  edits_.scheme = spec.solver.scheme;
  edits_.dr0 = spec.dr0;
  edits_.surface_viscosity = spec.surface_viscosity.enabled;
  // ν_S as it would be with surface viscosity on, so that switching it on shows the value used.
  solver::CaseSpec on = spec;
  on.surface_viscosity.enabled = true;
  edits_.nu_s = solver::resolved_surface_viscosity(on);
  edits_.nu_s_edited = false;
  view_ = resolve_render_spec(*p);
  range_auto_ = !p->output.range_given;
  // The preset's camera and chart strip to begin with; the View panel changes them.
  camera_ = "whole flume";
  if (view_.follow) camera_ = "follow " + view_.follow->probe;
  else if (view_.view) camera_ = "preset's view";
  charts_.clear();
  for (const OutputSpec::ChartSeries& c : p->output.charts) charts_.push_back(c.probe + "." + c.column);
  case_name_ = spec.name;
  ++opened_;
  return restart();
}

void GuiState::add_set(const std::string& key_value) { sets_.push_back(key_value); }

bool GuiState::restart() {
  if (preset_file_.empty()) {
    error_ = "no preset open: type its path in Case and press Open";
    return false;
  }
  std::vector<std::string> extra = edit_sets();
  std::vector<Preset> members;
  std::vector<render::OverlayInfo> infos;
  if (edits_.split) {
    for (bool on : {false, true}) {
      extra[kSurfaceViscositySet] = std::string("surface_viscosity.enabled=") + (on ? "true" : "false");
      std::optional<Preset> p = load(extra);
      if (!p) return false;
      const double nu = solver::resolved_surface_viscosity(p->spec);
      infos.push_back(overlay_info(*p, on ? "surface viscosity on, ν_S = " + fmt::format("{:.3g}", nu) + " m²/s"
                                           : "surface viscosity off"));
      members.push_back(std::move(*p));
    }
  } else {
    std::optional<Preset> p = load(extra);
    if (!p) return false;
    infos.push_back(overlay_info(*p, ""));
    members.push_back(std::move(*p));
  }
  error_.clear();
  preset_ = members.back();
  if (range_auto_) auto_range();
  solver_.post(GuiRestart{std::move(members), true});
  const std::uint64_t generation = solver_.generation();
  infos_[generation] = std::move(infos);
  while (infos_.size() > 1 && infos_.begin()->first + 1 < generation && (!shown_ || infos_.begin()->first != shown_->generation))
    infos_.erase(infos_.begin());
  return true;
}

bool GuiState::set_surface_viscosity(bool on) {
  edits_.surface_viscosity = on;
  return restart();
}

bool GuiState::set_split(bool on) {
  edits_.split = on;
  return restart();
}

void GuiState::edit_scheme(solver::SchemeKind scheme) { edits_.scheme = scheme; }

void GuiState::edit_dr0(double dr0) { edits_.dr0 = dr0; }

void GuiState::edit_nu_s(double nu_s) {
  edits_.nu_s = std::max(0.0, nu_s);
  edits_.nu_s_edited = true;
}

void GuiState::play() { solver_.post(GuiPlay{}); }

void GuiState::pause() { solver_.post(GuiPause{}); }

void GuiState::step() { solver_.post(GuiStep{}); }

void GuiState::toggle_play() {
  if (solver_.status().phase == GuiRunPhase::Playing) pause();
  else play();
}

void GuiState::set_field(solver::Field field) {
  view_.field = field;
  auto_range();
}

void GuiState::set_range(float min, float max) {
  view_.range.min = min;
  view_.range.max = max;
  range_auto_ = false;
}

void GuiState::auto_range() {
  if (!preset_) return;
  Preset p = *preset_;
  p.output.range_given = false;
  p.output.render.field = view_.field;
  p.output.render.range.log = false;
  view_.range = resolve_render_spec(p).range;
  range_auto_ = true;
}

std::vector<std::string> GuiState::camera_choices() const {
  std::vector<std::string> names{"whole flume"};
  if (!preset_) return names;
  const solver::CaseSpec& spec = preset_->spec;
  if (preset_->output.render.view) names.push_back("preset's view");
  for (const char* target : {"structure", "gate"})
    if (target_box(spec, target)) names.push_back(target);
  for (const solver::ProbeSpec& p : spec.probes) {
    names.push_back(p.name);
    if (p.type == solver::ProbeType::SurgeFront) names.push_back("follow " + p.name);
  }
  return names;
}

bool GuiState::set_camera(const std::string& name) {
  if (!preset_) return false;
  const solver::CaseSpec& spec = preset_->spec;
  if (name == "whole flume") {
    view_.view.reset();
    view_.follow.reset();
  } else if (name == "preset's view") {
    if (!preset_->output.render.view) return false;
    view_.view = preset_->output.render.view;
    view_.follow.reset();
  } else if (name.rfind("follow ", 0) == 0) {
    std::optional<render::FollowFront> f = follow_front(spec, name.substr(7));
    if (!f) return false;
    view_.follow = f;
    view_.view.reset();
  } else {
    std::optional<render::Region> r = named_view(spec, name, default_view_margin(spec));
    if (!r) return false;
    view_.view = r;
    view_.follow.reset();
  }
  camera_ = name;
  return true;
}

std::vector<std::string> GuiState::chart_choices() const {
  std::vector<std::string> names;
  const auto& members = plots_.members();
  if (members.empty()) return names;
  for (const PlotSeries& s : members[0])
    if (!s.probe.empty()) names.push_back(s.probe + "." + s.column);
  return names;
}

bool GuiState::chart_shown(const std::string& probe_column) const {
  return std::find(charts_.begin(), charts_.end(), probe_column) != charts_.end();
}

bool GuiState::set_chart(const std::string& probe_column, bool on) {
  if (!preset_) return false;
  bool known = false;
  for (const solver::ProbeSpec& ps : preset_->spec.probes)
    if (const auto probe = solver::make_probe(ps, preset_->spec))
      for (const solver::ProbeColumn& c : probe->columns()) known = known || ps.name + "." + c.name == probe_column;
  if (!known) return false;
  const auto it = std::find(charts_.begin(), charts_.end(), probe_column);
  if (on && it == charts_.end()) charts_.push_back(probe_column);
  if (!on && it != charts_.end()) charts_.erase(it);
  return true;
}

render::ChartStrip GuiState::chart_strip() const {
  render::ChartStrip strip;
  strip.t_end = preset_ ? preset_->spec.duration : 1.0;
  const auto& members = plots_.members();
  const std::vector<float>& t = plots_.times().values;
  for (const std::string& name : charts_)
    for (std::size_t k = 0; k < members.size(); ++k)
      for (const PlotSeries& s : members[k]) {
        if (s.probe.empty() || s.probe + "." + s.column != name) continue;
        render::StripSeries series;
        const std::string member = members.size() > 1 ? (k == 0 ? "off: " : "on: ") : "";
        series.title = fmt::format("{}{}: {} [{}]", member, s.probe, render::column_symbol(s.probe, s.column),
                                   render::typeset_unit(s.unit));
        const std::size_t n = std::min(t.size(), s.values.size());
        // The newest n samples of each (both lose their oldest half together when full).
        for (std::size_t i = 0; i < n; ++i) {
          series.t.push_back(t[t.size() - n + i]);
          series.value.push_back(s.values[s.values.size() - n + i]);
        }
        strip.series.push_back(std::move(series));
      }
  return strip;
}

void GuiState::fail(int exit_code, const std::string& message) {
  if (exit_code_ == 0) {
    exit_code_ = exit_code;
    exit_message_ = message;
  }
  quit_ = true;
}

// At once when not real-time; else no sooner than 1/fps after the last (the preset's playback
// speed, as its video plays), except that a restart's first frame is taken at once.
void GuiState::take_frames(Clock::time_point now) {
  new_frame_ = false;
  if (real_time_ && preset_ && shows_latest_restart()) {
    const double period = 1.0 / std::max(1.0, preset_->output.fps);
    if (std::chrono::duration<double>(now - last_take_).count() < period) return;
  }
  std::unique_ptr<GuiFrame> f = solver_.try_take();
  if (!f) return;
  if (shown_) solver_.give_back(std::move(shown_));
  shown_ = std::move(f);
  last_take_ = now;
  new_frame_ = true;
  plots_.add(*shown_);
}

const std::vector<render::OverlayInfo>* GuiState::shown_infos() const {
  if (!shown_) return nullptr;
  const auto it = infos_.find(shown_->generation);
  if (it == infos_.end() || it->second.size() != shown_->snapshots.size()) return nullptr;
  return &it->second;
}

double GuiState::shown_time() const { return shown_ && !shown_->snapshots.empty() ? shown_->snapshots[0]->time : 0.0; }

bool GuiState::shows_latest_restart() const { return shown_ && shown_->generation == solver_.generation(); }

}  // namespace overtop::app

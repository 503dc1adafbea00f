#include "app/gui/session.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cfloat>
#include <cstring>
#include <map>
#include <memory>
#include <thread>

#include "app/gui/input.h"
#include "app/gui/script.h"
#include "app/gui/solver.h"
#include "app/gui/window.h"
#include "app/run/interrupt.h"
#include "app/preset/preset_loader.h"
#include "app/run/run_case.h"
#include "render/colormap.h"
#include "render/frame_renderer.h"
#include "render/imgui_layer.h"
#include "render/png_writer.h"
#include "render/video_encoder.h"
#include "solver/spec.h"

namespace overtop::app {

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

constexpr int kPanelWidth = 340;     // px, left of the scene
constexpr float kPanelFontPx = 15.0f;
constexpr std::size_t kHistory = 4000;  // plot samples kept per series

double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

std::string format_g(double v, int digits = 4) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// A JSON number for --set that reads back as the same double.
std::string json_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

template <std::size_t N>
void copy_to(std::array<char, N>& buf, const std::string& s) {
  std::snprintf(buf.data(), N, "%s", s.c_str());
}

// One time series for a PlotLines.
struct Series {
  std::string label;
  std::vector<float> values;
  void add(double v) {
    if (values.size() >= kHistory) values.erase(values.begin(), values.begin() + kHistory / 2);
    values.push_back(static_cast<float>(v));
  }
};

// What the physics edits are; applied by restart (the solver's spec is fixed for a run).
struct PhysicsEdits {
  int scheme = 0;  // 0 wcsph, 1 isph
  double dr0 = 0.01;
  bool surface_viscosity = true;
  double nu_s = 0.0;        // m²/s, shown; applied only when nu_s_edited
  bool nu_s_edited = false;  // else the preset's coefficient (it follows dr0)
  bool split = false;
};

class Session {
 public:
  Session(const GuiOptions& options, GuiWindow& window, std::optional<GuiScript> script)
      : options_(options), window_(window), input_(window.handle()), renderer_(window.width(), window.height()),
        script_(std::move(script)) {
    sets_ = options.sets;
    copy_to(screenshot_path_, "overtop-gui.png");
    copy_to(record_path_, "overtop-gui.mp4");
    // Script sessions play as fast as the solver goes; a user watches at the preset's speed.
    real_time_ = !script_.has_value();
  }

  GuiOutcome run();
  bool open(const std::string& path);  // false: problems in error_

 private:
  void take_frames(Clock::time_point now);
  void reset_plots(const GuiFrame& f);
  void add_samples(const GuiFrame& f);
  bool restart(bool play);
  std::optional<Preset> load(const std::vector<std::string>& extra);
  std::vector<std::string> edit_sets() const;
  void apply_render_defaults(const Preset& p);
  void auto_range();
  bool step_script();  // true when an action ran (anything but a wait still waiting)
  void handle_shortcuts();
  void build_panels(int width, int height);
  void panel_case();
  void panel_run();
  void panel_view();
  void panel_physics();
  void panel_plots();
  void panel_output();
  void draw_scene(int width, int height);
  void write_outputs();
  void take_screenshot(const std::string& path);
  void start_recording(const std::string& path);
  void stop_recording();
  void fail(int code, const std::string& message);
  double shown_time() const { return shown_ && !shown_->snapshots.empty() ? shown_->snapshots[0]->time : 0.0; }

  const GuiOptions& options_;
  GuiWindow& window_;
  GuiInput input_;
  render::FrameRenderer renderer_;
  GuiSolver solver_;
  std::optional<GuiScript> script_;

  // The case: file, overrides, the preset as loaded (first member), and the edits.
  std::string preset_file_;
  std::vector<std::string> sets_;
  std::optional<Preset> preset_;
  std::map<std::uint64_t, std::vector<render::OverlayInfo>> infos_;  // by restart generation
  PhysicsEdits edits_;
  std::array<char, 1024> path_buf_{};
  std::string error_;
  std::string warnings_;  // the loaded preset's, as `run` prints them (e.g. a block short of whole rows)
  std::string notice_;

  // What is drawn (render thread only; applied live).
  render::RenderSpec view_;
  bool range_auto_ = true;
  bool real_time_ = true;
  bool overlay_ = true;

  // On screen.
  std::unique_ptr<GuiFrame> shown_;
  bool new_frame_ = false;
  Clock::time_point last_take_{};
  std::uint64_t plot_generation_ = 0;
  std::vector<Series> time_;  // per member
  std::vector<std::vector<Series>> plots_;  // per member: noise, KE, probes
  render::Frame scene_, window_frame_;

  // Outputs.
  std::array<char, 1024> screenshot_path_{}, record_path_{};
  std::optional<std::string> pending_screenshot_;
  std::optional<render::VideoEncoder> encoder_;
  std::string recording_path_;
  int record_width_ = 0, record_height_ = 0;
  render::Frame record_frame_;

  // Script.
  std::size_t script_at_ = 0;
  bool wait_started_ = false;
  double wait_until_ = 0.0;
  int wait_frames_ = 0;
  int idle_waits_ = 0;

  bool quit_ = false;
  GuiOutcome outcome_;
  int window_frames_ = 0;
  double fps_ = 0.0;
  Clock::time_point fps_start_ = Clock::now();
  int fps_frames_ = 0;
  double scene_seconds_ = 0.0, panels_seconds_ = 0.0, show_seconds_ = 0.0;  // OVERTOP_GUI_STATS
};

void Session::fail(int code, const std::string& message) {
  if (outcome_.exit_code == 0) {
    outcome_.exit_code = code;
    outcome_.message = message;
  }
  quit_ = true;
}

std::vector<std::string> Session::edit_sets() const {
  std::vector<std::string> s;
  s.push_back(std::string("solver.scheme=") + (edits_.scheme == 1 ? "isph" : "wcsph"));
  s.push_back("dr0=" + json_number(edits_.dr0));
  s.push_back(std::string("surface_viscosity.enabled=") + (edits_.surface_viscosity ? "true" : "false"));
  if (edits_.nu_s_edited) s.push_back("surface_viscosity.nu=" + json_number(edits_.nu_s));
  return s;
}

std::optional<Preset> Session::load(const std::vector<std::string>& extra) {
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

void Session::apply_render_defaults(const Preset& p) {
  view_ = resolve_render_spec(p);
  range_auto_ = !p.output.range_given;
}

void Session::auto_range() {
  if (!preset_) return;
  Preset p = *preset_;
  p.output.range_given = false;
  p.output.render.field = view_.field;
  p.output.render.range.log = false;
  const render::RenderSpec spec = resolve_render_spec(p);
  view_.range = spec.range;
  range_auto_ = true;
}

bool Session::open(const std::string& path) {
  const std::string previous = preset_file_;
  preset_file_ = path;
  std::optional<Preset> p = load({});
  if (!p) {
    preset_file_ = previous;
    return false;
  }
  error_.clear();
  const solver::CaseSpec& spec = p->spec;
  edits_.scheme = spec.solver.scheme == solver::SchemeKind::Isph ? 1 : 0;
  edits_.dr0 = spec.dr0;
  edits_.surface_viscosity = spec.surface_viscosity.enabled;
  solver::CaseSpec on = spec;
  on.surface_viscosity.enabled = true;
  edits_.nu_s = solver::resolved_surface_viscosity(on);
  edits_.nu_s_edited = false;
  apply_render_defaults(*p);
  copy_to(path_buf_, path);
  window_.set_title("Overtop — " + spec.name);
  return restart(true);
}

bool Session::restart(bool play) {
  if (preset_file_.empty()) {
    error_ = "no preset open: type its path in Case and press Open";
    return false;
  }
  std::vector<std::string> extra = edit_sets();
  std::vector<Preset> members;
  std::vector<render::OverlayInfo> infos;
  if (edits_.split) {
    for (bool on : {false, true}) {
      extra[2] = std::string("surface_viscosity.enabled=") + (on ? "true" : "false");
      std::optional<Preset> p = load(extra);
      if (!p) return false;
      const double nu = solver::resolved_surface_viscosity(p->spec);
      infos.push_back(overlay_info(*p, on ? "surface viscosity on, ν_S = " + format_g(nu, 3) + " m²/s"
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
  solver_.post(GuiRestart{std::move(members), play});
  // The frames on screen until the new case's first one arrives keep their own labels.
  const std::uint64_t generation = solver_.generation();
  infos_[generation] = std::move(infos);
  while (infos_.size() > 1 && infos_.begin()->first + 1 < generation && (!shown_ || infos_.begin()->first != shown_->generation))
    infos_.erase(infos_.begin());
  return true;
}

void Session::reset_plots(const GuiFrame& f) {
  plot_generation_ = f.generation;
  time_.assign(f.snapshots.size(), Series{"t", {}});
  plots_.assign(f.snapshots.size(), {});
  for (std::size_t k = 0; k < f.snapshots.size(); ++k) {
    auto& p = plots_[k];
    p.push_back({"surface velocity RMS [m/s]", {}});
    p.push_back({"surface pressure RMS [-]", {}});
    p.push_back({"detached particles [-]", {}});
    p.push_back({"surface level RMS [m]", {}});
    p.push_back({"kinetic energy [J/m]", {}});
    for (const auto& r : f.snapshots[k]->probes) p.push_back({r.name + ": " + r.label + " [" + r.unit + "]", {}});
  }
}

void Session::add_samples(const GuiFrame& f) {
  if (f.generation != plot_generation_ || plots_.size() != f.snapshots.size()) reset_plots(f);
  for (std::size_t k = 0; k < f.samples.size(); ++k) {
    const GuiSample& s = f.samples[k];
    auto& p = plots_[k];
    time_[k].add(s.time);
    p[0].add(s.noise.surface_velocity_rms);
    p[1].add(s.noise.surface_pressure_rms);
    p[2].add(static_cast<double>(s.noise.detached));
    p[3].add(s.noise.surface_level_rms);
    p[4].add(s.kinetic_energy);
    const auto& probes = f.snapshots[k]->probes;
    for (std::size_t i = 0; i < probes.size() && 5 + i < p.size(); ++i) p[5 + i].add(probes[i].value);
  }
}

// Takes the next output instant from the solver: at once in a script or when not real-time,
// else no sooner than 1/fps after the last (the preset's playback speed, as its video plays).
void Session::take_frames(Clock::time_point now) {
  new_frame_ = false;
  if (real_time_ && preset_ && shown_ && shown_->generation == solver_.generation()) {
    const double period = 1.0 / std::max(1.0, preset_->output.fps);
    if (seconds_between(last_take_, now) < period) return;
  }
  std::unique_ptr<GuiFrame> f = solver_.try_take();
  if (!f) return;
  if (shown_) solver_.give_back(std::move(shown_));
  shown_ = std::move(f);
  last_take_ = now;
  new_frame_ = true;
  add_samples(*shown_);
}

void Session::handle_shortcuts() {
  const std::vector<int> keys = input_.take_presses();
  if (ImGui::GetIO().WantCaptureKeyboard) return;  // typing into a text field
  for (int key : keys) {
    const GuiSolverStatus st = solver_.status();
    switch (key) {
      case GLFW_KEY_SPACE:
        if (st.phase == GuiRunPhase::Playing) solver_.post(GuiPause{});
        else solver_.post(GuiPlay{});
        break;
      case GLFW_KEY_RIGHT:
      case GLFW_KEY_PERIOD: solver_.post(GuiStep{}); break;
      case GLFW_KEY_R: restart(true); break;
      case GLFW_KEY_V:
        edits_.surface_viscosity = !edits_.surface_viscosity;
        restart(true);
        break;
      case GLFW_KEY_S:
        edits_.split = !edits_.split;
        restart(true);
        break;
      case GLFW_KEY_F:
        view_.field = static_cast<solver::Field>((static_cast<int>(view_.field) + 1) % solver::kFieldCount);
        auto_range();
        break;
      case GLFW_KEY_C:
        view_.colormap = static_cast<render::Colormap>((static_cast<int>(view_.colormap) + 1) % 4);
        break;
      case GLFW_KEY_P: pending_screenshot_ = std::string(screenshot_path_.data()); break;
      case GLFW_KEY_ESCAPE:
      case GLFW_KEY_Q: quit_ = true; break;
      default: break;
    }
  }
}

void Session::panel_case() {
  ImGui::SetNextItemWidth(-70.0f);
  const bool enter = ImGui::InputText("##preset", path_buf_.data(), path_buf_.size(),
                                      ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if (ImGui::Button("Open") || enter) open(path_buf_.data());
  const GuiSolverStatus st = solver_.status();
  if (preset_) ImGui::Text("%s · %s", preset_->spec.name.c_str(), edits_.scheme == 1 ? "ISPH" : "WCSPH");
  ImGui::Text("%s   t = %.3f / %.2f s", phase_name(st.phase), shown_time(), st.duration);
  if (shown_ && !shown_->samples.empty()) {
    const GuiSample& s = shown_->samples[0];
    const double rate = st.wall_seconds_stepping > 0 ? st.time / st.wall_seconds_stepping : 0.0;
    ImGui::Text("%zu fluid particles, dt = %.2e s", s.fluid_particles, s.dt);
    ImGui::Text("%lld steps, %.3f sim s per wall s, %.0f fps", static_cast<long long>(st.steps), rate, fps_);
  }
  if (!st.message.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", st.message.c_str());
  if (!error_.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", error_.c_str());
    ImGui::PopTextWrapPos();
  }
  if (!warnings_.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.35f, 1.0f), "%s", warnings_.c_str());
    ImGui::PopTextWrapPos();
  }
}

void Session::panel_run() {
  const GuiSolverStatus st = solver_.status();
  const bool playing = st.phase == GuiRunPhase::Playing;
  if (ImGui::Button(playing ? "Pause" : "Play", ImVec2(70, 0))) solver_.post(playing ? GuiCommand{GuiPause{}} : GuiCommand{GuiPlay{}});
  ImGui::SameLine();
  if (ImGui::Button("Step", ImVec2(70, 0))) solver_.post(GuiStep{});
  ImGui::SameLine();
  if (ImGui::Button("Restart", ImVec2(80, 0))) restart(true);
  ImGui::Checkbox("real time (the preset's playback speed)", &real_time_);
}

void Session::panel_view() {
  const char* current = solver::field_name(view_.field);
  if (ImGui::BeginCombo("field", current)) {
    for (int f = 0; f < solver::kFieldCount; ++f) {
      const auto field = static_cast<solver::Field>(f);
      if (ImGui::Selectable(solver::field_name(field), field == view_.field)) {
        view_.field = field;
        auto_range();
      }
    }
    ImGui::EndCombo();
  }
  if (ImGui::BeginCombo("colour map", render::colormap_name(view_.colormap))) {
    for (int c = 0; c < 4; ++c) {
      const auto map = static_cast<render::Colormap>(c);
      if (ImGui::Selectable(render::colormap_name(map), map == view_.colormap)) view_.colormap = map;
    }
    ImGui::EndCombo();
  }
  float range[2] = {view_.range.min, view_.range.max};
  if (ImGui::InputFloat2(("range [" + std::string(solver::field_unit(view_.field)) + "]").c_str(), range, "%.4g") &&
      range[0] < range[1]) {
    view_.range.min = range[0];
    view_.range.max = range[1];
    range_auto_ = false;
  }
  ImGui::Checkbox("log", &view_.range.log);
  ImGui::SameLine();
  if (ImGui::Button("physical scales")) auto_range();
  ImGui::SameLine();
  ImGui::Checkbox("overlay", &overlay_);
  if (ImGui::Checkbox("split view: SV off | on", &edits_.split)) restart(true);
}

void Session::panel_physics() {
  ImGui::TextDisabled("applied by restart");
  bool changed = false;
  changed |= ImGui::Combo("scheme", &edits_.scheme, "WCSPH\0ISPH\0");
  changed |= ImGui::InputDouble("dr0 [m]", &edits_.dr0, 0.0, 0.0, "%.4g");
  edits_.dr0 = std::max(edits_.dr0, 1e-4);
  if (ImGui::Checkbox("surface viscosity", &edits_.surface_viscosity)) restart(true);
  if (ImGui::InputDouble("ν_S [m²/s]", &edits_.nu_s, 0.0, 0.0, "%.3e")) {
    edits_.nu_s = std::max(0.0, edits_.nu_s);
    edits_.nu_s_edited = true;
    changed = true;
  }
  if (!edits_.nu_s_edited) ImGui::TextDisabled("ν_S from the preset's coefficient");
  if (ImGui::Button("Apply (restart)") || (changed && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)))) restart(true);
}

void Session::panel_plots() {
  if (plots_.empty()) {
    ImGui::TextDisabled("no samples yet");
    return;
  }
  const std::size_t series = plots_[0].size();
  const float width = ImGui::GetContentRegionAvail().x;
  for (std::size_t i = 0; i < series; ++i) {
    ImGui::TextUnformatted(plots_[0][i].label.c_str());
    for (std::size_t k = 0; k < plots_.size(); ++k) {
      if (i >= plots_[k].size()) continue;
      const auto& v = plots_[k][i].values;
      const std::string overlay =
          (plots_.size() > 1 ? std::string(k == 0 ? "off: " : "on: ") : std::string()) + (v.empty() ? "" : format_g(v.back(), 3));
      ImGui::PushID(static_cast<int>(i * 8 + k));
      ImGui::PlotLines("##plot", v.data(), static_cast<int>(v.size()), 0, overlay.c_str(), FLT_MAX, FLT_MAX,
                       ImVec2(width, 42.0f));
      ImGui::PopID();
    }
  }
}

void Session::panel_output() {
  ImGui::SetNextItemWidth(-100.0f);
  ImGui::InputText("##png", screenshot_path_.data(), screenshot_path_.size());
  ImGui::SameLine();
  if (ImGui::Button("Screenshot")) pending_screenshot_ = std::string(screenshot_path_.data());
  ImGui::SetNextItemWidth(-100.0f);
  ImGui::InputText("##mp4", record_path_.data(), record_path_.size());
  ImGui::SameLine();
  if (encoder_) {
    if (ImGui::Button("Stop", ImVec2(90, 0))) stop_recording();
    ImGui::Text("recording %d frames to %s", encoder_->frames_written(), recording_path_.c_str());
  } else if (ImGui::Button("Record", ImVec2(90, 0))) {
    start_recording(record_path_.data());
  }
  if (!notice_.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("%s", notice_.c_str());
    ImGui::PopTextWrapPos();
  }
}

void Session::build_panels(int /*width*/, int height) {
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(kPanelWidth), static_cast<float>(height)));
  ImGui::Begin("Overtop", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoSavedSettings);
  ImGui::PushItemWidth(-130.0f);
  if (ImGui::CollapsingHeader("Case", ImGuiTreeNodeFlags_DefaultOpen)) panel_case();
  if (ImGui::CollapsingHeader("Run", ImGuiTreeNodeFlags_DefaultOpen)) panel_run();
  if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) panel_view();
  if (ImGui::CollapsingHeader("Physics", ImGuiTreeNodeFlags_DefaultOpen)) panel_physics();
  if (ImGui::CollapsingHeader("Output", ImGuiTreeNodeFlags_DefaultOpen)) panel_output();
  if (ImGui::CollapsingHeader("Plots", ImGuiTreeNodeFlags_DefaultOpen)) panel_plots();
  if (ImGui::CollapsingHeader("Keys")) {
    ImGui::TextUnformatted("Space play/pause   → or . step   R restart\nV surface viscosity   S split view\n"
                           "F next field   C next colour map\nP screenshot   Q or Esc quit");
  }
  ImGui::PopItemWidth();
  ImGui::End();
}

void Session::draw_scene(int width, int height) {
  view_.width = width;
  view_.height = height;
  view_.overlay = overlay_;
  const auto infos = shown_ ? infos_.find(shown_->generation) : infos_.end();
  if (infos != infos_.end() && shown_->snapshots.size() == infos->second.size()) {
    if (shown_->snapshots.size() == 1) {
      renderer_.draw(*shown_->snapshots[0], view_, infos->second[0], scene_);
    } else {
      std::vector<const solver::Snapshot*> snaps;
      for (const auto& s : shown_->snapshots) snaps.push_back(s.get());
      renderer_.draw_side_by_side(snaps, view_, infos->second, scene_);
    }
    return;
  }
  // Nothing to draw yet (no case, or the first frame of a restart is on its way).
  scene_.resize(width, height);
  std::fill(scene_.rgba.begin(), scene_.rgba.end(), std::uint8_t{255});
  const char* text = preset_ ? "starting the case…" : "Open a preset: type its path under Case and press Open";
  ImGui::GetForegroundDrawList()->AddText(ImVec2(kPanelWidth + 20.0f, 20.0f), IM_COL32(60, 60, 60, 255), text);
}

void Session::take_screenshot(const std::string& path) {
  try {
    if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path());
    render::write_png(path, window_frame_);
    notice_ = "wrote " + path;
  } catch (const std::exception& e) {
    notice_ = std::string("screenshot failed: ") + e.what();
    if (script_) fail(1, notice_);
  }
}

void Session::start_recording(const std::string& path) {
  // yuv420p needs even sizes: an odd window loses its last column or row in the video.
  record_width_ = window_frame_.width & ~1;
  record_height_ = window_frame_.height & ~1;
  try {
    if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path());
    const double fps = preset_ ? preset_->output.fps : 30.0;
    encoder_.emplace(path, record_width_, record_height_, fps);
    recording_path_ = path;
    notice_ = encoder_->warning().empty() ? "recording to " + path : encoder_->warning();
  } catch (const std::exception& e) {
    encoder_.reset();
    notice_ = std::string("recording failed: ") + e.what();
    if (script_) fail(1, notice_);
  }
}

void Session::stop_recording() {
  if (!encoder_) return;
  try {
    encoder_->finish();
    notice_ = "wrote " + std::to_string(encoder_->frames_written()) + " frames to " + recording_path_;
  } catch (const std::exception& e) {
    notice_ = std::string("recording failed: ") + e.what();
  }
  encoder_.reset();
}

// The finished window frame, to the PNG and the MP4: exactly what show() puts on screen.
void Session::write_outputs() {
  if (pending_screenshot_) {
    take_screenshot(*pending_screenshot_);
    pending_screenshot_.reset();
  }
  if (encoder_ && new_frame_) {
    if (window_frame_.width < record_width_ || window_frame_.height < record_height_) {
      stop_recording();
      notice_ += " (stopped: the window was made smaller)";
      return;
    }
    record_frame_.resize(record_width_, record_height_);
    for (int y = 0; y < record_height_; ++y)
      std::memcpy(record_frame_.row(y), window_frame_.row(y), static_cast<std::size_t>(record_width_) * 4);
    encoder_->push(record_frame_);
  }
}

bool Session::step_script() {
  if (!script_ || script_at_ >= script_->actions.size()) return false;
  const GuiAction& a = script_->actions[script_at_];
  const std::string where = options_.script->string() + ": line " + std::to_string(a.line) + ": ";
  bool done = true;
  switch (a.kind) {
    case GuiActionKind::Open:
      if (!open(a.text)) fail(2, where + "cannot open '" + a.text + "':\n" + error_);
      break;
    case GuiActionKind::Set:
      sets_.push_back(a.text);
      break;
    case GuiActionKind::SurfaceViscosity:
      edits_.surface_viscosity = a.text == "toggle" ? !edits_.surface_viscosity : a.text == "on";
      if (!restart(true)) fail(2, where + error_);
      break;
    case GuiActionKind::NuS:
      edits_.nu_s = a.a;
      edits_.nu_s_edited = true;
      if (!restart(true)) fail(2, where + error_);
      break;
    case GuiActionKind::Scheme:
      edits_.scheme = a.text == "isph" ? 1 : 0;
      if (!restart(true)) fail(2, where + error_);
      break;
    case GuiActionKind::Dr0:
      edits_.dr0 = a.a;
      if (!restart(true)) fail(2, where + error_);
      break;
    case GuiActionKind::Split:
      edits_.split = a.text == "on";
      if (!restart(true)) fail(2, where + error_);
      break;
    case GuiActionKind::Field: {
      bool found = false;
      for (int f = 0; f < solver::kFieldCount; ++f)
        if (a.text == solver::field_name(static_cast<solver::Field>(f))) {
          view_.field = static_cast<solver::Field>(f);
          found = true;
        }
      if (!found) fail(2, where + "expected a field name (as output.field), found '" + a.text + "'");
      auto_range();
      break;
    }
    case GuiActionKind::Colormap: {
      bool found = false;
      for (int c = 0; c < 4; ++c)
        if (a.text == render::colormap_name(static_cast<render::Colormap>(c))) {
          view_.colormap = static_cast<render::Colormap>(c);
          found = true;
        }
      if (!found) fail(2, where + "expected viridis, cividis, turbo or diverging, found '" + a.text + "'");
      break;
    }
    case GuiActionKind::Range:
      if (a.text == "auto") {
        auto_range();
      } else {
        view_.range.min = static_cast<float>(a.a);
        view_.range.max = static_cast<float>(a.b);
        range_auto_ = false;
      }
      break;
    case GuiActionKind::Play: solver_.post(GuiPlay{}); break;
    case GuiActionKind::Pause: solver_.post(GuiPause{}); break;
    case GuiActionKind::Step: solver_.post(GuiStep{}); break;
    case GuiActionKind::Restart:
      if (!restart(true)) fail(2, where + error_);
      break;
    case GuiActionKind::Wait: {
      // Counted from the first frame of the latest restart on screen, so that `wait` after a
      // toggle waits in the new run, not in frames of the old one still queued.
      const bool current = shown_ && shown_->generation == solver_.generation();
      const GuiSolverStatus st = solver_.status();
      if (!current) {
        done = st.phase == GuiRunPhase::Failed || st.phase == GuiRunPhase::Empty;
        break;
      }
      if (!wait_started_) {
        wait_started_ = true;
        wait_until_ = shown_time() + a.a;
        idle_waits_ = 0;
      }
      done = shown_time() >= wait_until_ - 1e-9;
      // A paused, finished or failed run will not get there: give up after a short while.
      const bool stalled = st.phase != GuiRunPhase::Playing && st.phase != GuiRunPhase::Building && !new_frame_;
      idle_waits_ = stalled ? idle_waits_ + 1 : 0;
      if (idle_waits_ > 30) done = true;
      if (done) wait_started_ = false;
      break;
    }
    case GuiActionKind::WaitFrames:
      done = ++wait_frames_ >= static_cast<int>(a.a);
      if (done) wait_frames_ = 0;
      break;
    case GuiActionKind::Screenshot: pending_screenshot_ = a.text; break;
    case GuiActionKind::Record:
      if (a.text == "stop") stop_recording();
      else start_recording(a.text);
      break;
    case GuiActionKind::Quit: quit_ = true; break;
  }
  if (done) ++script_at_;
  return done || a.kind == GuiActionKind::WaitFrames;
}

GuiOutcome Session::run() {
  const auto start = Clock::now();
  if (!options_.preset.empty() && !open(options_.preset)) {
    outcome_.exit_code = 2;
    outcome_.message = error_;
    return outcome_;
  }
  auto last_draw = start - std::chrono::seconds(1);
  int settle = 3;  // ImGui needs a frame or two after input to show its effect
  while (!quit_) {
    window_.poll(0.0);
    if (window_.should_close() || interrupt_flag().load()) break;
    const auto now = Clock::now();
    take_frames(now);
    if (input_.take_activity()) settle = 3;
    // One script action per pass; an action that changed something gets drawn before the next.
    if (step_script()) settle = std::max(settle, 1);
    const bool redraw = new_frame_ || settle > 0 || pending_screenshot_ || quit_ ||
                        seconds_between(last_draw, now) > 0.25;
    if (!redraw) {
      // Nothing new: wait for input (or the next output instant) without spinning a core
      // the solver needs.
      window_.poll(0.004);
      continue;
    }
    if (settle > 0) --settle;
    const int width = window_.width(), height = window_.height();
    if (width <= kPanelWidth + 16 || height < 64) continue;  // minimised or too small to draw into

    renderer_.panels().begin_frame(width, height, {kPanelFontPx}, [&](ImGuiIO& io) {
      input_.feed(io, static_cast<float>(seconds_between(last_draw, now)));
    });
    handle_shortcuts();
    build_panels(width, height);
    const auto t0 = Clock::now();
    draw_scene(width - kPanelWidth, height);
    const auto t1 = Clock::now();
    renderer_.draw_with_panels(scene_, kPanelWidth, 0, width, height, window_frame_);
    // Blending leaves alpha below 1 where translucent panels were drawn; the window shows the
    // colour as opaque, so the PNG and the video say the same.
    for (std::size_t i = 3; i < window_frame_.rgba.size(); i += 4) window_frame_.rgba[i] = 255;
    const auto t2 = Clock::now();
    window_.show(window_frame_);
    const auto t3 = Clock::now();
    scene_seconds_ += seconds_between(t0, t1);
    panels_seconds_ += seconds_between(t1, t2);
    show_seconds_ += seconds_between(t2, t3);
    write_outputs();
    last_draw = now;
    ++window_frames_;
    ++fps_frames_;
    const double span = seconds_between(fps_start_, now);
    if (span >= 1.0) {
      fps_ = fps_frames_ / span;
      fps_frames_ = 0;
      fps_start_ = now;
    }
  }
  stop_recording();
  if (shown_) solver_.give_back(std::move(shown_));
  outcome_.window_frames = window_frames_;
  outcome_.seconds = seconds_between(start, Clock::now());
  if (std::getenv("OVERTOP_GUI_STATS"))
    std::fprintf(stderr,
                 "overtop gui: %d window frames in %.2f s (%.1f fps); per frame %.1f ms scene, %.1f ms panels "
                 "over it, %.1f ms to the X server\n",
                 window_frames_, outcome_.seconds, outcome_.seconds > 0 ? window_frames_ / outcome_.seconds : 0.0,
                 1e3 * scene_seconds_ / std::max(1, window_frames_), 1e3 * panels_seconds_ / std::max(1, window_frames_),
                 1e3 * show_seconds_ / std::max(1, window_frames_));
  return outcome_;
}

}  // namespace

GuiOutcome run_gui(const GuiOptions& options) {
  std::optional<GuiScript> script;
  if (options.script) {
    script = read_gui_script(*options.script);
    if (!script->problems.empty()) {
      GuiOutcome o;
      o.exit_code = 2;
      o.message = format_problems(script->problems);
      return o;
    }
  }
  if (!options.preset.empty()) {
    // Refused before the window opens, as `run` refuses it.
    LoadResult r = load_preset(options.preset, options.sets);
    if (!r.ok()) {
      GuiOutcome o;
      o.exit_code = 2;
      o.message = format_problems(r.problems);
      return o;
    }
  }
  GuiWindow window(options.width, options.height, "Overtop");
  Session session(options, window, std::move(script));
  return session.run();
}

}  // namespace overtop::app

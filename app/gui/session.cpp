#include "app/gui/session.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "app/gui/gui_state.h"
#include "app/gui/input.h"
#include "app/gui/panels.h"
#include "app/gui/recorder.h"
#include "app/gui/script.h"
#include "app/gui/script_player.h"
#include "app/gui/window.h"
#include "app/run/interrupt.h"
#include "render/frame_renderer.h"
#include "render/imgui_layer.h"

namespace overtop::app {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// The window's main loop, on the render thread: it owns the window, the renderer (OSMesa and
// both ImGui contexts) and everything the panels show, and is the only caller of ImGui and GL.
class Session {
 public:
  Session(const GuiOptions& options, GuiWindow& window, std::optional<GuiScript> script)
      : window_(window), input_(window.handle()), renderer_(window.width(), window.height()),
        // Script sessions play as fast as the solver goes; a user watches at the preset's speed.
        state_(options.sets, !script.has_value()), recorder_(window_frame_), panels_(state_, recorder_) {
    if (script) player_.emplace(std::move(*script), options.script->string());
  }

  GuiOutcome run(const std::string& preset);

 private:
  void draw_window(int width, int height, double delta_time);
  void draw_scene(int width, int height);
  void follow_case();

  GuiWindow& window_;
  GuiInput input_;
  render::FrameRenderer renderer_;
  render::Frame scene_, window_frame_;
  GuiState state_;
  GuiRecorder recorder_;
  GuiPanels panels_;
  std::optional<GuiScriptPlayer> player_;
  std::uint64_t titled_ = 0;  // the GuiState::opened() the window title names

  int window_frames_ = 0;
  double fps_ = 0.0;
  Clock::time_point fps_start_ = Clock::now();
  int fps_frames_ = 0;
  double scene_seconds_ = 0.0, panels_seconds_ = 0.0, show_seconds_ = 0.0;  // OVERTOP_GUI_STATS
};

// The window title names the open case. Nobody reads the Output panel in a script session, so
// there a failed screenshot or recording ends the session with exit code 1.
void Session::follow_case() {
  if (titled_ != state_.opened()) {
    window_.set_title("Overtop — " + state_.case_name());
    titled_ = state_.opened();
  }
  if (std::optional<std::string> failure = recorder_.take_failure(); failure && player_) state_.fail(1, *failure);
}

void Session::draw_scene(int width, int height) {
  render::RenderSpec view = state_.view();
  view.width = width;
  view.height = height;
  view.overlay = state_.overlay();
  const GuiFrame* shown = state_.shown();
  if (const std::vector<render::OverlayInfo>* infos = state_.shown_infos()) {
    const render::ChartStrip strip = state_.chart_strip();
    const render::ChartStrip* charts = strip.series.empty() ? nullptr : &strip;
    std::vector<const solver::Snapshot*> snaps;
    for (const auto& s : shown->snapshots) snaps.push_back(s.get());
    renderer_.draw_side_by_side(snaps, view, *infos, scene_, charts);
    return;
  }
  // Nothing to draw yet (no case, or the first frame of a restart is on its way).
  scene_.resize(width, height);
  std::fill(scene_.rgba.begin(), scene_.rgba.end(), std::uint8_t{255});
  const char* text = state_.preset() ? "starting the case…" : "Open a preset: type its path under Case and press Open";
  ImGui::GetForegroundDrawList()->AddText(ImVec2(kPanelWidth + 20.0f, 20.0f), IM_COL32(60, 60, 60, 255), text);
}

// Panels first (their clicks apply before the scene is drawn), then the scene, then the panels
// over it into the window frame, which the window, the PNG and the MP4 all take.
void Session::draw_window(int width, int height, double delta_time) {
  renderer_.panels().begin_frame(width, height, {kPanelFontPx},
                                 [&](ImGuiIO& io) { input_.feed(io, static_cast<float>(delta_time)); });
  panels_.apply_keys(input_.take_presses());
  panels_.draw(height, fps_);
  follow_case();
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
  recorder_.write(state_.new_frame());
  follow_case();
}

GuiOutcome Session::run(const std::string& preset) {
  const auto start = Clock::now();
  GuiOutcome outcome;
  if (!preset.empty() && !state_.open(preset)) {
    outcome.exit_code = 2;
    outcome.message = state_.error();
    return outcome;
  }
  auto last_draw = start - std::chrono::seconds(1);
  int settle = 3;  // ImGui needs a frame or two after input to show its effect
  while (!state_.quitting()) {
    window_.poll(0.0);
    if (window_.should_close() || interrupt_flag().load()) break;
    const auto now = Clock::now();
    state_.take_frames(now);
    if (input_.take_activity()) settle = 3;
    // One script action per pass; an action that changed something gets drawn before the next.
    if (player_ && player_->step(state_, recorder_)) settle = std::max(settle, 1);
    follow_case();
    const bool redraw = state_.new_frame() || settle > 0 || recorder_.screenshot_pending() || state_.quitting() ||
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
    draw_window(width, height, seconds_between(last_draw, now));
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
  recorder_.stop();
  outcome.exit_code = state_.exit_code();
  outcome.message = state_.exit_message();
  outcome.window_frames = window_frames_;
  outcome.seconds = seconds_between(start, Clock::now());
  if (std::getenv("OVERTOP_GUI_STATS"))
    std::fprintf(stderr,
                 "overtop gui: %d window frames in %.2f s (%.1f fps); per frame %.1f ms scene, %.1f ms panels "
                 "over it, %.1f ms to the X server\n",
                 window_frames_, outcome.seconds, outcome.seconds > 0 ? window_frames_ / outcome.seconds : 0.0,
                 1e3 * scene_seconds_ / std::max(1, window_frames_), 1e3 * panels_seconds_ / std::max(1, window_frames_),
                 1e3 * show_seconds_ / std::max(1, window_frames_));
  return outcome;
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
  return session.run(options.preset);
}

}  // namespace overtop::app

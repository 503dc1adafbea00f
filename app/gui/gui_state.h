#pragma once
// What the GUI shows and edits: the open case with its physics edits, the view (field, colour
// map, range), the run on GuiSolver's thread and the output instant on screen. The panels, the
// keys and a --script all change it through these mutators, so a click and a script line take
// one path. Physics edits reach the solver only by restart() (a new case from t = 0, since a
// Simulation's spec is fixed); view edits apply to the next frame drawn. Render thread only.
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/gui/live_plots.h"
#include "app/gui/solver.h"
#include "app/preset/preset_loader.h"
#include "render/chart_strip.h"
#include "render/render_spec.h"

namespace overtop::app {

/// The colour maps a view can take: render::Colormap's values, 0 to 3.
constexpr int kColormapCount = 4;

/// The physics the next restart applies on top of the preset and its --set overrides.
struct PhysicsEdits {
  solver::SchemeKind scheme = solver::SchemeKind::Wcsph;
  double dr0 = 0.01;         // m
  bool surface_viscosity = true;
  double nu_s = 0.0;         // m²/s, shown; applied only when nu_s_edited
  bool nu_s_edited = false;  // else the preset's coefficient (it follows dr0)
  bool split = false;        // two members side by side: surface viscosity off | on
};

class GuiState {
 public:
  using Clock = std::chrono::steady_clock;

  /// `sets`: --set overrides kept for every restart. `real_time`: output instants shown no
  /// faster than the preset's playback speed (a user watching), else as fast as they come.
  GuiState(std::vector<std::string> sets, bool real_time);

  /// Loads `path`, takes its scheme, dr0 and surface viscosity as the edits, and starts it.
  /// False (and the case unchanged) when it does not load: error() says why.
  bool open(const std::string& path);
  /// One more --set override, from the next restart on.
  void add_set(const std::string& key_value);
  /// Starts the case again from t = 0 with the edits, playing. False: error() says why.
  bool restart();
  bool set_surface_viscosity(bool on);  // restarts
  bool set_split(bool on);              // restarts
  void edit_scheme(solver::SchemeKind scheme);
  void edit_dr0(double dr0);    // m
  void edit_nu_s(double nu_s);  // m²/s; from now on instead of the preset's coefficient

  void play();
  void pause();
  void step();  // one output instant, then pause
  void toggle_play();
  void set_real_time(bool on) { real_time_ = on; }

  void set_field(solver::Field field);  // and its physical range
  void set_colormap(render::Colormap map) { view_.colormap = map; }
  void set_range(float min, float max);  // a fixed range, until auto_range()
  void set_log_range(bool on) { view_.range.log = on; }
  /// The range from physical scales for the field shown (DESIGN §3), not from the frame.
  void auto_range();
  void set_overlay(bool on) { overlay_ = on; }
  void set_style(render::DrawStyle style) { view_.style = style; }
  /// The camera, one of camera_choices(): "whole flume", "structure", "gate", a probe's name,
  /// "follow <surge front probe>". False (and unchanged) when the open case has no such target.
  bool set_camera(const std::string& name);
  const std::string& camera() const { return camera_; }
  std::vector<std::string> camera_choices() const;
  /// The chart strip under the scene: "probe.column" series, as `output.charts` names them
  /// (the preset's to begin with). False when the open case has no such column.
  bool set_chart(const std::string& probe_column, bool on);
  bool chart_shown(const std::string& probe_column) const;
  /// Every probe column the strip can show, "probe.column".
  std::vector<std::string> chart_choices() const;
  /// The strip for the frame on screen, from the live plots' history: one chart per series
  /// and member (titled "off:"/"on:" in the split view). Empty: no strip.
  render::ChartStrip chart_strip() const;
  /// Scroll the panel column to its top or bottom on the next frame (a script's scroll_panels).
  void scroll_panels(bool to_bottom) { panel_scroll_ = to_bottom; }
  std::optional<bool> take_panel_scroll() { return std::exchange(panel_scroll_, std::nullopt); }

  void quit() { quit_ = true; }
  /// Ends the session with `exit_code`; the first failure's code and message are kept.
  void fail(int exit_code, const std::string& message);

  /// Takes the solver's next output instant when it is due (see new_frame()).
  void take_frames(Clock::time_point now);

  const std::string& preset_file() const { return preset_file_; }
  const std::string& case_name() const { return case_name_; }
  /// Successful open() calls so far (the Case panel's path and the window title follow it).
  std::uint64_t opened() const { return opened_; }
  /// The latest restart's preset (its second member in the split view).
  const Preset* preset() const { return preset_ ? &*preset_ : nullptr; }
  const PhysicsEdits& edits() const { return edits_; }
  const std::string& error() const { return error_; }
  const std::string& warnings() const { return warnings_; }
  const render::RenderSpec& view() const { return view_; }
  bool overlay() const { return overlay_; }
  bool real_time() const { return real_time_; }
  /// Frames a recording plays at: the preset's, or 30 with no case open.
  double playback_fps() const { return preset_ ? preset_->output.fps : 30.0; }

  const GuiFrame* shown() const { return shown_.get(); }
  /// The overlay labels of the frame on screen, one per member; null when there is none.
  const std::vector<render::OverlayInfo>* shown_infos() const;
  double shown_time() const;  // s, simulated
  /// True when take_frames() put a new output instant on screen in this pass.
  bool new_frame() const { return new_frame_; }
  /// True when the frame on screen belongs to the latest restart posted.
  bool shows_latest_restart() const;
  GuiSolverStatus status() const { return solver_.status(); }
  const LivePlots& plots() const { return plots_; }

  bool quitting() const { return quit_; }
  int exit_code() const { return exit_code_; }
  const std::string& exit_message() const { return exit_message_; }

 private:
  std::optional<Preset> load(const std::vector<std::string>& extra);
  std::vector<std::string> edit_sets() const;

  GuiSolver solver_;
  std::string preset_file_;
  std::string case_name_;
  std::uint64_t opened_ = 0;
  std::vector<std::string> sets_;
  std::optional<Preset> preset_;
  // Overlay labels by restart generation: frames of the previous case stay on screen, with
  // their own labels, until the new case's first frame arrives.
  std::map<std::uint64_t, std::vector<render::OverlayInfo>> infos_;
  PhysicsEdits edits_;
  std::string error_;
  std::string warnings_;  // the loaded preset's, as `run` prints them (e.g. a block short of whole rows)

  render::RenderSpec view_;
  bool range_auto_ = true;
  std::string camera_ = "whole flume";
  std::vector<std::string> charts_;  // "probe.column"
  std::optional<bool> panel_scroll_;
  bool real_time_ = true;
  bool overlay_ = true;

  std::unique_ptr<GuiFrame> shown_;
  bool new_frame_ = false;
  Clock::time_point last_take_{};
  LivePlots plots_;

  bool quit_ = false;
  int exit_code_ = 0;
  std::string exit_message_;
};

}  // namespace overtop::app

#include "app/gui/script_player.h"

#include <optional>

#include "render/colormap.h"
#include "solver/enum_names.h"

namespace overtop::app {

namespace {

// Passes a `wait` goes on in a run that is paused, finished or failed (it will not get there)
// before it gives up.
constexpr int kStalledPasses = 30;

std::optional<solver::Field> field_named(const std::string& name) {
  for (int f = 0; f < solver::kFieldCount; ++f)
    if (name == solver::field_name(static_cast<solver::Field>(f))) return static_cast<solver::Field>(f);
  return std::nullopt;
}

std::optional<render::Colormap> colormap_named(const std::string& name) {
  for (int c = 0; c < kColormapCount; ++c)
    if (name == render::colormap_name(static_cast<render::Colormap>(c))) return static_cast<render::Colormap>(c);
  return std::nullopt;
}

}  // namespace

GuiScriptPlayer::GuiScriptPlayer(GuiScript script, std::string file) : script_(std::move(script)), file_(std::move(file)) {}

// Counted from the first frame of the latest restart on screen, so that `wait` after a toggle
// waits in the new run, not in frames of the old one still queued.
bool GuiScriptPlayer::wait(GuiState& state, double seconds) {
  const GuiSolverStatus st = state.status();
  if (!state.shows_latest_restart()) return st.phase == GuiRunPhase::Failed || st.phase == GuiRunPhase::Empty;
  if (!wait_started_) {
    wait_started_ = true;
    wait_until_ = state.shown_time() + seconds;
    idle_waits_ = 0;
  }
  bool done = state.shown_time() >= wait_until_ - 1e-9;
  const bool stalled = st.phase != GuiRunPhase::Playing && st.phase != GuiRunPhase::Building && !state.new_frame();
  idle_waits_ = stalled ? idle_waits_ + 1 : 0;
  if (idle_waits_ > kStalledPasses) done = true;
  if (done) wait_started_ = false;
  return done;
}

bool GuiScriptPlayer::step(GuiState& state, GuiRecorder& recorder) {
  if (at_ >= script_.actions.size()) return false;
  const GuiAction& a = script_.actions[at_];
  const std::string where = file_ + ": line " + std::to_string(a.line) + ": ";
  const auto restarted = [&](bool ok) {
    if (!ok) state.fail(2, where + state.error());
  };
  bool done = true;
  switch (a.kind) {
    case GuiActionKind::Open:
      if (!state.open(a.text)) state.fail(2, where + "cannot open '" + a.text + "':\n" + state.error());
      break;
    case GuiActionKind::Set: state.add_set(a.text); break;
    case GuiActionKind::SurfaceViscosity:
      restarted(state.set_surface_viscosity(a.text == "toggle" ? !state.edits().surface_viscosity : a.text == "on"));
      break;
    case GuiActionKind::NuS:
      state.edit_nu_s(a.a);
      restarted(state.restart());
      break;
    case GuiActionKind::Scheme:
      state.edit_scheme(solver::value_of(solver::kSchemeNames, a.text).value_or(solver::SchemeKind::Wcsph));
      restarted(state.restart());
      break;
    case GuiActionKind::Dr0:
      state.edit_dr0(a.a);
      restarted(state.restart());
      break;
    case GuiActionKind::Split: restarted(state.set_split(a.text == "on")); break;
    case GuiActionKind::Field:
      if (const auto field = field_named(a.text)) state.set_field(*field);
      else state.fail(2, where + "expected a field name (as output.field), found '" + a.text + "'");
      break;
    case GuiActionKind::Colormap:
      if (const auto map = colormap_named(a.text)) state.set_colormap(*map);
      else state.fail(2, where + "expected viridis, cividis, turbo or diverging, found '" + a.text + "'");
      break;
    case GuiActionKind::Range:
      if (a.text == "auto") state.auto_range();
      else state.set_range(static_cast<float>(a.a), static_cast<float>(a.b));
      break;
    case GuiActionKind::Style:
      state.set_style(a.text == "fluid" ? render::DrawStyle::Fluid : render::DrawStyle::Particles);
      break;
    case GuiActionKind::Camera:
      if (!state.set_camera(a.text)) {
        std::string names;
        for (const std::string& n : state.camera_choices()) names += (names.empty() ? "" : ", ") + n;
        state.fail(2, where + "expected a camera of this case (" + names + "), found '" + a.text + "'");
      }
      break;
    case GuiActionKind::Chart: {
      const auto space = a.text.find_last_of(" \t");
      const std::string name = a.text.substr(0, a.text.find_last_not_of(" \t", space) + 1);
      if (!state.set_chart(name, a.text.substr(space + 1) == "on"))
        state.fail(2, where + "expected a probe column of this case (PROBE.COLUMN, as output.charts), found '" + name + "'");
      break;
    }
    case GuiActionKind::ScrollPanels: state.scroll_panels(a.text == "bottom"); break;
    case GuiActionKind::Play: state.play(); break;
    case GuiActionKind::Pause: state.pause(); break;
    case GuiActionKind::Step: state.step(); break;
    case GuiActionKind::Restart: restarted(state.restart()); break;
    case GuiActionKind::Wait: done = wait(state, a.a); break;
    case GuiActionKind::WaitFrames:
      done = ++waited_frames_ >= static_cast<int>(a.a);
      if (done) waited_frames_ = 0;
      break;
    case GuiActionKind::Screenshot: recorder.request_screenshot(a.text); break;
    case GuiActionKind::Record:
      if (a.text == "stop") recorder.stop();
      else recorder.start(a.text, state.playback_fps());
      break;
    case GuiActionKind::Quit: state.quit(); break;
  }
  if (done) ++at_;
  // Each `wait_frames` pass is a window frame to draw: that is what it counts.
  return done || a.kind == GuiActionKind::WaitFrames;
}

}  // namespace overtop::app

#include "app/gui/panels.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cstdio>
#include <string>

#include "render/colormap.h"
#include "solver/enum_names.h"

namespace overtop::app {

namespace {

const ImVec4 kErrorColour(1.0f, 0.45f, 0.4f, 1.0f);
const ImVec4 kWarningColour(1.0f, 0.8f, 0.35f, 1.0f);

template <std::size_t N>
void copy_to(std::array<char, N>& buf, const std::string& s) {
  std::snprintf(buf.data(), N, "%s", s.c_str());
}

void wrapped(const ImVec4& colour, const std::string& text) {
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextColored(colour, "%s", text.c_str());
  ImGui::PopTextWrapPos();
}

}  // namespace

GuiPanels::GuiPanels(GuiState& state, GuiRecorder& recorder) : state_(state), recorder_(recorder) {
  copy_to(screenshot_path_, "overtop-gui.png");
  copy_to(record_path_, "overtop-gui.mp4");
}

void GuiPanels::apply_keys(const std::vector<int>& keys) {
  if (ImGui::GetIO().WantCaptureKeyboard) return;  // typing into a text field
  for (int key : keys) {
    switch (key) {
      case GLFW_KEY_SPACE: state_.toggle_play(); break;
      case GLFW_KEY_RIGHT:
      case GLFW_KEY_PERIOD: state_.step(); break;
      case GLFW_KEY_R: state_.restart(); break;
      case GLFW_KEY_V: state_.set_surface_viscosity(!state_.edits().surface_viscosity); break;
      case GLFW_KEY_S: state_.set_split(!state_.edits().split); break;
      case GLFW_KEY_F:
        state_.set_field(static_cast<solver::Field>((static_cast<int>(state_.view().field) + 1) % solver::kFieldCount));
        break;
      case GLFW_KEY_C:
        state_.set_colormap(static_cast<render::Colormap>((static_cast<int>(state_.view().colormap) + 1) % kColormapCount));
        break;
      case GLFW_KEY_P: recorder_.request_screenshot(screenshot_path_.data()); break;
      case GLFW_KEY_ESCAPE:
      case GLFW_KEY_Q: state_.quit(); break;
      default: break;
    }
  }
}

void GuiPanels::draw(int height, double fps) {
  if (opened_ != state_.opened()) {
    copy_to(preset_path_, state_.preset_file());
    opened_ = state_.opened();
  }
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(kPanelWidth), static_cast<float>(height)));
  ImGui::Begin("Overtop", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoSavedSettings);
  ImGui::PushItemWidth(-130.0f);
  if (ImGui::CollapsingHeader("Case", ImGuiTreeNodeFlags_DefaultOpen)) case_panel(fps);
  if (ImGui::CollapsingHeader("Run", ImGuiTreeNodeFlags_DefaultOpen)) run_panel();
  if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) view_panel();
  if (ImGui::CollapsingHeader("Physics", ImGuiTreeNodeFlags_DefaultOpen)) physics_panel();
  if (ImGui::CollapsingHeader("Output", ImGuiTreeNodeFlags_DefaultOpen)) output_panel();
  if (ImGui::CollapsingHeader("Plots", ImGuiTreeNodeFlags_DefaultOpen)) plots_panel();
  if (ImGui::CollapsingHeader("Keys")) {
    ImGui::TextUnformatted("Space play/pause   → or . step   R restart\nV surface viscosity   S split view\n"
                           "F next field   C next colour map\nP screenshot   Q or Esc quit");
  }
  ImGui::PopItemWidth();
  // The column scrolls (wheel, scrollbar) when its panels are taller than the window.
  if (const std::optional<bool> bottom = state_.take_panel_scroll()) ImGui::SetScrollY(*bottom ? ImGui::GetScrollMaxY() : 0.0f);
  ImGui::End();
}

void GuiPanels::case_panel(double fps) {
  ImGui::SetNextItemWidth(-70.0f);
  const bool enter = ImGui::InputText("##preset", preset_path_.data(), preset_path_.size(),
                                      ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if (ImGui::Button("Open") || enter) state_.open(preset_path_.data());
  const GuiSolverStatus st = state_.status();
  if (const Preset* p = state_.preset()) {
    const std::string title = fmt::format("{} · {}", p->spec.name, solver::label_of(solver::kSchemeNames, state_.edits().scheme));
    ImGui::TextUnformatted(title.c_str());
  }
  ImGui::Text("%s   t = %.3f / %.2f s", phase_name(st.phase), state_.shown_time(), st.duration);
  const GuiFrame* shown = state_.shown();
  if (shown && !shown->samples.empty()) {
    const GuiSample& s = shown->samples[0];
    const double rate = st.wall_seconds_stepping > 0 ? st.time / st.wall_seconds_stepping : 0.0;
    ImGui::Text("%zu fluid particles, dt = %.2e s", s.fluid_particles, s.dt);
    ImGui::Text("%lld steps, %.3f sim s per wall s, %.0f fps", static_cast<long long>(st.steps), rate, fps);
  }
  if (!st.message.empty()) ImGui::TextColored(kErrorColour, "%s", st.message.c_str());
  if (!state_.error().empty()) wrapped(kErrorColour, state_.error());
  if (!state_.warnings().empty()) wrapped(kWarningColour, state_.warnings());
}

void GuiPanels::run_panel() {
  const bool playing = state_.status().phase == GuiRunPhase::Playing;
  if (ImGui::Button(playing ? "Pause" : "Play", ImVec2(70, 0))) {
    if (playing) state_.pause();
    else state_.play();
  }
  ImGui::SameLine();
  if (ImGui::Button("Step", ImVec2(70, 0))) state_.step();
  ImGui::SameLine();
  if (ImGui::Button("Restart", ImVec2(80, 0))) state_.restart();
  bool real_time = state_.real_time();
  if (ImGui::Checkbox("real time (the preset's playback speed)", &real_time)) state_.set_real_time(real_time);
}

void GuiPanels::view_panel() {
  const render::RenderSpec& view = state_.view();
  if (ImGui::BeginCombo("field", solver::field_name(view.field))) {
    for (int f = 0; f < solver::kFieldCount; ++f) {
      const auto field = static_cast<solver::Field>(f);
      if (ImGui::Selectable(solver::field_name(field), field == view.field)) state_.set_field(field);
    }
    ImGui::EndCombo();
  }
  if (ImGui::BeginCombo("colour map", render::colormap_name(view.colormap))) {
    for (int c = 0; c < kColormapCount; ++c) {
      const auto map = static_cast<render::Colormap>(c);
      if (ImGui::Selectable(render::colormap_name(map), map == view.colormap)) state_.set_colormap(map);
    }
    ImGui::EndCombo();
  }
  float range[2] = {view.range.min, view.range.max};
  if (ImGui::InputFloat2(("range [" + std::string(solver::field_unit(view.field)) + "]").c_str(), range, "%.4g") &&
      range[0] < range[1])
    state_.set_range(range[0], range[1]);
  bool log = view.range.log;
  if (ImGui::Checkbox("log", &log)) state_.set_log_range(log);
  ImGui::SameLine();
  if (ImGui::Button("physical scales")) state_.auto_range();
  ImGui::SameLine();
  bool overlay = state_.overlay();
  if (ImGui::Checkbox("overlay", &overlay)) state_.set_overlay(overlay);
  bool split = state_.edits().split;
  if (ImGui::Checkbox("split view: SV off | on", &split)) state_.set_split(split);
  int style = view.style == render::DrawStyle::Fluid ? 1 : 0;
  if (ImGui::Combo("style", &style, "particles\0fluid\0"))
    state_.set_style(style == 1 ? render::DrawStyle::Fluid : render::DrawStyle::Particles);
  if (ImGui::BeginCombo("camera", state_.camera().c_str())) {
    for (const std::string& name : state_.camera_choices())
      if (ImGui::Selectable(name.c_str(), name == state_.camera())) state_.set_camera(name);
    ImGui::EndCombo();
  }
  const std::vector<std::string> charts = state_.chart_choices();
  if (!charts.empty() && ImGui::TreeNode("chart strip")) {
    for (const std::string& name : charts) {
      bool on = state_.chart_shown(name);
      if (ImGui::Checkbox(name.c_str(), &on)) state_.set_chart(name, on);
    }
    ImGui::TreePop();
  }
}

void GuiPanels::physics_panel() {
  ImGui::TextDisabled("applied by restart");
  const PhysicsEdits& edits = state_.edits();
  bool changed = false;
  int scheme = edits.scheme == solver::SchemeKind::Isph ? 1 : 0;
  if (ImGui::Combo("scheme", &scheme, "WCSPH\0ISPH\0")) {
    state_.edit_scheme(scheme == 1 ? solver::SchemeKind::Isph : solver::SchemeKind::Wcsph);
    changed = true;
  }
  double dr0 = edits.dr0;
  if (ImGui::InputDouble("dr0 [m]", &dr0, 0.0, 0.0, "%.4g")) {
    state_.edit_dr0(std::max(dr0, 1e-4));  // a typed 0 or minus sign on the way to a number
    changed = true;
  }
  bool surface_viscosity = edits.surface_viscosity;
  if (ImGui::Checkbox("surface viscosity", &surface_viscosity)) state_.set_surface_viscosity(surface_viscosity);
  double nu_s = edits.nu_s;
  if (ImGui::InputDouble("ν_S [m²/s]", &nu_s, 0.0, 0.0, "%.3e")) {
    state_.edit_nu_s(nu_s);
    changed = true;
  }
  if (!edits.nu_s_edited) ImGui::TextDisabled("ν_S from the preset's coefficient");
  if (ImGui::Button("Apply (restart)") || (changed && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter))))
    state_.restart();
}

void GuiPanels::output_panel() {
  ImGui::SetNextItemWidth(-100.0f);
  ImGui::InputText("##png", screenshot_path_.data(), screenshot_path_.size());
  ImGui::SameLine();
  if (ImGui::Button("Screenshot")) recorder_.request_screenshot(screenshot_path_.data());
  ImGui::SetNextItemWidth(-100.0f);
  ImGui::InputText("##mp4", record_path_.data(), record_path_.size());
  ImGui::SameLine();
  if (recorder_.recording()) {
    if (ImGui::Button("Stop", ImVec2(90, 0))) recorder_.stop();
    ImGui::Text("recording %d frames to %s", recorder_.frames_written(), recorder_.path().c_str());
  } else if (ImGui::Button("Record", ImVec2(90, 0))) {
    recorder_.start(record_path_.data(), state_.playback_fps());
  }
  if (!recorder_.notice().empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("%s", recorder_.notice().c_str());
    ImGui::PopTextWrapPos();
  }
}

void GuiPanels::plots_panel() {
  const auto& plots = state_.plots().members();
  if (plots.empty()) {
    ImGui::TextDisabled("no samples yet");
    return;
  }
  const std::size_t series = plots[0].size();
  const float width = ImGui::GetContentRegionAvail().x;
  for (std::size_t i = 0; i < series; ++i) {
    ImGui::TextUnformatted(plots[0][i].label.c_str());
    for (std::size_t k = 0; k < plots.size(); ++k) {
      if (i >= plots[k].size()) continue;
      const auto& v = plots[k][i].values;
      const std::string overlay =
          (plots.size() > 1 ? std::string(k == 0 ? "off: " : "on: ") : std::string()) + (v.empty() ? "" : fmt::format("{:.3g}", v.back()));
      ImGui::PushID(static_cast<int>(i * 8 + k));
      ImGui::PlotLines("##plot", v.data(), static_cast<int>(v.size()), 0, overlay.c_str(), FLT_MAX, FLT_MAX,
                       ImVec2(width, 42.0f));
      ImGui::PopID();
    }
  }
}

}  // namespace overtop::app

#include "app/gui/script.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "solver/enum_names.h"

namespace overtop::app {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

bool parse_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  std::size_t used = 0;
  try {
    out = std::stod(s, &used);
  } catch (...) {
    return false;
  }
  return used == s.size() && std::isfinite(out);
}

struct Verb {
  GuiActionKind kind;
  enum Arg { None, Text, Number, TwoNumbersOrAuto, Switch, SwitchOrToggle, Count, PathOrStop } arg;
  const char* expected;
};

const std::map<std::string, Verb>& verbs() {
  static const std::map<std::string, Verb> v = {
      {"open", {GuiActionKind::Open, Verb::Text, "open PRESET_PATH"}},
      {"set", {GuiActionKind::Set, Verb::Text, "set KEY.PATH=VALUE"}},
      {"surface_viscosity", {GuiActionKind::SurfaceViscosity, Verb::SwitchOrToggle, "surface_viscosity on|off|toggle"}},
      {"nu_s", {GuiActionKind::NuS, Verb::Number, "nu_s VALUE (m²/s, ≥ 0)"}},
      {"scheme", {GuiActionKind::Scheme, Verb::Text, "scheme wcsph|isph"}},
      {"dr0", {GuiActionKind::Dr0, Verb::Number, "dr0 VALUE (m, > 0)"}},
      {"split", {GuiActionKind::Split, Verb::Switch, "split on|off"}},
      {"field", {GuiActionKind::Field, Verb::Text, "field NAME (as output.field in a preset)"}},
      {"colormap", {GuiActionKind::Colormap, Verb::Text, "colormap viridis|cividis|turbo|diverging"}},
      {"range", {GuiActionKind::Range, Verb::TwoNumbersOrAuto, "range MIN MAX (MIN < MAX) or range auto"}},
      {"style", {GuiActionKind::Style, Verb::Text, "style particles|fluid"}},
      {"camera", {GuiActionKind::Camera, Verb::Text, "camera NAME (whole flume, structure, gate, a probe, follow PROBE)"}},
      {"chart", {GuiActionKind::Chart, Verb::Text, "chart PROBE.COLUMN on|off"}},
      {"scroll_panels", {GuiActionKind::ScrollPanels, Verb::Text, "scroll_panels top|bottom"}},
      {"play", {GuiActionKind::Play, Verb::None, "play"}},
      {"pause", {GuiActionKind::Pause, Verb::None, "pause"}},
      {"step", {GuiActionKind::Step, Verb::None, "step"}},
      {"restart", {GuiActionKind::Restart, Verb::None, "restart"}},
      {"wait", {GuiActionKind::Wait, Verb::Number, "wait SECONDS (simulated, ≥ 0)"}},
      {"wait_frames", {GuiActionKind::WaitFrames, Verb::Count, "wait_frames N (N ≥ 1)"}},
      {"screenshot", {GuiActionKind::Screenshot, Verb::Text, "screenshot PATH.png"}},
      {"record", {GuiActionKind::Record, Verb::PathOrStop, "record PATH.mp4 or record stop"}},
      {"quit", {GuiActionKind::Quit, Verb::None, "quit"}},
  };
  return v;
}

std::string verb_list() {
  std::string s;
  for (const auto& [name, verb] : verbs()) s += (s.empty() ? "" : ", ") + name;
  return s;
}

}  // namespace

GuiScript parse_gui_script(const std::string& text, const std::string& file) {
  GuiScript script;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    const auto hash = raw.find('#');
    const std::string line = trim(hash == std::string::npos ? raw : raw.substr(0, hash));
    if (line.empty()) continue;
    const auto space = line.find_first_of(" \t");
    const std::string word = line.substr(0, space);
    const std::string rest = space == std::string::npos ? "" : trim(line.substr(space));
    const std::string where = "line " + std::to_string(line_no);
    auto it = verbs().find(word);
    if (it == verbs().end()) {
      script.problems.push_back({file, where, "one of " + verb_list(), "'" + word + "'"});
      continue;
    }
    const Verb& verb = it->second;
    GuiAction a;
    a.kind = verb.kind;
    a.line = line_no;
    bool ok = true;
    std::istringstream args(rest);
    std::string x, y, extra;
    switch (verb.arg) {
      case Verb::None: ok = rest.empty(); break;
      case Verb::Text:
        a.text = rest;
        ok = !rest.empty();
        if (ok && verb.kind == GuiActionKind::Set) ok = rest.find('=') != std::string::npos && rest.front() != '=';
        if (ok && verb.kind == GuiActionKind::Scheme) ok = solver::value_of(solver::kSchemeNames, rest).has_value();
        if (ok && verb.kind == GuiActionKind::Style) ok = rest == "particles" || rest == "fluid";
        if (ok && verb.kind == GuiActionKind::ScrollPanels) ok = rest == "top" || rest == "bottom";
        if (ok && verb.kind == GuiActionKind::Chart) {
          const auto last = rest.find_last_of(" \t");
          const std::string on = last == std::string::npos ? "" : rest.substr(last + 1);
          ok = last != std::string::npos && (on == "on" || on == "off") && trim(rest.substr(0, last)).find('.') != std::string::npos;
        }
        break;
      case Verb::Number:
        ok = parse_number(rest, a.a) && a.a >= 0.0 && (verb.kind != GuiActionKind::Dr0 || a.a > 0.0);
        break;
      case Verb::Count:
        ok = parse_number(rest, a.a) && a.a >= 1.0 && a.a == std::floor(a.a);
        break;
      case Verb::TwoNumbersOrAuto:
        if (rest == "auto") {
          a.text = "auto";
        } else {
          args >> x >> y >> extra;
          ok = extra.empty() && parse_number(x, a.a) && parse_number(y, a.b) && a.a < a.b;
        }
        break;
      case Verb::Switch:
        a.text = rest;
        ok = rest == "on" || rest == "off";
        break;
      case Verb::SwitchOrToggle:
        a.text = rest;
        ok = rest == "on" || rest == "off" || rest == "toggle";
        break;
      case Verb::PathOrStop:
        a.text = rest;
        ok = !rest.empty();
        break;
    }
    if (!ok) {
      script.problems.push_back({file, where, verb.expected, "'" + line + "'"});
      continue;
    }
    script.actions.push_back(a);
  }
  return script;
}

GuiScript read_gui_script(const std::filesystem::path& file, std::size_t max_bytes) {
  auto refused = [&](const std::string& expected, const std::string& found) {
    GuiScript s;
    s.problems.push_back({file.string(), "", expected, found});
    return s;
  };
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) return refused("a readable script file", "a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) return refused("a readable script file", "none (cannot open it)");
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)
      return refused("a script of at most " + std::to_string(max_bytes) + " bytes", "a larger file");
  }
  if (in.bad()) return refused("a readable script file", "a read error");
  return parse_gui_script(text, file.string());
}

}  // namespace overtop::app

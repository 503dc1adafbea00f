#include "app/compare/plan.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

#include "solver/spec.h"

namespace overtop::app {
namespace {

const std::string kNuSFlag = "--nu-s";
const std::string kSweepFlag = "--sweep";

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

// The whole text as a finite number, or nothing ("1e-3" yes, "1e-3x", "true" no).
std::optional<double> parse_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// Several members whose folders would share a name still get their own (numbered) folder,
// but a user reading runs/ should see which is which, so the slug carries the value.
void add_member(ComparePlan& plan, std::string label, std::string slug, std::vector<std::string> overrides,
                std::string swept_text = "", std::optional<double> swept_value = std::nullopt) {
  CompareMember m;
  m.label = std::move(label);
  m.slug = folder_slug(slug);
  m.overrides = std::move(overrides);
  m.swept_text = std::move(swept_text);
  m.swept_value = swept_value;
  plan.members.push_back(std::move(m));
}

std::string sv_on_label(double nu_s) { return "surface viscosity on (ν_S = " + format_value(nu_s) + " m²/s)"; }

// ν_S given directly replaces a coefficient (the loader takes one or the other, not both), so
// the member's surface_viscosity block is the resolved one with "nu" in place of "coefficient";
// criterion, ramp and the rest stay as the preset has them.
std::string nu_override(const nlohmann::json& resolved, double nu) {
  nlohmann::json sv = resolved.contains("surface_viscosity") ? resolved["surface_viscosity"] : nlohmann::json::object();
  sv.erase("coefficient");
  sv["enabled"] = true;
  sv["nu"] = nu;
  return "surface_viscosity=" + sv.dump();
}

void plan_nu_sweep(const std::string& list, ComparePlan& plan, std::vector<Problem>& problems) {
  plan.kind = CompareKind::SurfaceViscositySweep;
  plan.swept_key = "surface_viscosity.nu";
  const std::vector<std::string> values = split_values(list);
  for (const std::string& text : values) {
    const std::optional<double> nu = parse_number(text);
    if (!nu || *nu < 0.0) {
      problems.push_back({kNuSFlag, "", "surface viscosities ν_S >= 0 (m^2/s), comma-separated", "\"" + text + "\""});
      continue;
    }
    if (*nu == 0.0)
      add_member(plan, "surface viscosity off (ν_S = 0)", "nu_s-0", {"surface_viscosity.enabled=false"}, text, 0.0);
    else
      add_member(plan, sv_on_label(*nu), "nu_s-" + text, {nu_override(plan.base.resolved, *nu)}, text, *nu);
  }
  if (values.size() < 2)
    problems.push_back({kNuSFlag, "", "at least two values to compare", "\"" + list + "\""});
}

void plan_key_sweep(const std::string& argument, ComparePlan& plan, std::vector<Problem>& problems) {
  plan.kind = CompareKind::KeySweep;
  const std::size_t eq = argument.find('=');
  const std::string key = eq == std::string::npos ? "" : trim(argument.substr(0, eq));
  if (key.empty()) {
    problems.push_back({kSweepFlag, "", "key.path=v1,v2,...", "\"" + argument + "\""});
    return;
  }
  // Members share one timeline (the output instants) and one video frame.
  const std::string root = key.substr(0, key.find('.'));
  if (root == "output" || root == "duration" || root == "name") {
    problems.push_back({kSweepFlag, "",
                        "a key other than output.*, duration and name (the members share one video and "
                        "one timeline)",
                        "\"" + key + "\""});
    return;
  }
  plan.swept_key = key;
  const std::vector<std::string> values = split_values(argument.substr(eq + 1));
  if (values.size() < 2) problems.push_back({kSweepFlag, "", "at least two values to compare", "\"" + argument + "\""});
  // A crest-height sweep is the overtopping chart (q/sqrt(g H³) against Rc/H), which shows
  // surface viscosity off and on: each crest height runs both.
  const bool both_sv = key == kCrestHeightKey;
  for (const std::string& text : values) {
    if (text.empty()) {
      problems.push_back({kSweepFlag, "", "no empty value in the list", "\"" + argument + "\""});
      continue;
    }
    if (both_sv) {
      add_member(plan, key + " = " + text + ", surface viscosity off", key + "-" + text + "-sv-off",
                 {key + "=" + text, "surface_viscosity.enabled=false"}, text, parse_number(text));
      add_member(plan, key + " = " + text + ", surface viscosity on", key + "-" + text + "-sv-on",
                 {key + "=" + text, "surface_viscosity.enabled=true"}, text, parse_number(text));
      continue;
    }
    add_member(plan, key + " = " + text, key + "-" + text, {key + "=" + text}, text, parse_number(text));
  }
}

// The same problem for several members (a bad key swept) is reported once.
void add_once(std::vector<Problem>& problems, Problem p) {
  for (const Problem& q : problems)
    if (format_problem(q) == format_problem(p)) return;
  problems.push_back(std::move(p));
}

}  // namespace

std::vector<std::string> split_values(const std::string& list) {
  std::vector<std::string> values;
  std::string current;
  int depth = 0;
  bool quoted = false;
  for (char c : list) {
    if (c == '"') quoted = !quoted;
    if (!quoted && (c == '[' || c == '{')) ++depth;
    if (!quoted && (c == ']' || c == '}')) --depth;
    if (c == ',' && depth == 0 && !quoted) {
      values.push_back(trim(current));
      current.clear();
    } else {
      current += c;
    }
  }
  values.push_back(trim(current));
  return values;
}

std::string format_value(double v) {
  const double a = std::fabs(v);
  if (a == 0.0 || (a >= 1e-2 && a < 1e4)) return fmt::format("{:.3g}", v);
  int exponent = static_cast<int>(std::floor(std::log10(a)));
  double mantissa = v / std::pow(10.0, exponent);
  // Rounding to three digits can carry into the next decade (9.996e-4 → 10·10⁻⁴).
  std::string text = fmt::format("{:.3g}", mantissa);
  if (std::fabs(std::strtod(text.c_str(), nullptr)) >= 10.0) {
    ++exponent;
    text = fmt::format("{:.3g}", mantissa / 10.0);
  }
  static const char* const kSuperscripts[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string power;
  const std::string digits = std::to_string(std::abs(exponent));
  for (char d : digits) power += kSuperscripts[d - '0'];
  std::string out = text;
  if (out == "1") out.clear();
  else if (out == "-1") out = "-";
  else out += "·";
  return out + "10" + (exponent < 0 ? "⁻" : "") + power;
}

std::string folder_slug(const std::string& text) {
  std::string slug;
  for (char c : text) {
    const bool safe = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    slug += safe ? c : '_';
  }
  while (!slug.empty() && slug.front() == '.') slug.erase(slug.begin());
  if (slug.size() > 80) slug.resize(80);
  return slug.empty() ? "member" : slug;
}

ComparePlanResult plan_compare(const CompareRequest& request) {
  ComparePlanResult result;
  if (request.nu_s && request.sweep) {
    result.problems.push_back({kNuSFlag, "", "either --nu-s or --sweep, not both", "both"});
    return result;
  }
  LoadResult base = load_preset(request.preset_file, request.sets);
  if (!base.ok()) {
    result.problems = std::move(base.problems);
    return result;
  }
  ComparePlan plan;
  plan.preset_file = request.preset_file;
  plan.sets = request.sets;
  plan.base = std::move(*base.preset);

  const solver::SurfaceViscositySpec& sv = plan.base.spec.surface_viscosity;
  if (!request.nu_s && !request.sweep && !sv.nu && !sv.coefficient) {
    // Off and on needs an "on" to compare with: say so at the block, not as a --set problem.
    result.problems.push_back({request.preset_file.string(), "/surface_viscosity",
                               "a surface viscosity (\"nu\" in m^2/s or \"coefficient\") for compare's \"on\" "
                               "member, or --nu-s v1,v2,... to give them",
                               "neither"});
    return result;
  }
  if (request.nu_s) {
    plan_nu_sweep(*request.nu_s, plan, result.problems);
  } else if (request.sweep) {
    plan_key_sweep(*request.sweep, plan, result.problems);
  } else {
    add_member(plan, "surface viscosity off", "sv-off", {"surface_viscosity.enabled=false"});
    add_member(plan, "surface viscosity on", "sv-on", {"surface_viscosity.enabled=true"});
  }
  if (!result.problems.empty()) return result;

  // A member's own video, PNG frames and VTK are off: compare draws every member into one
  // video, and its resolved.json should say what its folder holds.
  const std::vector<std::string> no_frames{"output.video=false", "output.png=false", "output.vtk=false"};
  for (CompareMember& m : plan.members) {
    // Each override's problems name the flag it came from.
    const std::string member_flag = request.nu_s ? kNuSFlag : request.sweep ? kSweepFlag : "compare";
    std::vector<std::string> sets = request.sets, flags(request.sets.size(), "--set");
    sets.insert(sets.end(), m.overrides.begin(), m.overrides.end());
    flags.resize(sets.size(), member_flag);
    sets.insert(sets.end(), no_frames.begin(), no_frames.end());
    flags.resize(sets.size(), "compare");
    LoadResult loaded = load_preset(request.preset_file, sets, flags);
    if (!loaded.ok()) {
      for (Problem& p : loaded.problems) add_once(result.problems, std::move(p));
      continue;
    }
    for (Problem& w : loaded.warnings) add_once(result.warnings, std::move(w));
    m.preset = std::move(*loaded.preset);
    if (plan.kind == CompareKind::SurfaceViscosityOnOff && m.preset.spec.surface_viscosity.enabled)
      m.label = sv_on_label(solver::resolved_surface_viscosity(m.preset.spec));
  }
  if (result.problems.empty()) result.plan = std::move(plan);
  return result;
}

}  // namespace overtop::app

#include "app/preset/camera_view.h"

#include <algorithm>

#include <fmt/format.h>

#include "solver/probes/wave_gauge.h"
#include "solver/structure.h"

namespace overtop::app {

namespace {

render::Region point_box(double x, double y) {
  const auto fx = static_cast<float>(x), fy = static_cast<float>(y);
  return {{fx, fy}, {fx, fy}};
}

std::string target_names(const solver::CaseSpec& spec) {
  std::string names = "\"structure\", \"gate\"";
  for (const solver::ProbeSpec& p : spec.probes) names += ", \"" + p.name + "\"";
  return names;
}

}  // namespace

double default_view_margin(const solver::CaseSpec& spec) {
  const solver::Vec2 size = spec.domain.max - spec.domain.min;
  return 0.05 * std::max(size.x(), size.y());
}

std::optional<render::Region> target_box(const solver::CaseSpec& spec, const std::string& target) {
  const double still = solver::still_water_level(spec);
  if (target == "structure") {
    if (!spec.structure) return std::nullopt;
    const solver::StructureSpec& s = *spec.structure;
    const solver::Vec2 landward = solver::crest_landward_edge(s);
    return render::Region{{static_cast<float>(s.toe_x), static_cast<float>(std::min(s.bed_level, s.basin_floor))},
                          {static_cast<float>(landward.x()), static_cast<float>(solver::crest_level(s))}};
  }
  if (target == "gate") {
    for (const solver::ProbeSpec& p : spec.probes)
      if (p.type == solver::ProbeType::OvertoppingGate)
        return point_box(p.x, spec.structure ? solver::crest_level(*spec.structure) : still);
    return std::nullopt;
  }
  for (const solver::ProbeSpec& p : spec.probes) {
    if (p.name != target) continue;
    switch (p.type) {
      case solver::ProbeType::Pressure:
      case solver::ProbeType::SurgeFront: return point_box(p.position.x(), p.position.y());
      case solver::ProbeType::WaveGauge:
      case solver::ProbeType::OvertoppingGate: return point_box(p.x, still);
      case solver::ProbeType::Runup: return target_box(spec, "structure");
    }
  }
  return std::nullopt;
}

std::optional<render::Region> named_view(const solver::CaseSpec& spec, const std::string& target, double margin) {
  std::optional<render::Region> box = target_box(spec, target);
  if (!box) return std::nullopt;
  // A point target gets a square of twice the margin; the frame's aspect ratio widens it.
  const auto m = static_cast<float>(std::max(margin, 1e-3));
  box->min = {box->min[0] - m, box->min[1] - m};
  box->max = {box->max[0] + m, box->max[1] + m};
  return box;
}

std::optional<render::FollowFront> follow_front(const solver::CaseSpec& spec, const std::string& name) {
  for (const solver::ProbeSpec& p : spec.probes) {
    if (p.type != solver::ProbeType::SurgeFront || !(name == "front" || name == p.name)) continue;
    render::FollowFront f;
    f.probe = p.name;
    f.origin_x = static_cast<float>(p.position.x());
    f.direction = p.direction < 0.0 ? -1.0f : 1.0f;
    f.width = static_cast<float>(0.5 * (spec.domain.max.x() - spec.domain.min.x()));
    return f;
  }
  return std::nullopt;
}

namespace {

// `{"follow": …}`: a window of `width` metres following a surge front.
std::optional<render::FollowFront> read_follow(JsonObject& view, const solver::CaseSpec& spec) {
  const std::string name = view.string("follow", "front");
  const std::optional<render::FollowFront> found = follow_front(spec, name);
  render::FollowFront f = found.value_or(render::FollowFront{});
  if (!found) f.width = static_cast<float>(0.5 * (spec.domain.max.x() - spec.domain.min.x()));
  f.width = static_cast<float>(view.number("width", f.width));
  if (!(f.width > 0.0f)) view.add_problem("width", "a number > 0 (m, the window's width)", fmt::format("{}", f.width));
  f.lead = static_cast<float>(view.number("lead", f.lead));
  if (!(f.lead >= 0.0f && f.lead <= 0.45f))
    view.add_problem("lead", "a number in [0, 0.45] (of the width: how far ahead of the centre the front sits)",
                     fmt::format("{}", f.lead));
  f.smoothing = static_cast<float>(view.number("smoothing", f.smoothing));
  if (!(f.smoothing >= 0.0f))
    view.add_problem("smoothing", "a number >= 0 (s, the camera's easing time; 0: none)", fmt::format("{}", f.smoothing));
  const char* one_of = "a view takes one of \"follow\", \"target\" or \"min\" and \"max\"";
  view.forbid("target", one_of);
  view.forbid("min", one_of);
  view.forbid("max", one_of);
  view.forbid("margin", "only a view with a \"target\" takes it");
  if (!found) {
    std::string fronts;
    for (const solver::ProbeSpec& p : spec.probes)
      if (p.type == solver::ProbeType::SurgeFront) fronts += (fronts.empty() ? "\"" : ", \"") + p.name + "\"";
    view.add_problem("follow",
                     "\"front\" or the name of a surge_front probe (the front it follows); this case has " +
                         (fronts.empty() ? std::string("none") : fronts),
                     json_quoted(name));
    return std::nullopt;
  }
  return f;
}

// The region `output.view` keeps in view; a follow camera goes to `follow` instead.
std::optional<render::Region> read_camera_region(JsonObject& output, const solver::CaseSpec& spec,
                                                 std::optional<render::FollowFront>& follow) {
  if (!output.has("view")) return std::nullopt;
  double margin = default_view_margin(spec);
  // A named target, grown by the margin; a problem on `where`/`key` when the case has no such thing.
  auto named = [&](JsonObject& where, std::string_view key, const std::string& target) -> std::optional<render::Region> {
    std::optional<render::Region> box = target_box(spec, target);
    if (!box) {
      where.add_problem(key, "\"structure\" (with a \"structure\" block), \"gate\" (with an overtopping_gate probe) or a "
                             "probe name; this case has " + target_names(spec),
                        json_quoted(target));
      return std::nullopt;
    }
    return named_view(spec, target, margin);
  };
  if (output.is_string("view")) return named(output, "view", output.string("view", ""));
  JsonObject view = output.object("view");
  if (view.has("follow")) {
    follow = read_follow(view, spec);
    return std::nullopt;
  }
  if (view.has("target")) {
    const bool is_name = view.is_string("target");
    const std::string target = view.string("target", "");
    margin = view.number("margin", margin);
    if (!(margin >= 0.0)) view.add_problem("margin", "a number >= 0 (m)", fmt::format("{}", margin));
    view.forbid("min", "a view takes either a \"target\" or \"min\" and \"max\"");
    view.forbid("max", "a view takes either a \"target\" or \"min\" and \"max\"");
    return is_name ? named(view, "target", target) : std::nullopt;  // else string() said why
  }
  view.forbid("margin", "only a view with a \"target\" takes it");
  // Both looked up, so that a missing "max" is reported beside a missing "min".
  const bool has_min = view.require("min", "[x, y] (m), or a \"target\"");
  const bool has_max = view.require("max", "[x, y] (m)");
  const Point lo = view.point("min", {0.0, 0.0}), hi = view.point("max", {1.0, 1.0});
  if (!has_min || !has_max) return std::nullopt;
  if (!(lo[0] < hi[0] && lo[1] < hi[1])) {
    view.add_problem("max", "a point above and right of \"min\" (m)",
                     fmt::format("[{}, {}] with min [{}, {}]", hi[0], hi[1], lo[0], lo[1]));
    return std::nullopt;
  }
  const bool overlaps = lo[0] < spec.domain.max.x() && hi[0] > spec.domain.min.x() && lo[1] < spec.domain.max.y() &&
                        hi[1] > spec.domain.min.y();
  if (!overlaps)
    view.add_problem("min", "a region that overlaps the domain",
                     fmt::format("[{}, {}] to [{}, {}]", lo[0], lo[1], hi[0], hi[1]));
  return render::Region{{static_cast<float>(lo[0]), static_cast<float>(lo[1])},
                        {static_cast<float>(hi[0]), static_cast<float>(hi[1])}};
}

}  // namespace

void read_camera_view(JsonObject& output, const solver::CaseSpec& spec, render::RenderSpec& render) {
  render.follow.reset();
  render.view = read_camera_region(output, spec, render.follow);
}

}  // namespace overtop::app

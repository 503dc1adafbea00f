#pragma once
// The preset's `output.view`, the camera: a region in metres, or a named target of the case
// (its structure, its overtopping gate, a probe) grown by a margin. Names are resolved here,
// where the case's geometry is known, so the renderer only ever sees a region.
#include <optional>
#include <string>

#include "app/preset/json_reader.h"
#include "render/render_spec.h"
#include "solver/spec.h"

namespace overtop::app {

/// Margin around a named target when the preset gives none: 5 % of the domain's larger side.
double default_view_margin(const solver::CaseSpec& spec);

/// The box a named target covers (before the margin): "structure" from its toe to the crest's
/// landward edge, bed to crest; "gate" the first overtopping gate's crest point (x, crest level
/// or still water level); a probe its point or, for a gauge, (x, still water level).
/// Nullopt when the case has no such target.
std::optional<render::Region> target_box(const solver::CaseSpec& spec, const std::string& target);

/// A named target's box grown by `margin` (m) on every side: what `output.view: "structure"`
/// shows. Nullopt when the case has no such target.
std::optional<render::Region> named_view(const solver::CaseSpec& spec, const std::string& target, double margin);

/// The surge_front probe `name` ("front": the case's first) as a follow camera with the
/// default width (half the domain's length), lead and smoothing. Nullopt when there is none.
std::optional<render::FollowFront> follow_front(const solver::CaseSpec& spec, const std::string& name);

/// Read `output.view` ("structure", {"target": …, "margin": m}, {"min": [x, y], "max": [x, y]}
/// or {"follow": "front" | a surge_front probe, "width": m, "lead": f, "smoothing": s}) from
/// `output` into `render` (its view or its follow camera); problems go to the reader. Neither
/// set: the whole domain.
void read_camera_view(JsonObject& output, const solver::CaseSpec& spec, render::RenderSpec& render);

}  // namespace overtop::app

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

/// Read `output.view` ("structure", {"target": …, "margin": m} or {"min": [x, y], "max": [x, y]})
/// from `output`; problems go to the reader. Nullopt: the whole domain.
std::optional<render::Region> read_camera_view(JsonObject& output, const solver::CaseSpec& spec);

}  // namespace overtop::app

#pragma once
// What a frame looks like: size, field, colour map and a fixed range, drawing style, the part
// of the flume in view. Plain data.
#include <array>
#include <optional>
#include <string>

#include "solver/enum_names.h"
#include "solver/snapshot.h"

namespace overtop::render {

enum class Colormap { Viridis, Cividis, Turbo, Diverging };

/// How water is drawn: one disc per particle (what an SPH specialist checks), or a continuous
/// body with a free-surface line (what a report or a class is shown), spray as drops.
enum class DrawStyle { Particles, Fluid };
inline constexpr std::array kDrawStyleNames{solver::EnumName<DrawStyle>{DrawStyle::Particles, "particles"},
                                            solver::EnumName<DrawStyle>{DrawStyle::Fluid, "fluid"}};

// A fixed colour range for the whole run, so that frames are comparable.
struct ValueRange {
  float min = 0.0f;
  float max = 1.0f;
  bool log = false;  // log10 scale (viscosities)
};

/// A rectangle of the flume in metres, min < max on both axes.
struct Region {
  std::array<float, 2> min{0.0f, 0.0f};
  std::array<float, 2> max{1.0f, 1.0f};
};

/// A camera on a moving front (a surge front probe): the window `width` metres wide, the whole
/// scene's height, centred `lead`·width behind the front in its running direction, easing
/// towards it with time constant `smoothing` (s, simulated).
struct FollowFront {
  std::string probe;            // the reading's probe name ...
  std::string column = "front_x";  // ... and column: distance from `origin_x` along `direction`
  float origin_x = 0.0f;        // m, where the probe measures from
  float direction = 1.0f;       // +1: the front runs to +x
  float width = 1.0f;           // m
  float lead = 0.2f;            // of the width: the front sits 0.5 + lead across the window
  float smoothing = 0.2f;       // s
};

struct RenderSpec {
  int width = 1280;
  int height = 720;
  solver::Field field = solver::Field::Pressure;
  Colormap colormap = Colormap::Viridis;
  ValueRange range;
  bool overlay = true;
  DrawStyle style = DrawStyle::Particles;
  /// The camera: the region kept in view (aspect kept, so more shows along one axis); none
  /// frames the whole domain and its walls.
  std::optional<Region> view;
  /// A camera following a front instead of a fixed region (view is then unset).
  std::optional<FollowFront> follow;
};

// Text the overlay shows beside the colour bar; constant over a run.
struct OverlayInfo {
  std::string case_name;
  std::string scheme;         // "WCSPH" / "ISPH"
  bool surface_viscosity = false;
  std::string label;          // compare: "surface viscosity off" ...
  std::string title;          // replaces case · scheme · SV on the first line when not empty
  std::string caption;        // one or two lines under the colour bar (the preset's description)
};

}  // namespace overtop::render

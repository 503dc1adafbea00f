#pragma once
// What a frame looks like: size, field, colour map and a fixed range. Plain data.
#include <string>

#include "solver/snapshot.h"

namespace overtop::render {

enum class Colormap { Viridis, Cividis, Turbo, Diverging };

// A fixed colour range for the whole run, so that frames are comparable.
struct ValueRange {
  float min = 0.0f;
  float max = 1.0f;
  bool log = false;  // log10 scale (viscosities)
};

struct RenderSpec {
  int width = 1280;
  int height = 720;
  solver::Field field = solver::Field::Pressure;
  Colormap colormap = Colormap::Viridis;
  ValueRange range;
  bool overlay = true;
};

// Text the overlay shows beside the colour bar; constant over a run.
struct OverlayInfo {
  std::string case_name;
  std::string scheme;         // "WCSPH" / "ISPH"
  bool surface_viscosity = false;
  std::string label;          // compare: "surface viscosity off" ...
};

}  // namespace overtop::render

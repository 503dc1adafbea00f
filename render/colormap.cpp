#include "render/colormap.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "render/colormap_tables.h"

namespace overtop::render {

ColormapLut ColormapLut::parse_csv(const std::string& name, const std::string& text) {
  ColormapLut lut;
  std::istringstream in(text);
  std::string line;
  int count = 0, line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    float c[3];
    char comma1 = 0, comma2 = 0;
    std::istringstream fields(line);
    fields >> c[0] >> comma1 >> c[1] >> comma2 >> c[2];
    if (!fields || comma1 != ',' || comma2 != ',')
      throw std::runtime_error("colour map '" + name + "': line " + std::to_string(line_no) +
                               ": expected r,g,b in [0,1], found '" + line + "'");
    if (count >= kSize) break;
    auto to_byte = [](float v) {
      return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
    };
    lut.entries_[count++] = Rgba8{to_byte(c[0]), to_byte(c[1]), to_byte(c[2]), 255};
  }
  if (count != kSize)
    throw std::runtime_error("colour map '" + name + "': expected " + std::to_string(kSize) +
                             " entries, found " + std::to_string(count));
  return lut;
}

Rgba8 ColormapLut::at(float t) const {
  if (!std::isfinite(t)) return std::isnan(t) ? kInvalidValueColour : entries_[t > 0 ? kSize - 1 : 0];
  const float clamped = std::clamp(t, 0.0f, 1.0f);
  return entries_[static_cast<int>(clamped * (kSize - 1) + 0.5f)];
}

const ColormapLut& colormap_lut(Colormap map) {
  // Function-local statics: parsed on first use, thread-safe initialisation, never mutated.
  static const ColormapLut viridis = ColormapLut::parse_csv("viridis", kColormapCsv_viridis);
  static const ColormapLut cividis = ColormapLut::parse_csv("cividis", kColormapCsv_cividis);
  static const ColormapLut turbo = ColormapLut::parse_csv("turbo", kColormapCsv_turbo);
  static const ColormapLut diverging = ColormapLut::parse_csv("diverging", kColormapCsv_diverging);
  switch (map) {
    case Colormap::Viridis: return viridis;
    case Colormap::Cividis: return cividis;
    case Colormap::Turbo: return turbo;
    case Colormap::Diverging: return diverging;
  }
  return viridis;
}

Colormap default_colormap(solver::Field field) {
  switch (field) {
    case solver::Field::DensityError:
    case solver::Field::Vorticity: return Colormap::Diverging;
    default: return Colormap::Viridis;
  }
}

float range_position(float value, const ValueRange& range) {
  if (range.log) {
    // Values ≤ 0 (a viscosity of exactly zero) belong at the bottom of a log scale.
    if (!(range.min > 0.0f) || !(range.max > range.min)) return 0.0f;
    if (std::isnan(value)) return value;
    if (value <= 0.0f) return 0.0f;
    const float lo = std::log10(range.min), hi = std::log10(range.max);
    return (std::log10(value) - lo) / (hi - lo);
  }
  const float span = range.max - range.min;
  if (!(span > 0.0f)) return 0.0f;
  return (value - range.min) / span;
}

}  // namespace overtop::render

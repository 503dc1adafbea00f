#pragma once
// Colour maps as 256-entry lookup tables loaded from assets/colormaps/*.csv (embedded at build
// time), and the mapping of a value through a fixed ValueRange (linear or log10) to a colour.
// A fixed range per run keeps frames comparable (DESIGN §3).
#include <array>
#include <cstdint>
#include <string>

#include "render/render_spec.h"
#include "solver/enum_names.h"
#include "solver/snapshot.h"

namespace overtop::render {

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

/// Colour of a particle whose value is NaN or Inf: loud on purpose, since it means a bug.
inline constexpr Rgba8 kInvalidValueColour{255, 0, 255, 255};

class ColormapLut {
 public:
  static constexpr int kSize = 256;
  /// Parse "r,g,b" lines in [0,1] ('#' starts a comment). Throws std::runtime_error naming
  /// `name` and the line on malformed input or a count other than kSize.
  static ColormapLut parse_csv(const std::string& name, const std::string& text);

  /// Colour at position t in [0, 1] (clamped); NaN gives kInvalidValueColour.
  Rgba8 at(float t) const;
  const std::array<Rgba8, kSize>& entries() const { return entries_; }

 private:
  std::array<Rgba8, kSize> entries_{};
};

/// The embedded table of `map`, parsed once (immutable afterwards, safe from any thread).
const ColormapLut& colormap_lut(Colormap map);
/// Preset spelling of each map (solver/enum_names.h's form, for the loader, the GUI and scripts).
inline constexpr std::array kColormapNames{
    solver::EnumName<Colormap>{Colormap::Viridis, "viridis"}, solver::EnumName<Colormap>{Colormap::Cividis, "cividis"},
    solver::EnumName<Colormap>{Colormap::Turbo, "turbo"}, solver::EnumName<Colormap>{Colormap::Diverging, "diverging"}};
/// Preset spelling: "viridis", "cividis", "turbo", "diverging".
inline const char* colormap_name(Colormap map) { return solver::name_of(kColormapNames, map).data(); }
/// Diverging for signed fields (density error, vorticity), viridis for the others.
Colormap default_colormap(solver::Field field);

/// Position of `value` in `range`: (v − min)/(max − min), or the same in log10 when range.log
/// (values ≤ 0 then sit at the bottom). Not clamped; NaN stays NaN.
float range_position(float value, const ValueRange& range);

}  // namespace overtop::render

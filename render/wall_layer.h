#pragma once
// Walls in a neutral grey (never a colour-map colour, so they cannot be read as a value),
// the moving paddle in a darker grey so it stands out, and the preset's wall polylines as
// thin dark lines on top, marking where the boundary is.
#include "render/colormap.h"
#include "render/frame.h"
#include "render/view_transform.h"
#include "solver/snapshot.h"

namespace overtop::render {

inline constexpr Rgba8 kWallColour{168, 168, 168, 255};
inline constexpr Rgba8 kPaddleColour{92, 92, 104, 255};
inline constexpr Rgba8 kWallLineColour{64, 64, 64, 255};

class WallLayer {
 public:
  /// Splat wall and paddle particles (drawn before the fluid). `solid`: discs wide enough to
  /// overlap (0.75 dr0), so walls read as one solid body, as the fluid style draws them.
  void draw_particles(const solver::Snapshot& snapshot, const ViewTransform& view, Frame& canvas,
                      bool solid = false) const;
  /// Draw the wall polylines (drawn after the fluid).
  void draw_outlines(const solver::Snapshot& snapshot, const ViewTransform& view, Frame& canvas) const;
};

}  // namespace overtop::render

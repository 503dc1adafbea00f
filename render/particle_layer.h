#pragma once
// Fluid particles as round discs of diameter dr0 on screen, coloured by one field.
//
// Technique, measured on llvmpipe at 1280×720 (2 cores, Mesa 22.3): GL point sprites cost
// 24 ms for 20 000 particles and 28 ms for 200 000; instanced quads 32 ms and 104 ms.
// Splatting discs on the CPU into the frame and uploading it as one texture costs 8 ms and
// 16 ms (3.4 ms of that is the upload), and it is identical on every machine, which keeps
// golden images stable. So particles are splatted (raster.h).
#include "render/colormap.h"
#include "render/frame.h"
#include "render/render_spec.h"
#include "render/view_transform.h"
#include "solver/snapshot.h"

namespace overtop::render {

class ParticleLayer {
 public:
  /// Splat the fluid particles of `snapshot` into `canvas` (clipped to view.area()).
  /// Values go through `range` and `lut`; NaN shows as kInvalidValueColour.
  void draw(const solver::Snapshot& snapshot, solver::Field field, const ColormapLut& lut,
            const ValueRange& range, const ViewTransform& view, Frame& canvas) const;
  /// Only the particles whose value is NaN or Inf, in kInvalidValueColour: the fluid style
  /// leaves them out of the water body, so they show as loud dots in a hole.
  void draw_invalid(const solver::Snapshot& snapshot, solver::Field field, const ValueRange& range,
                    const ViewTransform& view, Frame& canvas) const;
};

/// Disc radius in pixels for particle spacing dr0: touching discs, never under 0.8 px
/// (so that 200 000 particles in a small frame fill their area without moiré).
float particle_radius_px(float dr0, const ViewTransform& view);

}  // namespace overtop::render

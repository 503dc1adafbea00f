#pragma once
// Absorbing zone at the far end of a flume (DESIGN §2; as DualSPHysics's damping zone): after
// each step, fluid velocity inside the zone is relaxed towards rest, u ← u (1 − dt β s²) with
// s ∈ [0, 1] the position across the zone (0 at from_x, 1 at to_x), so that waves entering it
// die out over its length instead of reflecting from the end wall. The quadratic rise keeps the
// zone's own reflection small; a zone of 1.5 wavelengths or more absorbs most of a wave.
#include "particles.h"
#include "spec.h"

namespace overtop::solver {

/// Applies the zone to every fluid particle; dt in s.
void apply_damping_zone(Particles& p, const DampingZoneSpec& zone, Real dt);

}  // namespace overtop::solver

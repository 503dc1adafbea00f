#pragma once
// Polylines and lattices: wall particles in layers along a polyline, fluid blocks on the dr0
// lattice.
#include <functional>
#include <vector>

#include "spec.h"
#include "types.h"

namespace overtop::solver {

// Distance from p to the segment [a, b].
Real distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b);
// Distance from p to a polyline.
Real distance_to_polyline(const Vec2& p, const std::vector<Vec2>& points);
// Whether the segment [a, b] has a point inside the box [lo, hi] (edges included).
bool segment_meets_box(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi);
// Even-odd point-in-polygon test.
bool inside_polygon(const Vec2& p, const std::vector<Vec2>& polygon);

// Wall particles for one polyline: `layers` rows at (k + ½)·dr0 on the right-hand side of each
// segment (walking first → last point), run on past corners that open a wedge, duplicates
// (closer than dr0/2) removed. Sloping walls get rows parallel to the slope.
std::vector<Vec2> layer_wall(const std::vector<Vec2>& points, int layers, Real dr0);

// Whole lattice cells of size dr0 along a fluid block's side of this length: a block k·dr0 long
// holds exactly k (rounding tolerated); any remainder stays empty.
long long whole_cells(Real length, Real dr0);

// Lattice points (i + ½)·dr0 inside a fluid block for which `keep` is true.
std::vector<Vec2> fill_fluid(const FluidSpec& block, Real dr0,
                             const std::function<bool(const Vec2&)>& keep);

}  // namespace overtop::solver

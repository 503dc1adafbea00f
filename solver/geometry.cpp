#include "geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace overtop::solver {

Real distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const Real len2 = ab.squaredNorm();
  const Real t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Liang–Barsky: clip the parameter range [0, 1] against each slab of the box.
bool segment_meets_box(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi) {
  Real t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    Real enter = (lo[k] - a[k]) / d[k], leave = (hi[k] - a[k]) / d[k];
    if (enter > leave) std::swap(enter, leave);
    t0 = std::max(t0, enter);
    t1 = std::min(t1, leave);
    if (t0 > t1) return false;
  }
  return true;
}

Real distance_to_polyline(const Vec2& p, const std::vector<Vec2>& points) {
  Real d = std::numeric_limits<Real>::max();
  for (std::size_t s = 0; s + 1 < points.size(); ++s)
    d = std::min(d, distance_to_segment(p, points[s], points[s + 1]));
  return d;
}

bool inside_polygon(const Vec2& p, const std::vector<Vec2>& polygon) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a[1] > p[1]) != (b[1] > p[1]) &&
        p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0])
      inside = !inside;
  }
  return inside;
}

namespace {

Vec2 right_normal(const Vec2& a, const Vec2& b) {
  const Vec2 d = (b - a).normalized();
  return Vec2(d[1], -d[0]);
}

// Drops points closer than `min_gap` to an earlier point (hash grid, deterministic).
std::vector<Vec2> remove_duplicates(const std::vector<Vec2>& pts, Real min_gap) {
  std::unordered_map<long long, std::vector<std::size_t>> cells;
  auto key = [min_gap](long long ix, long long iy) { return ix * 73856093LL ^ iy * 19349663LL; };
  std::vector<Vec2> out;
  for (const Vec2& p : pts) {
    const long long ix = static_cast<long long>(std::floor(p[0] / min_gap));
    const long long iy = static_cast<long long>(std::floor(p[1] / min_gap));
    bool clash = false;
    for (long long dx = -1; dx <= 1 && !clash; ++dx)
      for (long long dy = -1; dy <= 1 && !clash; ++dy) {
        auto it = cells.find(key(ix + dx, iy + dy));
        if (it == cells.end()) continue;
        for (std::size_t k : it->second)
          if ((out[k] - p).norm() < min_gap) { clash = true; break; }
      }
    if (clash) continue;
    cells[key(ix, iy)].push_back(out.size());
    out.push_back(p);
  }
  return out;
}

}  // namespace

namespace {

// A left turn at corner c (walking first → last) opens a wedge on the wall side.
bool opens_wedge(const std::vector<Vec2>& points, std::size_t c) {
  if (c == 0 || c + 1 >= points.size()) return false;
  const Vec2 n1 = right_normal(points[c - 1], points[c]);
  const Vec2 n2 = right_normal(points[c], points[c + 1]);
  return n1[0] * n2[1] - n1[1] * n2[0] > 1e-12;
}

}  // namespace

std::vector<Vec2> layer_wall(const std::vector<Vec2>& points, int layers, Real dr0) {
  std::vector<Vec2> pts;
  for (std::size_t s = 0; s + 1 < points.size(); ++s) {
    const Vec2 a = points[s], b = points[s + 1];
    const Real len = (b - a).norm();
    if (len <= 0.0) continue;
    const Vec2 t = (b - a) / len;
    const Vec2 n = right_normal(a, b);
    // Spacing as close to dr0 as fits the segment, first point half a step from its start.
    const int count = std::max(1, static_cast<int>(std::lround(len / dr0)));
    const Real step = len / count;
    // Where a corner opens a wedge on the wall side, the rows run on past the corner by the
    // wall's thickness; the neighbour segment's rows do the same, and the overlap is removed
    // below. A square corner so becomes a full block of wall particles, with no hole that
    // fluid could fall into.
    const int before = opens_wedge(points, s) ? layers : 0;
    const int after = opens_wedge(points, s + 1) ? layers : 0;
    for (int k = 0; k < layers; ++k)
      for (int i = -before; i < count + after; ++i)
        pts.push_back(a + (i + 0.5) * step * t + (k + 0.5) * dr0 * n);
  }
  return remove_duplicates(pts, 0.5 * dr0);
}

long long whole_cells(Real length, Real dr0) {
  return static_cast<long long>(std::floor(length / dr0 + 1e-9));
}

std::vector<Vec2> fill_fluid(const FluidSpec& block, Real dr0,
                             const std::function<bool(const Vec2&)>& keep) {
  Vec2 lo, hi;
  if (block.box) {
    lo = block.box->min;
    hi = block.box->max;
  } else {
    lo = hi = block.polygon.front();
    for (const Vec2& p : block.polygon) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  std::vector<Vec2> pts;
  const long long nx = whole_cells(hi[0] - lo[0], dr0);
  const long long ny = whole_cells(hi[1] - lo[1], dr0);
  for (long long j = 0; j < ny; ++j)
    for (long long i = 0; i < nx; ++i) {
      const Vec2 p = lo + Vec2((static_cast<Real>(i) + 0.5) * dr0, (static_cast<Real>(j) + 0.5) * dr0);
      if (!block.box && !inside_polygon(p, block.polygon)) continue;
      if (keep(p)) pts.push_back(p);
    }
  return pts;
}

}  // namespace overtop::solver

#pragma once
// Cell-linked list: cells half a reach (a little more than the kernel support) tall and a
// quarter of it wide. Particles are sorted by cell (counting sort), so a cell's particles are one
// contiguous index range and neighbour loops walk memory in space order; a particle's candidates
// lie in 5 rows of 9 cells, 2.5 by 2.25 reaches. Square cells a reach wide (3 rows of 3, 3 by 3
// reaches) made the SIMD passes, which try every candidate, take 1.3 times as long a wave step;
// cells an eighth of a reach wide were 8 % faster again but their starts cost 62 B a particle
// on the dam break's mostly dry box (docs/performance.md).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "state_archive.h"
#include "types.h"

namespace overtop::solver {

class NeighborGrid {
 public:
  static constexpr int kListChunk = 256;  // particles per OpenMP chunk in build_lists
  // Builds cells over [lo, hi] and returns the order that sorts `positions` by cell
  // (stable, so equal inputs give equal orders whatever the thread count). The neighbour
  // queries below are valid once the caller has permuted the particles by that order.
  std::vector<Index> build(const std::vector<Vec2>& positions, const Vec2& lo, const Vec2& hi,
                           Real cell_size);

  // Cells per reach along x and along y; a particle's candidates lie in kRanges rows.
  static constexpr int kColumns = 4;
  static constexpr int kRows = 2;
  static constexpr int kRanges = 2 * kRows + 1;

  // The kRanges row ranges [begin[r], end[r]) of particles in the cells within one reach of x's
  // cell, rows of 2 kColumns + 1 cells (a superset of the support; an absent row is empty): the
  // cells of one row are contiguous in the sorted order, so one range per row.
  void candidate_ranges(const Vec2& x, Index (&begin)[kRanges], Index (&end)[kRanges]) const {
    const int cx = cell_x(x[0]);
    const int cy = cell_y(x[1]);
    for (int dy = -kRows; dy <= kRows; ++dy) {
      const int y = cy + dy;
      begin[dy + kRows] = end[dy + kRows] = 0;
      if (y < 0 || y >= ny_) continue;
      const int x0 = std::max(cx - kColumns, 0);
      const int x1 = std::min(cx + kColumns, nx_ - 1);
      begin[dy + kRows] = cell_start_[static_cast<std::size_t>(y * nx_ + x0)];
      end[dy + kRows] = cell_start_[static_cast<std::size_t>(y * nx_ + x1 + 1)];
    }
  }

  // Calls f(j) for every particle j of candidate_ranges, in a fixed order: cells row by row,
  // particles in index order.
  template <class F>
  void for_each_candidate(const Vec2& x, F&& f) const {
    Index begin[kRanges], end[kRanges];
    candidate_ranges(x, begin, end);
    for (int r = 0; r < kRanges; ++r)
      for (Index j = begin[r]; j < end[r]; ++j) f(j);
  }

  Real cell_size() const { return cell_; }  // the reach: kRows cells' height, kColumns cells' width
  // Cells stored: those between the particles' first and last, not the whole [lo, hi].
  std::size_t stored_cells() const { return static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_); }

  // Verlet-style lists: for each (sorted) particle, the particles within `radius`, in the
  // candidate order above. Built with a radius a little larger than the support, so the lists
  // stay complete while particles move, for a step or several (covers).
  void build_lists(const std::vector<Vec2>& sorted_positions, Real radius);
  // Without lists: records the positions the cells were sorted by, so that covers() tells when
  // the candidates stop being a superset (the cells are `radius` = the reach across).
  void keep(const std::vector<Vec2>& sorted_positions, Real radius);
  // True while the lists, or the candidate cells, hold every pair of `positions` closer than
  // `support`: they were built or kept for these particles and none has moved half the skin
  // (radius - support) since. A pair that close now was closer than support + skin = radius then,
  // and a candidate of i then is one of i's candidates now, since i's cell is its cell of then
  // or a neighbour of it and the rows reach one radius beyond.
  bool covers(const std::vector<Vec2>& positions, Real support) const;
  // build() drops the lists; a scheme that does not build them walks the cells instead.
  bool has_lists() const { return has_lists_; }
  template <class F>
  void for_each_listed(Index i, F&& f) const {
    const auto ui = static_cast<std::size_t>(i);
    for (std::size_t k = list_start_[ui]; k < list_start_[ui + 1]; ++k) f(list_[k]);
  }

  // The cells and the kept lists: WCSPH keeps lists over steps, and a rebuild at another step
  // would visit the same pairs in another order (another rounding), so a restart restores them.
  void save_state(StateWriter& w) const;
  void restore_state(StateReader& r);

 private:
  // The cell of coordinate v along axis d in the whole [lo, hi] lattice, clamped to it (a
  // non-finite v to its first cell), then among the stored cells.
  // By a product and a truncation, not a division and floor(): baseline x86-64 has no rounding
  // instruction, and this ran once a particle in every SIMD pass (8 % of the wave step).
  double lattice_cell(Real v, int d) const {
    const double x = (v - lo_[d]) * inv_width_[d];
    if (!(x >= 0.0)) return 0.0;  // below the lattice, or NaN
    const double c = x < 0x1p52 ? static_cast<double>(static_cast<std::int64_t>(x)) : std::floor(x);
    return std::min(c, full_[d] - 1.0);
  }
  int cell_x(Real x) const { return static_cast<int>(std::clamp(lattice_cell(x, 0) - offset_[0], 0.0, double(nx_ - 1))); }
  int cell_y(Real y) const { return static_cast<int>(std::clamp(lattice_cell(y, 1) - offset_[1], 0.0, double(ny_ - 1))); }
  int cell_of(const Vec2& x) const { return cell_y(x[1]) * nx_ + cell_x(x[0]); }
  void set_inverse_widths() {
    inv_width_[0] = 1.0 / (cell_ / kColumns);
    inv_width_[1] = 1.0 / (cell_ / kRows);
  }

  Vec2 lo_ = Vec2::Zero();
  Real cell_ = 1.0;
  double inv_width_[2] = {kColumns, kRows};  // 1 / a cell's width and height
  double full_[2] = {1.0, 1.0};    // cells of the whole lattice along x and y
  double offset_[2] = {0.0, 0.0};  // the first stored cell along x and y
  int nx_ = 1, ny_ = 1;            // cells stored: from the particles' first to their last
  std::vector<Index> cell_start_;  // size nx*ny + 1
  // size n + 1. 32 bits: at most 5e6 particles (spec_check's kMaxParticles) with a few dozen
  // neighbours each stays far below 2^32, and the offsets are 4 of the bytes every particle costs.
  std::vector<std::uint32_t> list_start_;
  std::vector<Index> list_;
  std::vector<Vec2> kept_at_;  // the positions the lists were built, or the cells kept, for
  Real kept_radius_ = 0.0;
  bool has_lists_ = false;
};

}  // namespace overtop::solver

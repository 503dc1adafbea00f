#include "neighbor_grid.h"

namespace overtop::solver {

std::vector<Index> NeighborGrid::build(const std::vector<Vec2>& positions, const Vec2& lo,
                                       const Vec2& hi, Real cell_size) {
  has_lists_ = false;
  kept_at_.clear();
  cell_ = cell_size;
  set_inverse_widths();
  lo_ = lo;
  // The lattice is the one over [lo, hi] (counted in doubles: a huge domain must not overflow an
  // int), but only the cells from the particles' first to their last are stored: a small tank in
  // a large domain costs what the tank needs. The cells and their row-major order are the same
  // as over the whole lattice, so the sort, and every result, is too.
  full_[0] = std::max(1.0, std::ceil((hi[0] - lo[0]) / (cell_ / kColumns)));
  full_[1] = std::max(1.0, std::ceil((hi[1] - lo[1]) / (cell_ / kRows)));
  offset_[0] = offset_[1] = 0.0;
  nx_ = ny_ = 1;
  const std::size_t n = positions.size();
  if (n > 0) {
    double first[2] = {full_[0], full_[1]}, last[2] = {0.0, 0.0};
    for (const Vec2& x : positions)
      for (int d = 0; d < 2; ++d) {
        const double c = lattice_cell(x[d], d);
        first[d] = std::min(first[d], c);
        last[d] = std::max(last[d], c);
      }
    constexpr double kMaxCellsPerSide = 1 << 30;  // beyond, the edge cells take the rest (still exact)
    offset_[0] = first[0];
    offset_[1] = first[1];
    nx_ = static_cast<int>(std::min(last[0] - first[0] + 1.0, kMaxCellsPerSide));
    ny_ = static_cast<int>(std::min(last[1] - first[1] + 1.0, kMaxCellsPerSide));
  }
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);

  // Counting sort with no per-particle or per-cell scratch (the cells are many and small, and the
  // grid's memory counts per particle): counts at [c + 2], prefix sums, then [c + 1] is cell c's
  // fill pointer, which ends at the start of cell c + 1, so the array ends as the cell starts.
  cell_start_.assign(cells + 2, 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[static_cast<std::size_t>(cell_of(positions[i])) + 2];
  for (std::size_t c = 2; c < cells + 2; ++c) cell_start_[c] += cell_start_[c - 1];
  std::vector<Index> order(n);
  for (std::size_t i = 0; i < n; ++i)
    order[static_cast<std::size_t>(cell_start_[static_cast<std::size_t>(cell_of(positions[i])) + 1]++)] = static_cast<Index>(i);
  cell_start_.pop_back();
  return order;
}

void NeighborGrid::build_lists(const std::vector<Vec2>& x, Real radius) {
  const Index n = static_cast<Index>(x.size());
  const Real r2 = radius * radius;
  list_start_.assign(x.size() + 1, 0);
  // Two walks over the cells: count, then fill each particle's own slice of one exactly sized
  // array. One walk into per-thread buffers joined afterwards saved a walk (a tenth of a wave
  // step when the lists were rebuilt every step) but held the lists twice over, with the buffers'
  // growth slack: 676 B per particle on dam_break_1m against 527 B now (docs/performance.md). Kept over steps, the
  // lists are rebuilt every 5 to 30 steps, so the second walk costs a few per cent of a step at
  // most. Every particle writes only its own entries: any schedule gives the same lists.
#pragma omp parallel for schedule(dynamic, kListChunk)
  for (Index i = 0; i < n; ++i) {
    const Vec2 xi = x[static_cast<std::size_t>(i)];
    std::uint32_t c = 0;
    for_each_candidate(xi, [&](Index j) { c += j != i && (x[static_cast<std::size_t>(j)] - xi).squaredNorm() < r2; });
    list_start_[static_cast<std::size_t>(i) + 1] = c;
  }
  for (std::size_t i = 0; i < x.size(); ++i) list_start_[i + 1] += list_start_[i];
  // Every entry is rewritten below: drop the old ones before growing, or the reallocation would
  // copy them and hold both arrays at once, the peak of a run's memory.
  if (list_.capacity() < list_start_.back()) {
    list_.clear();
    list_.shrink_to_fit();
  }
  list_.resize(list_start_.back());
#pragma omp parallel for schedule(dynamic, kListChunk)
  for (Index i = 0; i < n; ++i) {
    const Vec2 xi = x[static_cast<std::size_t>(i)];
    std::uint32_t k = list_start_[static_cast<std::size_t>(i)];
    for_each_candidate(xi, [&](Index j) {
      if (j != i && (x[static_cast<std::size_t>(j)] - xi).squaredNorm() < r2) list_[k++] = j;
    });
  }
  keep(x, radius);
  has_lists_ = true;
}

void NeighborGrid::keep(const std::vector<Vec2>& x, Real radius) {
  kept_at_ = x;
  kept_radius_ = radius;
}

bool NeighborGrid::covers(const std::vector<Vec2>& positions, Real support) const {
  if (kept_at_.empty() || positions.size() != kept_at_.size()) return false;
  const Real half_skin = 0.5 * (kept_radius_ - support);
  if (half_skin <= 0.0) return false;
  const Index n = static_cast<Index>(positions.size());
  Real moved2 = 0.0;  // a max: the same whatever the thread count
#pragma omp parallel for schedule(static) reduction(max : moved2)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    moved2 = std::max(moved2, (positions[ui] - kept_at_[ui]).squaredNorm());
  }
  return moved2 < half_skin * half_skin;
}

void NeighborGrid::save_state(StateWriter& w) const {
  w.put_tag("GRID");
  w.put(lo_);
  w.put(cell_);
  w.put(full_);
  w.put(offset_);
  w.put(nx_);
  w.put(ny_);
  w.put_vector(cell_start_);
  w.put_vector(list_start_);
  w.put_vector(list_);
  w.put_vector(kept_at_);
  w.put(kept_radius_);
  w.put(has_lists_);
}

void NeighborGrid::restore_state(StateReader& r) {
  r.expect_tag("GRID", "neighbour grid");
  r.get(lo_);
  r.get(cell_);
  set_inverse_widths();
  r.get(full_);
  r.get(offset_);
  r.get(nx_);
  r.get(ny_);
  r.get_vector(cell_start_);
  r.get_vector(list_start_);
  r.get_vector(list_);
  r.get_vector(kept_at_);
  r.get(kept_radius_);
  r.get(has_lists_);
  if (nx_ < 1 || ny_ < 1 || cell_start_.size() != static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) + 1 ||
      (has_lists_ && list_start_.size() != kept_at_.size() + 1) || cell_start_.front() != 0 ||
      (!kept_at_.empty() && kept_at_.size() != static_cast<std::size_t>(cell_start_.back())))
    r.fail("inconsistent cell or list sizes");
  for (Index c : cell_start_)
    if (c < 0 || c > cell_start_.back()) r.fail("a cell start out of range");
  if (has_lists_)
    for (std::uint32_t k : list_start_)
      if (k > list_.size()) r.fail("a list start out of range");
}

}  // namespace overtop::solver

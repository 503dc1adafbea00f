// The cell-linked list finds exactly the pairs a brute-force search finds.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "solver/neighbor_grid.h"
#include "solver/particle_sort.h"
#include "solver/sph_context.h"

using namespace overtop::solver;

namespace {

// `count` fluid particles scattered uniformly over a 0.5 m × 0.25 m box.
Particles random_fluid(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(0.0, 1.0);
  Particles p;
  for (int k = 0; k < count; ++k)
    p.add(Vec2(u(rng) * 0.5, u(rng) * 0.25), Vec2::Zero(), 1000.0, 0.1, ParticleKind::Fluid);
  return p;
}

}  // namespace

TEST(NeighborGrid, MatchesBruteForceAfterSort) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> u(0.0, 1.0);
  std::vector<Vec2> x(2000);
  for (auto& p : x) p = Vec2(u(rng) * 2.0, u(rng));
  const Real support = 0.06;
  NeighborGrid grid;
  const std::vector<Index> order = grid.build(x, Vec2(-0.1, -0.1), Vec2(2.1, 1.1), support);
  std::vector<Vec2> sorted(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) sorted[i] = x[static_cast<std::size_t>(order[i])];

  // Sorting is a permutation.
  std::set<Index> seen(order.begin(), order.end());
  EXPECT_EQ(seen.size(), x.size());

  for (std::size_t i = 0; i < sorted.size(); i += 7) {
    std::set<Index> found, expected;
    grid.for_each_candidate(sorted[i], [&](Index j) {
      if ((sorted[static_cast<std::size_t>(j)] - sorted[i]).norm() < support) found.insert(j);
    });
    for (std::size_t j = 0; j < sorted.size(); ++j)
      if ((sorted[j] - sorted[i]).norm() < support) expected.insert(static_cast<Index>(j));
    EXPECT_EQ(found, expected) << "particle " << i;
  }
}

TEST(NeighborGrid, OrderIsStableForEqualCells) {
  std::vector<Vec2> x{Vec2(0.01, 0.01), Vec2(0.5, 0.5), Vec2(0.02, 0.01), Vec2(0.03, 0.02)};
  NeighborGrid grid;
  const std::vector<Index> order = grid.build(x, Vec2(0, 0), Vec2(1, 1), 0.1);
  EXPECT_EQ(order, (std::vector<Index>{0, 2, 3, 1}));
}

// Each thread fills its own block's lists and the blocks are joined in thread order: the lists
// must be the same with 1, 2 and 3 threads (3 does not divide the particle count).
TEST(NeighborGrid, ListsAreTheSameWhateverTheThreadCount) {
  const Particles p = random_fluid(3001, 5);
  const GridBounds bounds = grid_bounds(p, Vec2(0, 0), Vec2(0.5, 0.25), 0.02);
  auto lists_with = [&](int threads) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    Particles q = p;
    NeighborGrid grid;
    sort_particles(q, grid, bounds, NeighbourLists::Build);
    omp_set_num_threads(before);
    std::vector<std::vector<Index>> all(q.size());
    for (std::size_t i = 0; i < q.size(); ++i)
      grid.for_each_listed(static_cast<Index>(i), [&](Index j) { all[i].push_back(j); });
    return all;
  };
  const auto one = lists_with(1);
  std::size_t entries = 0;
  for (const auto& l : one) entries += l.size();
  EXPECT_GT(entries, 20 * one.size());
  EXPECT_EQ(lists_with(2), one);
  EXPECT_EQ(lists_with(3), one);
}

// WCSPH walks the cells when a step has few neighbour loops and the lists otherwise, ISPH the lists; the sums must not depend on which, so both give
// the same neighbours in the same order, also after the particles moved within the step.
TEST(NeighborGrid, CellWalkMatchesListsAfterSmallMoves) {
  std::mt19937 rng(11);
  Particles p = random_fluid(4000, 11);  // about 40 neighbours each
  const SphContext ctx{Kernel(KernelKind::WendlandC2, 0.01), EquationOfState(1000.0, 20.0),
                       Vec2(0.0, -9.81), 0.007, 1e-6, 0.02 * 0.02};
  const GridBounds bounds = grid_bounds(p, Vec2(0, 0), Vec2(0.5, 0.25), 0.02);
  Particles walked = p;
  NeighborGrid lists, cells;
  sort_particles(p, lists, bounds, NeighbourLists::Build);
  sort_particles(walked, cells, bounds, NeighbourLists::None);
  ASSERT_TRUE(lists.has_lists());
  ASSERT_FALSE(cells.has_lists());
  // Moves of up to 4 % of the support, well inside the lists' 10 % margin.
  std::uniform_real_distribution<Real> d(-0.0008, 0.0008);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.position[i] += Vec2(d(rng), d(rng));
    walked.position[i] = p.position[i];
  }
  std::size_t pairs = 0;
  for (Index i = 0; i < static_cast<Index>(p.size()); ++i) {
    std::vector<Index> a, b, brute;
    for_each_neighbour(p, lists, ctx, i, [&](Index j, const Vec2&, Real) { a.push_back(j); });
    for_each_neighbour(walked, cells, ctx, i, [&](Index j, const Vec2&, Real) { b.push_back(j); });
    for (Index j = 0; j < static_cast<Index>(p.size()); ++j)
      if (j != i && (p.position[static_cast<std::size_t>(j)] - p.position[static_cast<std::size_t>(i)]).squaredNorm() <
                        ctx.support2)
        brute.push_back(j);
    ASSERT_EQ(a, b) << "particle " << i;
    std::sort(a.begin(), a.end());
    ASSERT_EQ(a, brute) << "particle " << i;
    pairs += a.size();
  }
  EXPECT_GT(pairs, 20 * p.size());  // the test sees real neighbourhoods
}

namespace {

// Every particle moved by `distance` in a random direction.
void move_each_randomly(Particles& p, Real distance, std::mt19937& rng) {
  std::uniform_real_distribution<Real> angle(0.0, 2.0 * 3.141592653589793);
  for (auto& x : p.position) {
    const Real a = angle(rng);
    x += distance * Vec2(std::cos(a), std::sin(a));
  }
}

// The particles within `support` of particle i, by trying every one.
std::set<Index> brute_force_neighbours(const Particles& p, std::size_t i, Real support) {
  std::set<Index> near;
  for (std::size_t j = 0; j < p.size(); ++j)
    if (j != i && (p.position[j] - p.position[i]).norm() < support) near.insert(static_cast<Index>(j));
  return near;
}

}  // namespace

// WCSPH keeps its lists over several steps while covers holds: until then every pair
// closer than the support must be in them, and a move of half the skin must end it.
TEST(NeighborGrid, ListsCoverEveryPairUntilAParticleMovesHalfTheSkin) {
  std::mt19937 rng(3);
  Particles p = random_fluid(3000, 3);
  const Real support = 0.02;
  const GridBounds bounds = grid_bounds(p, Vec2(0, 0), Vec2(0.5, 0.25), support);
  const Real half_skin = 0.5 * (bounds.cell - support);
  NeighborGrid grid;
  sort_particles(p, grid, bounds, NeighbourLists::Build);
  ASSERT_TRUE(grid.covers(p.position, support));

  // Every particle moves 0.99 of half the skin, in a random direction: pairs moving head-on
  // close by almost the whole skin, the worst case the lists must still hold.
  const std::vector<Vec2> built = p.position;
  move_each_randomly(p, 0.99 * half_skin, rng);
  ASSERT_TRUE(grid.covers(p.position, support));
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::set<Index> listed, brute;
    grid.for_each_listed(static_cast<Index>(i), [&](Index j) { listed.insert(j); });
    brute = brute_force_neighbours(p, i, support);
    ASSERT_TRUE(std::includes(listed.begin(), listed.end(), brute.begin(), brute.end())) << "particle " << i;
    pairs += brute.size();
  }
  EXPECT_GT(pairs, 20 * p.size());  // real neighbourhoods

  // One particle past half the skin, or a particle fewer, and the lists no longer cover.
  std::vector<Vec2> one_far = built;
  one_far[1234] += Vec2(1.01 * half_skin, 0.0);
  EXPECT_FALSE(grid.covers(one_far, support));
  std::vector<Vec2> fewer(built.begin(), built.end() - 1);
  EXPECT_FALSE(grid.covers(fewer, support));
  // A new build drops them.
  grid.build(built, bounds.lo, bounds.hi, bounds.cell);
  EXPECT_FALSE(grid.covers(built, support));
}

// Without lists (WCSPH) the SIMD passes try the candidates of each particle's cell of now among
// the particles as they were sorted: while covers holds, they too must hold every pair closer
// than the support.
TEST(NeighborGrid, CandidatesCoverEveryPairUntilAParticleMovesHalfTheSkin) {
  std::mt19937 rng(5);
  Particles p = random_fluid(3000, 5);
  const Real support = 0.02;
  const GridBounds bounds = grid_bounds(p, Vec2(0, 0), Vec2(0.5, 0.25), support);
  const Real half_skin = 0.5 * (bounds.cell - support);
  NeighborGrid grid;
  sort_particles(p, grid, bounds, NeighbourLists::None);
  ASSERT_FALSE(grid.has_lists());
  ASSERT_TRUE(grid.covers(p.position, support));
  move_each_randomly(p, 0.99 * half_skin, rng);
  ASSERT_TRUE(grid.covers(p.position, support));
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::set<Index> candidates, brute;
    grid.for_each_candidate(p.position[i], [&](Index j) { candidates.insert(j); });
    brute = brute_force_neighbours(p, i, support);
    ASSERT_TRUE(std::includes(candidates.begin(), candidates.end(), brute.begin(), brute.end())) << "particle " << i;
    pairs += brute.size();
  }
  EXPECT_GT(pairs, 20 * p.size());  // real neighbourhoods
  std::vector<Vec2> one_far = p.position;
  one_far[17] += Vec2(0.0, 2.0 * half_skin);
  EXPECT_FALSE(grid.covers(one_far, support));
}

// A small tank in a large domain: the grid stores the cells the particles span, not the domain's
// (a 0.5 m tank in a 1 km domain took ~12 GB), and sorts exactly as over the whole lattice.
TEST(NeighborGrid, StoresOnlyTheCellsTheParticlesSpanAndSortsAsTheWholeLattice) {
  const Particles p = random_fluid(3000, 11);
  const Real cell = 0.03;
  for (const Real half : {1.0, 1000.0, 1e40}) {
    NeighborGrid grid;
    const Vec2 lo(-half, -half), hi(half, half);
    const std::vector<Index> order = grid.build(p.position, lo, hi, cell);
    // 0.5 x 0.25 m in cells 3/kRows cm tall, 3/kColumns cm wide
    EXPECT_LE(grid.stored_cells(), static_cast<std::size_t>(18 * NeighborGrid::kColumns * 10 * NeighborGrid::kRows)) << half;
    // Row-major over the whole lattice, stable: what the grid gave before it was cropped.
    std::vector<Index> expected(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) expected[i] = static_cast<Index>(i);
    auto key = [&](Index i) {
      const Vec2& x = p.position[static_cast<std::size_t>(i)];
      return std::pair{std::floor((x[1] - lo[1]) / (cell / NeighborGrid::kRows)),
                       std::floor((x[0] - lo[0]) / (cell / NeighborGrid::kColumns))};
    };
    std::stable_sort(expected.begin(), expected.end(), [&](Index a, Index b) { return key(a) < key(b); });
    if (half < 1e6) {  // at 1e40 one cell is wider than the tank
      EXPECT_EQ(order, expected) << half;
    }
    std::vector<Vec2> sorted(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) sorted[i] = p.position[static_cast<std::size_t>(order[i])];
    grid.build(sorted, lo, hi, cell);
    std::size_t pairs = 0, brute = 0;
    for (std::size_t i = 0; i < sorted.size(); ++i) {
      grid.for_each_candidate(sorted[i], [&](Index j) {
        pairs += j != static_cast<Index>(i) && (sorted[static_cast<std::size_t>(j)] - sorted[i]).norm() < cell;
      });
      for (std::size_t j = 0; j < sorted.size(); ++j) brute += j != i && (sorted[j] - sorted[i]).norm() < cell;
    }
    EXPECT_EQ(pairs, brute) << half;
  }
}

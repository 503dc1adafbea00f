// The cell-linked list finds exactly the pairs a brute-force search finds.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "solver/neighbor_grid.h"

using namespace overtop::solver;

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

#include <algorithm>

#include <gtest/gtest.h>

#include <bdpgo/core/elimination.hpp>

#include "testing/testing.hpp"

namespace bdpgo {
namespace {

// A side × side lattice, 4-connected.
Adjacency Lattice(VertexIndex side) {
  std::vector<std::pair<VertexIndex, VertexIndex>> edges;
  for (VertexIndex r = 0; r < side; ++r) {
    for (VertexIndex c = 0; c < side; ++c) {
      if (c + 1 < side) edges.emplace_back(r * side + c, r * side + c + 1);
      if (r + 1 < side) edges.emplace_back(r * side + c, (r + 1) * side + c);
    }
  }
  return AdjacencyFromEdges(side * side, edges);
}

TEST(EliminationTest, AmdGivesAPermutation) {
  EliminationOrder order = ApproximateMinimumDegreeOrder(Lattice(9));
  std::sort(order.begin(), order.end());
  ASSERT_EQ(order.size(), 81U);
  for (VertexIndex k = 0; k < 81; ++k) EXPECT_EQ(order[k], k);
}

TEST(EliminationTest, AmdFillsAPathWithNothing) {
  std::vector<std::pair<VertexIndex, VertexIndex>> edges;
  for (VertexIndex v = 0; v + 1 < 300; ++v) edges.emplace_back(v, v + 1);
  const Adjacency path = AdjacencyFromEdges(300, edges);
  // Eliminated from its ends inwards, a path has columns of at most 2 entries.
  EXPECT_LE(FactorizationFlops(path, ApproximateMinimumDegreeOrder(path)), 4.0 * 300);
}

TEST(EliminationTest, AmdBeatsTheNaturalOrderOnALattice) {
  const Adjacency lattice = Lattice(20);
  EliminationOrder natural(400);
  for (VertexIndex v = 0; v < 400; ++v) natural[v] = v;
  EXPECT_LT(FactorizationFlops(lattice, ApproximateMinimumDegreeOrder(lattice)),
            0.8 * FactorizationFlops(lattice, natural));
}

// A star of n vertices: eliminating the hub first fills the leaves' whole clique (columns of
// n, n−1, …, 1 entries); eliminating it last fills nothing (n − 1 columns of 2, then 1).
TEST(EliminationTest, FlopsCountTheFillOfTheOrder) {
  const Adjacency star = AdjacencyFromEdges(6, {{0, 1}, {0, 2}, {0, 3}, {0, 4}, {0, 5}});
  EXPECT_DOUBLE_EQ(FactorizationFlops(star, {0, 1, 2, 3, 4, 5}), 36 + 25 + 16 + 9 + 4 + 1);
  EXPECT_DOUBLE_EQ(FactorizationFlops(star, {1, 2, 3, 4, 5, 0}), 5 * 4 + 1);
}

TEST(EliminationTest, FactorEntriesOfACycle) {
  // A 4-cycle 0-1-2-3-0 in natural order: eliminating 0 fills (3, 1); every entry is visited
  // once, rows ascending.
  const LowerRowPattern lower{.offsets = {0, 0, 1, 2, 4}, .columns = {0, 1, 0, 2}};
  std::vector<std::pair<int, int>> entries;
  ForEachFactorEntry(lower, [&](int column, int row) { entries.emplace_back(column, row); });
  const std::vector<std::pair<int, int>> expected = {{0, 1}, {1, 2}, {0, 3}, {1, 3}, {2, 3}};
  EXPECT_EQ(entries, expected);
}

TEST(EliminationTest, EmptyGraph) {
  const Adjacency empty = AdjacencyFromEdges(0, {});
  EXPECT_TRUE(ApproximateMinimumDegreeOrder(empty).empty());
  EXPECT_DOUBLE_EQ(FactorizationFlops(empty, {}), 0.0);
}

}  // namespace
}  // namespace bdpgo

// White-box test of the solver's private elimination-order choice.
#include "solver/fill_reducing_ordering.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include <bdpgo/io/generators.hpp>

#include "testing/testing.hpp"

namespace bdpgo::solver::detail {
namespace {

// The vertex graph of a Manhattan-like trajectory of `poses` poses.
Adjacency TrajectoryAdjacency(std::size_t poses, double loop_closure_probability) {
  io::ManhattanOptions options;
  options.poses = poses;
  options.loop_closure_probability = loop_closure_probability;
  return BuildAdjacency(testing::ValueOrDie(io::GenerateManhattan(options)).noisy);
}

bool IsPermutation(EliminationOrder order, std::size_t n) {
  std::sort(order.begin(), order.end());
  for (std::size_t k = 0; k < n; ++k) {
    if (order.size() != n || order[k] != k) return false;
  }
  return true;
}

TEST(FillReducingOrderingTest, BothOrdersArePermutations) {
  io::Grid3dOptions options;
  options.side = 6;
  const Adjacency adjacency =
      BuildAdjacency(testing::ValueOrDie(io::GenerateGrid3d(options)).noisy);
  EXPECT_TRUE(IsPermutation(NestedDissectionOrder(adjacency), 216));
  EXPECT_TRUE(IsPermutation(ApproximateMinimumDegreeOrder(adjacency), 216));
}

TEST(FillReducingOrderingTest, NestedDissectionIsChosenForALattice) {
  io::Grid3dOptions options;
  options.side = 12;
  const Adjacency adjacency =
      BuildAdjacency(testing::ValueOrDie(io::GenerateGrid3d(options)).noisy);
  const double nested = FactorizationFlops(adjacency, NestedDissectionOrder(adjacency));
  const double amd = FactorizationFlops(adjacency, ApproximateMinimumDegreeOrder(adjacency));
  EXPECT_LT(nested, 0.8 * amd);
  EXPECT_TRUE(ChooseEliminationOrder(adjacency).has_value());
}

TEST(FillReducingOrderingTest, AChainIsLeftToCeres) {
  const Adjacency adjacency = TrajectoryAdjacency(300, 0.0);  // odometry only: a path
  // Any order of a path without reversals factors with no fill: n columns of at most 2 entries.
  EXPECT_LE(FactorizationFlops(adjacency, ApproximateMinimumDegreeOrder(adjacency)), 4.0 * 300);
  EXPECT_FALSE(ChooseEliminationOrder(adjacency).has_value());
}

TEST(FillReducingOrderingTest, TheScoredOrderCarriesItsOwnFlops) {
  io::Grid3dOptions options;
  options.side = 12;
  const Adjacency adjacency =
      BuildAdjacency(testing::ValueOrDie(io::GenerateGrid3d(options)).noisy);
  const ScoredOrder nested = ScoreEliminationOrders(adjacency);
  EXPECT_TRUE(nested.nested_dissection_scored);
  EXPECT_TRUE(nested.nested_dissection);
  EXPECT_DOUBLE_EQ(nested.flops, FactorizationFlops(adjacency, nested.order));
}

// A long trajectory with few loop closures has a sparse AMD factor: nested dissection is not
// even computed, and the order is AMD's with its flops.
TEST(FillReducingOrderingTest, NestedDissectionIsNotComputedForASparseFactor) {
  const Adjacency adjacency = TrajectoryAdjacency(600, 0.01);
  const ScoredOrder scored = ScoreEliminationOrders(adjacency);
  EXPECT_FALSE(scored.nested_dissection_scored);
  EXPECT_FALSE(scored.nested_dissection);
  EXPECT_EQ(scored.order, ApproximateMinimumDegreeOrder(adjacency));
  EXPECT_DOUBLE_EQ(scored.flops, FactorizationFlops(adjacency, scored.order));
  EXPECT_LT(scored.flops, 300.0 * 600);
}

TEST(FillReducingOrderingTest, NestedDissectionNeedsSizeAndADenseAmdFactor) {
  EXPECT_TRUE(NestedDissectionMayWin(300, 500.0 * 300));
  EXPECT_FALSE(NestedDissectionMayWin(299, 1e9));            // too small to gain
  EXPECT_FALSE(NestedDissectionMayWin(1000, 499.0 * 1000));  // AMD's factor is sparse
}

TEST(FillReducingOrderingTest, EmptyGraph) {
  const Adjacency empty = BuildAdjacency(PoseGraph<2>());
  EXPECT_TRUE(NestedDissectionOrder(empty).empty());
  EXPECT_FALSE(ScoreEliminationOrders(empty).nested_dissection);
}

}  // namespace
}  // namespace bdpgo::solver::detail

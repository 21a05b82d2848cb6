#include <algorithm>
#include <initializer_list>

#include <gtest/gtest.h>

#include <bdpgo/core/elimination.hpp>
#include <bdpgo/partition/factor_work.hpp>

#include "testing/testing.hpp"

namespace bdpgo::partition {
namespace {

using EdgeList = std::vector<std::pair<VertexIndex, VertexIndex>>;

// The prediction's weights in 3D, PartFactorWork's default.
constexpr DgsWorkWeights kWeights = DgsWorkWeightsAt(3);

// A side³ lattice (vertices 0 .. side³ − 1, 6-connected) followed by a path of `path` vertices
// hanging off its last vertex: two parts of one size, the lattice's factor far denser.
Adjacency LatticeThenPath(VertexIndex side, VertexIndex path, EdgeList* edges) {
  const auto at = [side](VertexIndex x, VertexIndex y, VertexIndex z) {
    return (z * side + y) * side + x;
  };
  for (VertexIndex z = 0; z < side; ++z) {
    for (VertexIndex y = 0; y < side; ++y) {
      for (VertexIndex x = 0; x < side; ++x) {
        if (x + 1 < side) edges->emplace_back(at(x, y, z), at(x + 1, y, z));
        if (y + 1 < side) edges->emplace_back(at(x, y, z), at(x, y + 1, z));
        if (z + 1 < side) edges->emplace_back(at(x, y, z), at(x, y, z + 1));
      }
    }
  }
  const VertexIndex lattice = side * side * side;
  for (VertexIndex v = lattice - 1; v + 1 < lattice + path; ++v) edges->emplace_back(v, v + 1);
  return AdjacencyFromEdges(lattice + path, *edges);
}

// Labels in consecutive runs: `sizes[p]` vertices of part p, in vertex order.
std::vector<PartId> ConsecutiveParts(std::initializer_list<std::size_t> sizes) {
  std::vector<PartId> labels;
  PartId part = 0;
  for (std::size_t size : sizes) labels.insert(labels.end(), size, part++);
  return labels;
}

// Components of each part's induced graph.
std::vector<std::uint32_t> ComponentsByPart(std::size_t n,
                                            const EdgeList& edges,
                                            const std::vector<PartId>& labels,
                                            std::size_t num_parts) {
  std::vector<std::uint32_t> counts;
  for (PartId p = 0; p < num_parts; ++p) {
    EdgeList inside;
    for (auto [a, b] : edges) {
      if (labels[a] == p && labels[b] == p) inside.emplace_back(a, b);
    }
    const Components components = ConnectedComponents(AdjacencyFromEdges(n, inside));
    std::uint32_t count = 0;
    std::vector<bool> seen(components.count, false);
    for (VertexIndex v = 0; v < n; ++v) {
      if (labels[v] == p && !seen[components.label[v]]) {
        seen[components.label[v]] = true;
        ++count;
      }
    }
    counts.push_back(count);
  }
  return counts;
}

// A triangle 0-1-2 (part 0) joined by one edge to the pair 3-4 (part 1).
Adjacency TriangleThenPair() {
  return AdjacencyFromEdges(5, {{0, 1}, {1, 2}, {0, 2}, {2, 3}, {3, 4}});
}

// TriangleThenPair's parts' work under `weights`. The triangle's factor has columns of 3, 2, 1
// entries in any order; the pair's 2, 1. The triangle holds the gauge anchor (vertex 0), so it
// takes the first turn and factors twice per stage; the pair's only neighbour goes before it, so
// it factors once, at half the flops. Each part is one block.
std::vector<double> TriangleThenPairWork(const DgsWorkWeights& weights) {
  const double triangle_work = DgsVertexWork(2) + DgsVertexWork(2) + DgsVertexWork(3);
  const double pair_work = DgsVertexWork(2) + DgsVertexWork(1);
  return {9 + 4 + 1 + weights.per_vertex_work * triangle_work + weights.per_block,
          0.5 * (4 + 1) + weights.per_vertex_work * pair_work + weights.per_block};
}

TEST(FactorWorkTest, APartsWorkIsItsFactorsFlopsPlusItsVertexWorkAndItsBlock) {
  const std::vector<PartId> labels = {0, 0, 0, 1, 1};
  const std::vector<double> work = PartFactorWork(TriangleThenPair(), labels, 2);
  const std::vector<double> expected = TriangleThenPairWork(kWeights);
  ASSERT_EQ(work.size(), 2U);
  EXPECT_DOUBLE_EQ(work[0], expected[0]);
  EXPECT_DOUBLE_EQ(work[1], expected[1]);
}

TEST(FactorWorkTest, A2dGraphWeighsItsFlopsAgainstItsVertexWorkWithItsOwnWeights) {
  const Adjacency graph = TriangleThenPair();
  const std::vector<PartId> labels = {0, 0, 0, 1, 1};
  constexpr DgsWorkWeights kPlanar = DgsWorkWeightsAt(2);
  // In 2D a block flop weighs more next to a pose's and an edge's terms.
  ASSERT_LT(kPlanar.per_vertex_work, kWeights.per_vertex_work);
  const std::vector<double> work = PartFactorWork(graph, labels, 2, true, 2);
  const std::vector<double> expected = TriangleThenPairWork(kPlanar);
  ASSERT_EQ(work.size(), 2U);
  EXPECT_DOUBLE_EQ(work[0], expected[0]);
  EXPECT_DOUBLE_EQ(work[1], expected[1]);
  // The refinement predicts with the same weights.
  std::vector<PartId> refined = labels;
  const FactorBalanceResult result = BalanceFactorWork(graph, &refined, 2, {.tolerance = 0.03}, 2);
  EXPECT_EQ(result.part_work, PartFactorWork(graph, refined, 2, true, 2));
}

TEST(FactorWorkTest, EachPieceOfAPartFactorsAsItsPlaceInTheTurnsAllows) {
  // The path 0-1-2-3-4-5, part 0 holding {0, 1} and {4, 5}, part 1 {2, 3}: the turns go
  // {0, 1}, {2, 3}, {4, 5}. The piece {4, 5} borders only {2, 3}, before it, and factors once;
  // {0, 1} (the anchor's) and {2, 3} border later pieces and factor twice.
  const Adjacency graph = AdjacencyFromEdges(6, {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}});
  const std::vector<PartId> labels = {0, 0, 1, 1, 0, 0};
  const std::vector<double> work = PartFactorWork(graph, labels, 2);
  // A pair's factor: columns of 2 and 1 entries, 5 flops.
  const double end_pair = DgsVertexWork(1) + DgsVertexWork(2);
  const double middle_pair = 2 * DgsVertexWork(2);
  // Part 0's two pieces are two blocks.
  EXPECT_DOUBLE_EQ(work[0],
                   5 + 0.5 * 5 + kWeights.per_vertex_work * 2 * end_pair + 2 * kWeights.per_block);
  EXPECT_DOUBLE_EQ(work[1], 5 + kWeights.per_vertex_work * middle_pair + kWeights.per_block);
  // Where DGS factors every block's pose stage once (its translation stage), every piece counts
  // at half its flops.
  const std::vector<double> unflagged = PartFactorWork(graph, labels, 2, false);
  EXPECT_DOUBLE_EQ(
      unflagged[0],
      0.5 * (5 + 5) + kWeights.per_vertex_work * 2 * end_pair + 2 * kWeights.per_block);
  EXPECT_DOUBLE_EQ(unflagged[1],
                   0.5 * 5 + kWeights.per_vertex_work * middle_pair + kWeights.per_block);
}

TEST(FactorWorkTest, ThePartThatFactorsOnceTakesMorePoses) {
  // Two lattices of 512 poses joined at one corner pair, one part each: the same flops and
  // vertex work, but the second part's only neighbour takes its turn before it, so it factors
  // once per stage and is predicted the lighter. The refinement moves poses to it.
  EdgeList edges;
  LatticeThenPath(8, 1, &edges);  // the lattice 0 .. 511 and the edge 511-512
  EdgeList second;
  LatticeThenPath(8, 0, &second);
  for (auto [a, b] : second) edges.emplace_back(512 + a, 512 + b);
  const Adjacency graph = AdjacencyFromEdges(1024, edges);
  std::vector<PartId> labels = ConsecutiveParts({512, 512});
  const std::vector<double> work = PartFactorWork(graph, labels, 2);
  ASSERT_GT(work[0], 1.2 * work[1]);

  const FactorBalanceResult result = BalanceFactorWork(graph, &labels, 2, {.tolerance = 0.03});
  EXPECT_GT(std::count(labels.begin(), labels.end(), PartId{1}), 512);
  EXPECT_LT(result.after, result.before);
  EXPECT_EQ(result.part_work, PartFactorWork(graph, labels, 2));
}

TEST(FactorWorkTest, TheBalanceIsTheHeaviestPartOverTheMean) {
  EXPECT_DOUBLE_EQ(HeaviestOverMean({1.0, 2.0, 3.0}), 1.5);
  EXPECT_DOUBLE_EQ(HeaviestOverMean({4.0, 4.0}), 1.0);
  EXPECT_DOUBLE_EQ(HeaviestOverMean({0.0, 0.0}), 1.0);  // no work anywhere is even
}

TEST(FactorWorkTest, UnlabelledVerticesCountInNoPart) {
  const Adjacency graph = AdjacencyFromEdges(3, {{0, 1}, {1, 2}});
  const std::vector<PartId> labels = {0, kNoPart, 0};
  const std::vector<double> work = PartFactorWork(graph, labels, 1);
  // Two one-pose pieces, which border no other piece and so factor once per stage.
  EXPECT_DOUBLE_EQ(
      work[0],
      0.5 * (1 + 1) + 2 * kWeights.per_vertex_work * DgsVertexWork(1) + 2 * kWeights.per_block);
}

TEST(FactorWorkTest, BalancingMovesWorkFromTheDenseFactorToTheLightPart) {
  EdgeList edges;
  const Adjacency graph = LatticeThenPath(8, 512, &edges);
  const std::size_t n = 1024;
  const std::vector<PartId> labels = ConsecutiveParts({512, 512});
  const std::vector<double> work_before = PartFactorWork(graph, labels, 2);
  ASSERT_GT(work_before[0], 1.5 * work_before[1]);

  std::vector<PartId> balanced = labels;
  const FactorBalanceOptions options{.tolerance = 0.05};
  const FactorBalanceResult result = BalanceFactorWork(graph, &balanced, 2, options);
  const std::vector<double> work_after = PartFactorWork(graph, balanced, 2);
  const double mean = 0.5 * (work_after[0] + work_after[1]);
  EXPECT_NEAR(result.before, 2.0 * work_before[0] / (work_before[0] + work_before[1]), 1e-12);
  EXPECT_NEAR(result.after, std::max(work_after[0], work_after[1]) / mean, 1e-12);
  EXPECT_LT(result.after, 0.9 * result.before)
      << "work " << work_before[0] << ", " << work_before[1] << " -> " << work_after[0] << ", "
      << work_after[1] << " after " << result.rounds << " rounds";
  EXPECT_GT(result.moved, 0U);
  EXPECT_EQ(result.part_work, work_after);
  // Only the lattice's part gave poses away, to within the size cap, keeping both connected.
  std::size_t moved = 0;
  for (VertexIndex v = 0; v < n; ++v) {
    if (balanced[v] != labels[v]) {
      EXPECT_EQ(labels[v], 0U) << "vertex " << v;
      ++moved;
    }
  }
  EXPECT_EQ(moved, result.moved);
  EXPECT_LE(static_cast<double>(std::count(balanced.begin(), balanced.end(), PartId{1})),
            options.max_size_imbalance * 512);
  EXPECT_EQ(ComponentsByPart(n, edges, balanced, 2), (std::vector<std::uint32_t>{1, 1}));
  // The same call gives the same labels.
  std::vector<PartId> again = labels;
  BalanceFactorWork(graph, &again, 2, options);
  EXPECT_EQ(again, balanced);
}

TEST(FactorWorkTest, AFullNeighbourPassesWorkOnToMakeRoom) {
  // The lattice's part borders only the path's first part, which is at the size cap; the path's
  // second part, beyond it, has room. The first part passes poses on to the second, and then
  // takes the lattice's.
  EdgeList edges;
  const Adjacency graph = LatticeThenPath(8, 1024, &edges);
  const std::size_t n = 1536;
  std::vector<PartId> balanced = ConsecutiveParts({512, 576, 448});
  const FactorBalanceOptions options{.tolerance = 0.03, .max_size_imbalance = 1.125};
  ASSERT_EQ(576.0, options.max_size_imbalance * n / 3);  // the first path part is full

  const FactorBalanceResult result = BalanceFactorWork(graph, &balanced, 3, options);
  const auto size = [&](PartId p) { return std::count(balanced.begin(), balanced.end(), p); };
  EXPECT_LT(size(0), 512);
  EXPECT_GT(size(2), 448);
  EXPECT_LE(size(1), 576);
  EXPECT_LT(result.after, 0.9 * result.before);
  EXPECT_EQ(ComponentsByPart(n, edges, balanced, 3), (std::vector<std::uint32_t>{1, 1, 1}));
}

TEST(FactorWorkTest, APieceTheBatchWouldCutOffGoesWithIt) {
  // The lattice's part (0 .. 511) carries a tail of 50 poses hanging off its corner 511, and the
  // path's part (562 ..) hangs off the same corner: every batch the path's part can take holds
  // the corner, which cuts the tail off the lattice. The tail goes with the batch.
  EdgeList edges;
  const Adjacency lattice_then_path = LatticeThenPath(8, 50, &edges);
  const VertexIndex tail_end = lattice_then_path.num_vertices() - 1;
  const VertexIndex path_begin = tail_end + 1;
  const std::size_t n = path_begin + 512;
  edges.emplace_back(511, path_begin);
  for (VertexIndex v = path_begin; v + 1 < n; ++v) edges.emplace_back(v, v + 1);
  const Adjacency graph = AdjacencyFromEdges(n, edges);
  std::vector<PartId> labels = ConsecutiveParts({path_begin, 512});

  const FactorBalanceResult result = BalanceFactorWork(graph, &labels, 2, {.tolerance = 0.05});
  EXPECT_LT(result.after, 0.9 * result.before);
  EXPECT_EQ(labels[511], 1U);
  for (VertexIndex v = 512; v <= tail_end; ++v) EXPECT_EQ(labels[v], 1U) << "tail vertex " << v;
  EXPECT_EQ(ComponentsByPart(n, edges, labels, 2), (std::vector<std::uint32_t>{1, 1}));
}

TEST(FactorWorkTest, APartNearlyAsHeavyAsTheHeaviestDoesNotStopTheRefinement) {
  // Two lattices joined by a path, and a tail after the second: the second lattice, with one
  // pose more, is the heaviest part, the first nearly as heavy (both border a part after them in
  // the turns, so both factor twice). A move out of the second leaves the maximum at the first
  // and the mean lower; it is taken, and then the first gives poses to the path too.
  EdgeList edges;
  LatticeThenPath(8, 400, &edges);  // the lattice 0 .. 511, the path 512 .. 911
  const VertexIndex second = 912;
  std::vector<std::pair<VertexIndex, VertexIndex>> lattice;
  LatticeThenPath(8, 1, &lattice);  // 513 poses: a lattice and one pose more
  for (auto [a, b] : lattice) edges.emplace_back(second + a, second + b);
  edges.emplace_back(911, second);
  const VertexIndex tail = second + 513;
  const std::size_t n = tail + 400;
  edges.emplace_back(tail - 1, tail);
  for (VertexIndex v = tail; v + 1 < n; ++v) edges.emplace_back(v, v + 1);
  const Adjacency graph = AdjacencyFromEdges(n, edges);
  std::vector<PartId> labels = ConsecutiveParts({512, 400, 513, 400});
  const std::vector<double> work = PartFactorWork(graph, labels, 4);
  ASSERT_GT(work[2], work[0]);
  ASSERT_LT(work[2], 1.01 * work[0]);

  const FactorBalanceResult result = BalanceFactorWork(graph, &labels, 4, {.tolerance = 0.03});
  // Both lattices gave poses to their lighter neighbours.
  const auto size = [&](PartId p) { return std::count(labels.begin(), labels.end(), p); };
  EXPECT_LT(size(0), 512);
  EXPECT_LT(size(2), 513);
  EXPECT_LT(result.after, result.before);
  EXPECT_EQ(ComponentsByPart(n, edges, labels, 4), (std::vector<std::uint32_t>{1, 1, 1, 1}));
}

TEST(FactorWorkTest, PartsOfAFewPosesCanStillTakeOneMore) {
  // A path of 20 poses in 10 parts of 2: part 0 holds both ends, two one-pose blocks, whose
  // fixed costs make it the heaviest by far in 2D. 1.3 × 2 poses leaves no part room for a
  // third; the cap allows one pose above the even share, and an end joins its neighbouring part.
  EdgeList edges;
  for (VertexIndex v = 0; v + 1 < 20; ++v) edges.emplace_back(v, v + 1);
  const Adjacency graph = AdjacencyFromEdges(20, edges);
  std::vector<PartId> labels(20, 0);
  for (VertexIndex v = 1; v < 19; ++v) labels[v] = static_cast<PartId>((v + 1) / 2);
  ASSERT_EQ(ComponentsByPart(20, edges, labels, 10)[0], 2U);

  const FactorBalanceResult result =
      BalanceFactorWork(graph, &labels, 10, {.tolerance = 0.03}, /*dimension=*/2);
  EXPECT_LT(result.after, 0.9 * result.before);
  const auto size = [&](PartId p) { return std::count(labels.begin(), labels.end(), p); };
  EXPECT_EQ(size(0), 1);
  std::size_t grown = 0;
  for (PartId p = 1; p < 10; ++p) {
    EXPECT_LE(size(p), 3) << "part " << p;
    if (size(p) == 3) ++grown;
  }
  EXPECT_EQ(grown, 1U);
  EXPECT_EQ(ComponentsByPart(20, edges, labels, 10), std::vector<std::uint32_t>(10, 1));
}

TEST(FactorWorkTest, APieceWithoutNeighboursGoesToALighterPartAnywhere) {
  // A path of 9 poses in three parts, and three poses with no edge at all (robots whose paths
  // have not met another's yet), all in part 0: three one-pose blocks, whose fixed costs make it
  // the heaviest, and no part borders it. The free pieces go to lighter parts, a block each.
  EdgeList edges;
  for (VertexIndex v = 0; v + 1 < 9; ++v) edges.emplace_back(v, v + 1);
  const Adjacency graph = AdjacencyFromEdges(12, edges);
  std::vector<PartId> labels = {1, 1, 1, 2, 2, 2, 3, 3, 3, 0, 0, 0};

  const FactorBalanceResult result =
      BalanceFactorWork(graph, &labels, 4, {.tolerance = 0.03}, /*dimension=*/2);
  EXPECT_LT(result.after, 0.9 * result.before);
  EXPECT_FALSE(labels[9] == labels[10] && labels[10] == labels[11]);
  // The path's parts took the free poses as blocks of their own, and stayed in one piece each
  // besides them (the path's poses rebalance among themselves after).
  const std::vector<std::uint32_t> path_pieces = ComponentsByPart(9, edges, labels, 4);
  for (PartId p = 1; p < 4; ++p) EXPECT_EQ(path_pieces[p], 1U) << "part " << p;
  for (PartId p = 0; p < 4; ++p)
    EXPECT_LE(std::count(labels.begin(), labels.end(), p), 4) << "part " << p;
}

TEST(FactorWorkTest, ABalancedPartitionIsLeftAlone) {
  // Two equal paths joined in the middle: their work is equal already.
  EdgeList edges;
  for (VertexIndex v = 0; v + 1 < 200; ++v) edges.emplace_back(v, v + 1);
  const Adjacency graph = AdjacencyFromEdges(200, edges);
  std::vector<PartId> labels(200, 0);
  std::fill(labels.begin() + 100, labels.end(), 1);
  const std::vector<PartId> before = labels;
  const FactorBalanceResult result = BalanceFactorWork(graph, &labels, 2, {.tolerance = 0.05});
  EXPECT_EQ(labels, before);
  EXPECT_EQ(result.moved, 0U);
  EXPECT_EQ(result.rounds, 0U);
  EXPECT_LE(result.before, 1.05);
}

TEST(FactorWorkTest, TheRoundLimitStopsTheRefinement) {
  EdgeList edges;
  const Adjacency graph = LatticeThenPath(8, 512, &edges);
  std::vector<PartId> labels = ConsecutiveParts({512, 512});
  const FactorBalanceResult result =
      BalanceFactorWork(graph, &labels, 2, {.tolerance = 0.0001, .max_rounds = 1});
  EXPECT_EQ(result.rounds, 1U);
}

TEST(FactorWorkTest, OptionsOutOfRangeAreRefused) {
  EXPECT_TRUE(FactorBalanceOptions{}.Validate().ok());
  EXPECT_FALSE(FactorBalanceOptions{.tolerance = -0.1}.Validate().ok());
  EXPECT_FALSE(FactorBalanceOptions{.tolerance = 1.5}.Validate().ok());
  EXPECT_FALSE(FactorBalanceOptions{.max_size_imbalance = 0.9}.Validate().ok());
  EXPECT_FALSE(FactorBalanceOptions{.max_rounds = 0}.Validate().ok());
}

}  // namespace
}  // namespace bdpgo::partition

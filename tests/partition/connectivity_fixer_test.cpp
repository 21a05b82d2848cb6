#include <gtest/gtest.h>

#include <bdpgo/io/generators.hpp>
#include <bdpgo/partition/connectivity_fixer.hpp>

#include "testing/testing.hpp"

namespace bdpgo::partition {
namespace {

// A noisy planar chain 0 - 1 - ... - (n−1), odometry only.
PoseGraph<2> Chain(int n) {
  io::ManhattanOptions options;
  options.poses = n;
  options.loop_closure_probability = 0.0;
  return testing::ValueOrDie(io::GenerateManhattan(options)).noisy;
}

// Number of components of each part's induced subgraph, after adding `extra` edges.
std::vector<std::uint32_t> ComponentsPerPart(PoseGraph<2> graph,
                                             const std::vector<Edge<2>>& extra,
                                             const Partition& partition) {
  for (const Edge<2>& e : extra) EXPECT_TRUE(graph.AddEdge(e).ok());
  std::vector<std::uint32_t> counts;
  for (PartId p = 0; p < partition.num_parts(); ++p) {
    PoseGraph<2> part;
    std::vector<VertexIndex> index(graph.num_vertices(), kInvalidVertex);
    for (VertexIndex v = 0; v < graph.num_vertices(); ++v) {
      if (partition.part(v) == p)
        index[v] = *part.AddVertex(graph.vertex(v).id, graph.vertex(v).pose);
    }
    for (const Edge<2>& e : graph.edges()) {
      if (index[e.from] == kInvalidVertex || index[e.to] == kInvalidVertex) continue;
      Edge<2> inner = e;
      inner.from = index[e.from];
      inner.to = index[e.to];
      EXPECT_TRUE(part.AddEdge(inner).ok());
    }
    counts.push_back(ConnectedComponents(BuildAdjacency(part)).count);
  }
  return counts;
}

TEST(ConnectivityFixerTest, JoinsTheComponentsOfAPartThroughTheOtherPart) {
  const PoseGraph<2> graph = Chain(6);
  const Partition partition(2, std::vector<PartId>{0, 0, 1, 1, 0, 0});
  const std::vector<Edge<2>> added = ConnectParts(graph, partition);
  ASSERT_EQ(added.size(), 1u);
  const Edge<2>& e = added[0];
  EXPECT_EQ(e.kind, EdgeKind::kAdditional);
  EXPECT_EQ(e.from, 1u);
  EXPECT_EQ(e.to, 4u);
  // The composition of the path 1 → 2 → 3 → 4.
  const Pose<2> expected =
      graph.edge(1).measurement * graph.edge(2).measurement * graph.edge(3).measurement;
  EXPECT_TRUE(IsApprox(e.measurement, expected, 1e-12));
  // Three equal covariances add up: the information is a third.
  EXPECT_LT((e.information - graph.edge(1).information / 3.0).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(ComponentsPerPart(graph, added, partition), (std::vector<std::uint32_t>{1, 1}));
}

TEST(ConnectivityFixerTest, EdgesWalkedBackwardsAreInverted) {
  PoseGraph<2> graph = Chain(4);
  // Reverse the middle edge: 2 → 1 with the inverse measurement describes the same geometry.
  PoseGraph<2> reversed;
  for (const Vertex<2>& v : graph.vertices()) ASSERT_TRUE(reversed.AddVertex(v.id, v.pose).ok());
  for (EdgeIndex k = 0; k < graph.num_edges(); ++k) {
    Edge<2> e = graph.edge(k);
    if (k == 1) {
      std::swap(e.from, e.to);
      e.measurement = e.measurement.Inverse();
    }
    ASSERT_TRUE(reversed.AddEdge(e).ok());
  }
  const Partition partition(2, std::vector<PartId>{0, 1, 1, 0});
  const std::vector<Edge<2>> direct = ConnectParts(graph, partition);
  const std::vector<Edge<2>> inverted = ConnectParts(reversed, partition);
  ASSERT_EQ(direct.size(), 1u);
  ASSERT_EQ(inverted.size(), 1u);
  EXPECT_TRUE(IsApprox(direct[0].measurement, inverted[0].measurement, 1e-12));
}

TEST(ConnectivityFixerTest, ManyComponentsAllJoinTheFirst) {
  io::ManhattanOptions options;
  options.poses = 300;
  const PoseGraph<2> graph = testing::ValueOrDie(io::GenerateManhattan(options)).noisy;
  // Stripes of 10 consecutive vertices alternate between 3 parts: every part is in pieces.
  std::vector<PartId> labels;
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v) labels.push_back((v / 10) % 3);
  const Partition partition(3, labels);
  const std::vector<Edge<2>> added = ConnectParts(graph, partition);
  EXPECT_GT(added.size(), 0u);
  for (const Edge<2>& e : added) EXPECT_EQ(partition.part(e.from), partition.part(e.to));
  EXPECT_EQ(ComponentsPerPart(graph, added, partition), (std::vector<std::uint32_t>{1, 1, 1}));
}

TEST(ConnectivityFixerTest, ConnectedPartsNeedNothing) {
  const PoseGraph<2> graph = Chain(10);
  EXPECT_TRUE(
      ConnectParts(graph, Partition(2, std::vector<PartId>{0, 0, 0, 0, 0, 1, 1, 1, 1, 1})).empty());
  EXPECT_TRUE(ConnectParts(graph, Partition(3, std::vector<PartId>(10, kNoPart))).empty());
}

}  // namespace
}  // namespace bdpgo::partition

#include <gtest/gtest.h>

#include <bdpgo/core/pose_graph.hpp>

namespace bdpgo {
namespace {

Edge<2> MakeEdge(VertexIndex from, VertexIndex to) {
  Edge<2> e;
  e.from = from;
  e.to = to;
  return e;
}

TEST(KeyframeIdTest, PacksRobotAndSequence) {
  const KeyframeId id(3, 12345);
  EXPECT_EQ(id.robot(), 3u);
  EXPECT_EQ(id.sequence(), 12345u);
  EXPECT_EQ(id.raw(), (std::uint64_t{3} << 56) | 12345u);
  EXPECT_EQ(KeyframeId::FromRaw(id.raw()), id);
  EXPECT_EQ(KeyframeId(0, 42).raw(), 42u);  // robot 0 keeps plain g2o ids
  EXPECT_EQ(id.ToString(), "r3:12345");
  EXPECT_LT(KeyframeId(0, 99), KeyframeId(1, 0));
}

TEST(ClassifyEdgeTest, ConsecutiveKeyframesOfOneRobotAreOdometry) {
  EXPECT_EQ(ClassifyEdge(KeyframeId(1, 4), KeyframeId(1, 5)), EdgeKind::kOdometry);
  EXPECT_EQ(ClassifyEdge(KeyframeId(1, 5), KeyframeId(1, 4)), EdgeKind::kOdometry);
  EXPECT_EQ(ClassifyEdge(KeyframeId(1, 4), KeyframeId(1, 6)), EdgeKind::kLoopClosure);
  EXPECT_EQ(ClassifyEdge(KeyframeId(1, 4), KeyframeId(2, 5)), EdgeKind::kLoopClosure);
}

TEST(EdgeKindTest, NamesRoundTrip) {
  for (EdgeKind kind : {EdgeKind::kOdometry, EdgeKind::kLoopClosure, EdgeKind::kAdditional}) {
    EdgeKind parsed;
    ASSERT_TRUE(FromString(ToString(kind), &parsed));
    EXPECT_EQ(parsed, kind);
  }
  EdgeKind unused;
  EXPECT_FALSE(FromString("teleport", &unused));
}

TEST(PoseGraphTest, AddsVerticesWithDenseIndices) {
  PoseGraph<2> graph;
  EXPECT_EQ(*graph.AddVertex(KeyframeId(0, 10), Pose<2>()), 0u);
  EXPECT_EQ(*graph.AddVertex(KeyframeId(1, 10), Pose<2>()), 1u);
  EXPECT_EQ(graph.FindVertex(KeyframeId(1, 10)), std::optional<VertexIndex>(1));
  EXPECT_FALSE(graph.FindVertex(KeyframeId(2, 10)).has_value());
}

TEST(PoseGraphTest, RejectsDuplicateVertexAndKeepsTheGraph) {
  PoseGraph<2> graph;
  ASSERT_TRUE(graph.AddVertex(KeyframeId(0, 1), Pose<2>()).ok());
  const Result<VertexIndex> again = graph.AddVertex(KeyframeId(0, 1), Pose<2>());
  ASSERT_FALSE(again.ok());
  EXPECT_NE(again.status().message().find("duplicate vertex id 1"), std::string::npos);
  EXPECT_EQ(graph.num_vertices(), 1u);
}

TEST(PoseGraphTest, RejectsInvalidEdgesAndKeepsTheGraph) {
  PoseGraph<2> graph;
  ASSERT_TRUE(graph.AddVertex(KeyframeId(0, 0), Pose<2>()).ok());
  ASSERT_TRUE(graph.AddVertex(KeyframeId(0, 1), Pose<2>()).ok());
  EXPECT_FALSE(graph.AddEdge(MakeEdge(0, 7)).ok());
  EXPECT_FALSE(graph.AddEdge(MakeEdge(1, 1)).ok());
  Edge<2> non_finite = MakeEdge(0, 1);
  non_finite.information(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(graph.AddEdge(non_finite).ok());
  EXPECT_EQ(graph.num_edges(), 0u);
  EXPECT_TRUE(graph.AddEdge(MakeEdge(0, 1)).ok());
  EXPECT_EQ(graph.num_edges(), 1u);
}

TEST(PoseGraphTest, RejectsNonFiniteVertexPose) {
  PoseGraph<3> graph;
  Pose<3> bad;
  bad.mutable_translation().x() = std::nan("");
  EXPECT_FALSE(graph.AddVertex(KeyframeId(0, 0), bad).ok());
  EXPECT_EQ(graph.num_vertices(), 0u);
}

TEST(ConnectedComponentsTest, LabelsComponentsInOrderOfFirstVertex) {
  PoseGraph<2> graph;
  for (SequenceId k = 0; k < 6; ++k) ASSERT_TRUE(graph.AddVertex(KeyframeId(0, k), Pose<2>()).ok());
  ASSERT_TRUE(graph.AddEdge(MakeEdge(0, 2)).ok());
  ASSERT_TRUE(graph.AddEdge(MakeEdge(2, 4)).ok());
  ASSERT_TRUE(graph.AddEdge(MakeEdge(3, 1)).ok());
  ASSERT_TRUE(graph.AddEdge(MakeEdge(3, 1)).ok());  // parallel edges collapse in the adjacency
  const Adjacency adjacency = BuildAdjacency(graph);
  EXPECT_EQ(adjacency.offsets[4] - adjacency.offsets[3], 1u);
  const Components c = ConnectedComponents(adjacency);
  EXPECT_EQ(c.count, 3u);
  EXPECT_EQ(c.label, (std::vector<std::uint32_t>{0, 1, 0, 1, 0, 2}));
}

TEST(AdjacencyTest, ListsEachNeighbourOnceAscendingWhateverTheEdgesDirection) {
  const Adjacency adjacency = AdjacencyFromEdges(4, {{2, 0}, {0, 1}, {1, 0}, {3, 0}, {0, 2}});
  EXPECT_EQ(adjacency.offsets, (std::vector<std::uint32_t>{0, 3, 4, 5, 6}));
  EXPECT_EQ(adjacency.targets, (std::vector<VertexIndex>{1, 2, 3, 0, 0, 0}));
  EXPECT_EQ(AdjacencyFromEdges(2, {}).offsets, (std::vector<std::uint32_t>{0, 0, 0}));
}

TEST(ConnectedComponentsTest, EmptyGraphHasNoComponents) {
  EXPECT_EQ(ConnectedComponents(BuildAdjacency(PoseGraph<3>())).count, 0u);
}

}  // namespace
}  // namespace bdpgo

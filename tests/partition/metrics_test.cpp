#include <gtest/gtest.h>

#include <bdpgo/partition/metrics.hpp>

namespace bdpgo::partition {
namespace {

// Five vertices; edges 0-1 (twice), 1-2, 2-3, 3-4, 0-2, 1-4.
Adjacency HandGraph() {
  PoseGraph<2> graph;
  for (SequenceId k = 0; k < 5; ++k) EXPECT_TRUE(graph.AddVertex(KeyframeId(0, k), Pose<2>()).ok());
  for (auto [a, b] : {std::pair{0, 1}, {0, 1}, {1, 2}, {2, 3}, {3, 4}, {0, 2}, {1, 4}}) {
    Edge<2> e;
    e.from = a;
    e.to = b;
    EXPECT_TRUE(graph.AddEdge(e).ok());
  }
  return BuildAdjacency(graph);
}

TEST(PartitionTest, TracksSizesAndMigrations) {
  Partition p(3, 4);
  EXPECT_EQ(p.part(0), kNoPart);
  p.Assign(0, 1);
  p.Assign(1, 1);
  p.Assign(2, 2);
  EXPECT_EQ(p.size(1), 2u);
  EXPECT_EQ(p.size(0), 0u);
  const Partition before = p;
  p.Assign(1, 0);
  p.AddVertex();
  p.Assign(4, 2);
  EXPECT_EQ(p.size(1), 1u);
  EXPECT_EQ(p.size(2), 2u);
  EXPECT_EQ(p.CountMigrations(before), 1u);  // vertex 1; new and unassigned vertices do not count
  const Partition from_labels(3, std::vector<PartId>{2, 2, kNoPart, 0});
  EXPECT_EQ(from_labels.size(2), 2u);
  EXPECT_EQ(from_labels.size(0), 1u);
}

TEST(MetricsTest, HandComputedValues) {
  // Parts: {0, 1} → 0, {2, 3} → 1, {4} → 2, part 3 empty.
  const Partition p(4, std::vector<PartId>{0, 0, 1, 1, 2});
  const PartitionMetrics m = ComputeMetrics(HandGraph(), p);
  EXPECT_EQ(m.vertices, 5u);
  EXPECT_EQ(m.parts_in_use, 3u);
  EXPECT_EQ(m.largest_part, 2u);
  EXPECT_EQ(m.smallest_part, 1u);
  EXPECT_DOUBLE_EQ(m.imbalance, 2.0);
  // Work 7 + 2·degree: degrees 2, 3, 3, 2, 2 (distinct neighbours), parts 11 + 13, 13 + 11 and
  // 11.
  EXPECT_DOUBLE_EQ(m.work_imbalance, 24.0 / 11.0);
  // Cut pairs: 1-2, 3-4, 0-2, 1-4 (0-1 is inside part 0, twice, and counts not at all).
  EXPECT_EQ(m.cut_pairs, 4u);
  EXPECT_DOUBLE_EQ(m.cut, 0.8);
  // |D(v)|: v0 {1}, v1 {1, 2}, v2 {0}, v3 {2}, v4 {1, 0}: 1 + 2 + 1 + 1 + 2.
  EXPECT_EQ(m.communication_volume, 7u);
  EXPECT_DOUBLE_EQ(m.volume, 1.4);
  EXPECT_EQ(m.CommunicationBytes(), 7u * 32u);
}

TEST(MetricsTest, OnePartHasNoCutAndUnitImbalance) {
  const PartitionMetrics m = ComputeMetrics(HandGraph(), Partition(2, std::vector<PartId>(5, 1)));
  EXPECT_EQ(m.cut_pairs, 0u);
  EXPECT_EQ(m.communication_volume, 0u);
  EXPECT_DOUBLE_EQ(m.imbalance, 1.0);
}

TEST(MetricsTest, UnassignedVerticesCountInTheTotalOnly) {
  const PartitionMetrics m = ComputeMetrics(
      HandGraph(), Partition(2, std::vector<PartId>{0, 1, kNoPart, kNoPart, kNoPart}));
  EXPECT_EQ(m.cut_pairs, 1u);  // 0-1
  EXPECT_DOUBLE_EQ(m.cut, 0.2);
  EXPECT_EQ(m.communication_volume, 2u);
}

TEST(MetricsTest, EmptyGraph) {
  const PartitionMetrics m = ComputeMetrics(BuildAdjacency(PoseGraph<2>()), Partition(3, 0));
  EXPECT_EQ(m.parts_in_use, 0u);
  EXPECT_DOUBLE_EQ(m.imbalance, 0.0);
  EXPECT_DOUBLE_EQ(m.work_imbalance, 0.0);
  EXPECT_DOUBLE_EQ(m.cut, 0.0);
}

}  // namespace
}  // namespace bdpgo::partition

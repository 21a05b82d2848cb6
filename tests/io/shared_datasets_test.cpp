// Every dataset of ../shared/datasets loads with the counts of its README. Skipped without it.
#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include <bdpgo/io/dataset.hpp>

#include "testing/testing.hpp"

namespace bdpgo::io {
namespace {

struct DatasetCounts {
  const char* name;
  int dimension;
  std::size_t vertices;
  std::size_t edges;
  std::size_t robots;
};

std::size_t CountRobots(const AnyPoseGraph& graph) {
  return std::visit(
      [](const auto& g) {
        std::set<RobotId> robots;
        for (const auto& v : g.vertices()) robots.insert(v.id.robot());
        return robots.size();
      },
      graph);
}

class SharedDatasetTest : public ::testing::TestWithParam<DatasetCounts> {};

TEST_P(SharedDatasetTest, LoadsWithTheReadmeCounts) {
  BDPGO_SKIP_WITHOUT_SHARED_DATASETS(dir);
  const DatasetCounts& expected = GetParam();
  ReadReport report;
  const Result<AnyPoseGraph> graph = LoadDataset(dir / expected.name, {}, &report);
  ASSERT_TRUE(graph.ok()) << graph.status().ToString();
  EXPECT_EQ(Dimension(*graph), expected.dimension);
  std::visit(
      [&](const auto& g) {
        EXPECT_EQ(g.num_vertices(), expected.vertices);
        EXPECT_EQ(g.num_edges(), expected.edges);
        EXPECT_EQ(ConnectedComponents(BuildAdjacency(g)).count, 1u);
      },
      *graph);
  EXPECT_EQ(CountRobots(*graph), expected.robots);
  EXPECT_EQ(report.unknown_tag_lines, 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Readme,
    SharedDatasetTest,
    ::testing::Values(DatasetCounts{"torus3D.g2o", 3, 5000, 9048, 1},
                      DatasetCounts{"sphere_bignoise_vertex3.g2o", 3, 2200, 8647, 1},
                      DatasetCounts{"cubicle.g2o", 3, 5750, 16869, 1},
                      DatasetCounts{"input_INTEL_g2o.g2o", 2, 1228, 1483, 1},
                      DatasetCounts{"input_M3500_g2o.g2o", 2, 3500, 5453, 1},
                      DatasetCounts{"manhattan_edges_only.g2o", 2, 3500, 5453, 1},
                      DatasetCounts{"smallGrid3D.g2o", 3, 125, 297, 1},
                      DatasetCounts{"tinyGrid3D.g2o", 3, 9, 11, 1},
                      DatasetCounts{"distributed-mapper/example_2robots", 3, 16, 28, 2},
                      DatasetCounts{"distributed-mapper/example_4robots", 3, 64, 144, 4}),
    [](const ::testing::TestParamInfo<DatasetCounts>& param_info) {
      std::string name = param_info.param.name;
      for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return name;
    });

TEST(SharedDatasetTest, CubicleHas5021RepairedInformationMatrices) {
  BDPGO_SKIP_WITHOUT_SHARED_DATASETS(dir);
  ReadReport report;
  ASSERT_TRUE(LoadDataset(dir / "cubicle.g2o", {}, &report).ok());
  EXPECT_EQ(report.repaired_information, 5021u);
  EXPECT_FALSE(LoadDataset(dir / "cubicle.g2o", ReadOptions{.strict = true}).ok());
}

TEST(SharedDatasetTest, EdgeOnlyManhattanGetsInitialValuesFromASpanningTree) {
  BDPGO_SKIP_WITHOUT_SHARED_DATASETS(dir);
  ReadReport report;
  const Result<AnyPoseGraph> edges_only =
      LoadDataset(dir / "manhattan_edges_only.g2o", {}, &report);
  const Result<AnyPoseGraph> full = LoadDataset(dir / "input_M3500_g2o.g2o");
  ASSERT_TRUE(edges_only.ok() && full.ok());
  EXPECT_TRUE(report.composed_initial_values);
  const auto& g = std::get<PoseGraph<2>>(*edges_only);
  // The root is the lowest id at the identity, and its first edge places vertex 1 exactly as the
  // full file (whose values are composed odometry) does.
  EXPECT_TRUE(IsApprox(g.vertex(0).pose, Pose<2>::Identity(), 0.0));
  EXPECT_TRUE(IsApprox(g.vertex(1).pose, std::get<PoseGraph<2>>(*full).vertex(1).pose, 1e-6));
  // Every other vertex is its tree parent composed with the tree edge.
  std::vector<bool> explained(g.num_vertices(), false);
  explained[0] = true;
  for (const Edge<2>& e : g.edges()) {
    const Pose<2>& from = g.vertex(e.from).pose;
    const Pose<2>& to = g.vertex(e.to).pose;
    if (IsApprox(from * e.measurement, to, 1e-9)) explained[e.to] = explained[e.from] = true;
  }
  EXPECT_EQ(std::count(explained.begin(), explained.end(), false), 0);
}

}  // namespace
}  // namespace bdpgo::io

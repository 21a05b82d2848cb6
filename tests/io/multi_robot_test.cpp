#include <gtest/gtest.h>

#include <bdpgo/io/dataset.hpp>
#include <bdpgo/io/multi_robot.hpp>

#include "testing/testing.hpp"

namespace bdpgo::io {
namespace {

using testing::TestDataPath;

TEST(GtsamSymbolTest, RobotLetterRoundTrips) {
  const KeyframeId id(2, 17);
  EXPECT_EQ(GtsamSymbolKey(id), (std::uint64_t{'c'} << 56) | 17u);
  EXPECT_EQ(*KeyframeFromGtsamSymbol(GtsamSymbolKey(id)), id);
  EXPECT_FALSE(KeyframeFromGtsamSymbol(12).ok());
}

TEST(MultiRobotTest, MergesRobotsAndKeepsOneCopyOfEachSeparator) {
  ReadReport report;
  const Result<AnyPoseGraph> graph =
      ReadMultiRobotFolder(TestDataPath("multi_robot/two_robots"), {}, &report);
  ASSERT_TRUE(graph.ok()) << graph.status().ToString();
  const auto& g = std::get<PoseGraph<3>>(*graph);
  EXPECT_EQ(g.num_vertices(), 4u);
  EXPECT_EQ(g.num_edges(), 3u);
  EXPECT_EQ(report.duplicate_separators, 1u);
  EXPECT_TRUE(g.FindVertex(KeyframeId(0, 1)).has_value());
  EXPECT_TRUE(g.FindVertex(KeyframeId(1, 1)).has_value());
  const Edge<3>& separator = g.edge(1);
  EXPECT_EQ(g.vertex(separator.from).id, KeyframeId(0, 1));
  EXPECT_EQ(g.vertex(separator.to).id, KeyframeId(1, 0));
  EXPECT_EQ(separator.kind, EdgeKind::kLoopClosure);
}

TEST(MultiRobotTest, LoadDatasetRecognizesFolders) {
  const Result<AnyPoseGraph> graph = LoadDataset(TestDataPath("multi_robot/two_robots"));
  ASSERT_TRUE(graph.ok()) << graph.status().ToString();
  EXPECT_TRUE(IsMultiRobotFolder(TestDataPath("multi_robot/two_robots")));
  EXPECT_FALSE(IsMultiRobotFolder(TestDataPath("small_2d.g2o")));
}

TEST(MultiRobotTest, AGapInTheRobotNumbersIsAnError) {
  const Result<AnyPoseGraph> graph =
      ReadMultiRobotFolder(TestDataPath("multi_robot/missing_robot"));
  ASSERT_FALSE(graph.ok());
  EXPECT_NE(graph.status().message().find("1.g2o is missing"), std::string::npos)
      << graph.status().message();
}

TEST(MultiRobotTest, AVertexInAnotherRobotsFileIsAnError) {
  const Result<AnyPoseGraph> graph = ReadMultiRobotFolder(TestDataPath("multi_robot/wrong_owner"));
  ASSERT_FALSE(graph.ok());
  EXPECT_NE(graph.status().message().find(
                "1.g2o:2: vertex 6989586621679009797 belongs to robot 0 but is in robot 1's file"),
            std::string::npos)
      << graph.status().message();
}

TEST(MultiRobotTest, KeysWithoutARobotLetterAreAnError) {
  const Result<AnyPoseGraph> graph = ReadMultiRobotFolder(TestDataPath("multi_robot/not_a_symbol"));
  ASSERT_FALSE(graph.ok());
  EXPECT_NE(graph.status().message().find("0.g2o:1: key 12 is not a GTSAM symbol"),
            std::string::npos)
      << graph.status().message();
}

TEST(MultiRobotTest, AFolderWithoutRobotZeroIsNotFound) {
  const Result<AnyPoseGraph> graph = ReadMultiRobotFolder(TestDataPath("bad"));
  ASSERT_FALSE(graph.ok());
  EXPECT_EQ(graph.status().code(), StatusCode::kNotFound);
}

}  // namespace
}  // namespace bdpgo::io

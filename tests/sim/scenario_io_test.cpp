#include <fstream>

#include <gtest/gtest.h>

#include <bdpgo/io/dataset.hpp>
#include <bdpgo/io/generators.hpp>
#include <bdpgo/sim/scenario_io.hpp>

#include "testing/testing.hpp"

namespace bdpgo::sim {
namespace {

using testing::ValueOrDie;

class ScenarioFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ =
        std::filesystem::temp_directory_path() /
        ("bdpgo_scenario_" +
         std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".scen");
    io::TorusOptions options;
    options.rings = 10;
    options.poses_per_ring = 20;
    scenario_ =
        ValueOrDie(MakeScenario(ValueOrDie(io::GenerateTorus(options)).noisy, ScenarioOptions{}));
  }
  void TearDown() override { std::filesystem::remove(path_); }

  // The file with line `line` (1-based) replaced.
  void Corrupt(std::size_t line, const std::string& text) {
    std::ifstream in(path_);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    lines[line - 1] = text;
    std::ofstream out(path_);
    for (const std::string& l : lines) out << l << '\n';
  }

  std::filesystem::path path_;
  Scenario<3> scenario_;
};

TEST_F(ScenarioFileTest, RoundTripKeepsTheStreamAndTheGraph) {
  ASSERT_TRUE(WriteScenarioFile(scenario_, path_).ok());
  EXPECT_TRUE(IsScenarioFile(path_));
  const AnyScenario read = ValueOrDie(ReadScenarioFile(path_));
  const auto& s = std::get<Scenario<3>>(read);
  ASSERT_EQ(s.stream.size(), scenario_.stream.size());
  for (std::size_t i = 0; i < s.stream.size(); ++i) {
    EXPECT_EQ(s.stream[i].time, scenario_.stream[i].time);
    EXPECT_EQ(s.graph.vertex(s.stream[i].vertex).id,
              scenario_.graph.vertex(scenario_.stream[i].vertex).id);
    EXPECT_EQ(s.stream[i].edges.size(), scenario_.stream[i].edges.size());
  }
  EXPECT_EQ(s.path_lengths, scenario_.path_lengths);
  EXPECT_EQ(s.source_vertex, scenario_.source_vertex);
  EXPECT_EQ(s.added_odometry_edges, scenario_.added_odometry_edges);
  EXPECT_EQ(s.graph.num_edges(), scenario_.graph.num_edges());
  EXPECT_EQ(s.options.seed, scenario_.options.seed);
  EXPECT_EQ(s.options.paths, PathCover::kDepthFirst);
}

TEST_F(ScenarioFileTest, KeepsTheCoverThePathsWereMadeBy) {
  io::TorusOptions options;
  options.rings = 10;
  options.poses_per_ring = 20;
  ScenarioOptions walk;
  walk.paths = PathCover::kWalk;
  scenario_ = ValueOrDie(MakeScenario(ValueOrDie(io::GenerateTorus(options)).noisy, walk));
  ASSERT_TRUE(WriteScenarioFile(scenario_, path_).ok());
  EXPECT_EQ(std::get<Scenario<3>>(ValueOrDie(ReadScenarioFile(path_))).options.paths,
            PathCover::kWalk);
  // Files from before the walk say nothing of their cover: theirs was the depth-first one.
  Corrupt(2, "SCENARIO_INFO robots 10 seed 1 rate 1 length_ratio 40 min_path_length 3");
  EXPECT_EQ(std::get<Scenario<3>>(ValueOrDie(ReadScenarioFile(path_))).options.paths,
            PathCover::kDepthFirst);
}

TEST_F(ScenarioFileTest, ReadsAsADatasetWithoutWarnings) {
  ASSERT_TRUE(WriteScenarioFile(scenario_, path_).ok());
  io::ReadReport report;
  const AnyPoseGraph graph = ValueOrDie(io::LoadDataset(path_, {}, &report));
  EXPECT_TRUE(report.warnings.empty());
  EXPECT_EQ(std::get<PoseGraph<3>>(graph).num_vertices(), scenario_.graph.num_vertices());
}

TEST_F(ScenarioFileTest, BadStreamsNameFileAndLine) {
  ASSERT_TRUE(WriteScenarioFile(scenario_, path_).ok());
  Corrupt(3, "SCENARIO_KEYFRAME 0.5 999999 0");  // line 3 is the first keyframe
  auto unknown = ReadScenarioFile(path_);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.status().message().find(path_.string() + ":3: keyframe 999999 is not a vertex"),
            std::string::npos)
      << unknown.status().message();

  ASSERT_TRUE(WriteScenarioFile(scenario_, path_).ok());
  Corrupt(4, "SCENARIO_KEYFRAME -1 0");
  auto malformed = ReadScenarioFile(path_);
  ASSERT_FALSE(malformed.ok());
  EXPECT_NE(malformed.status().message().find(":4: SCENARIO_KEYFRAME needs"), std::string::npos);

  ASSERT_TRUE(WriteScenarioFile(scenario_, path_).ok());
  Corrupt(2, "SCENARIO_INFO robots ten");
  EXPECT_NE(ReadScenarioFile(path_).status().message().find(":2: SCENARIO_INFO robots = 'ten'"),
            std::string::npos);

  ASSERT_TRUE(WriteScenarioFile(scenario_, path_).ok());
  Corrupt(2, "SCENARIO_INFO robots 3 odometry magic");
  EXPECT_NE(ReadScenarioFile(path_).status().message().find(
                ":2: SCENARIO_INFO odometry = 'magic' is not chordal or initial"),
            std::string::npos);

  ASSERT_TRUE(WriteScenarioFile(scenario_, path_).ok());
  Corrupt(2, "SCENARIO_INFO robots 3 paths tsp");
  EXPECT_NE(ReadScenarioFile(path_).status().message().find(
                ":2: SCENARIO_INFO paths = 'tsp' is not walk or depth-first"),
            std::string::npos);

  ASSERT_TRUE(WriteScenarioFile(scenario_, path_).ok());
  Corrupt(1, "# something else");
  EXPECT_FALSE(ReadScenarioFile(path_).ok());
}

TEST_F(ScenarioFileTest, AMissingKeyframeIsAnError) {
  ASSERT_TRUE(WriteScenarioFile(scenario_, path_).ok());
  Corrupt(5, "# a keyframe record removed");
  const auto read = ReadScenarioFile(path_);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.status().message().find("vertices but"), std::string::npos)
      << read.status().message();
}

}  // namespace
}  // namespace bdpgo::sim

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include <bdpgo/io/generators.hpp>
#include <bdpgo/sim/scenario.hpp>
#include <bdpgo/solver/chordal_initialization.hpp>

#include "testing/testing.hpp"

namespace bdpgo::sim {
namespace {

using testing::ValueOrDie;

io::GeneratedDataset<2> City() {
  io::ManhattanOptions options;
  options.poses = 1500;
  return ValueOrDie(io::GenerateManhattan(options));
}

class EveryPathCoverTest : public ::testing::TestWithParam<PathCover> {};

TEST_P(EveryPathCoverTest, PathsCoverEveryVertexExactlyOnce) {
  const PoseGraph<2> dataset = City().noisy;
  ScenarioOptions options;
  options.paths = GetParam();
  const Scenario<2> s = ValueOrDie(MakeScenario(dataset, options));
  ASSERT_EQ(s.graph.num_vertices(), dataset.num_vertices());
  std::vector<VertexIndex> sources = s.source_vertex;
  std::sort(sources.begin(), sources.end());
  for (VertexIndex v = 0; v < sources.size(); ++v) ASSERT_EQ(sources[v], v);
  // Each robot's keyframes are numbered 0..L−1 and carry the pose of their source vertex.
  std::vector<std::size_t> per_robot(10, 0);
  for (VertexIndex v = 0; v < s.graph.num_vertices(); ++v) {
    const KeyframeId id = s.graph.vertex(v).id;
    EXPECT_EQ(id.sequence(), per_robot[id.robot()]++);
    EXPECT_TRUE(IsApprox(s.graph.vertex(v).pose, dataset.vertex(s.source_vertex[v]).pose, 0.0));
  }
  EXPECT_EQ(per_robot, s.path_lengths);
}

// Three chains of 20 poses, numbered along each, and a pose with no edge at all.
PoseGraph<2> ThreeChainsAndALonePose() {
  PoseGraph<2> graph;
  for (SequenceId k = 0; k < 61; ++k)
    EXPECT_TRUE(graph.AddVertex(KeyframeId(0, k), Pose<2>()).ok());
  for (VertexIndex v = 0; v + 1 < 60; ++v) {
    if ((v + 1) % 20 == 0) continue;
    Edge<2> e;
    e.from = v;
    e.to = v + 1;
    e.kind = EdgeKind::kOdometry;
    EXPECT_TRUE(graph.AddEdge(e).ok());
  }
  return graph;
}

TEST_P(EveryPathCoverTest, WalksEveryComponentAndJumpsOnlyBetweenThem) {
  ScenarioOptions options;
  options.paths = GetParam();
  options.robots = 4;
  const Scenario<2> s = ValueOrDie(MakeScenario(ThreeChainsAndALonePose(), options));
  std::vector<VertexIndex> sources = s.source_vertex;
  std::sort(sources.begin(), sources.end());
  ASSERT_EQ(sources.size(), 61u);
  for (VertexIndex v = 0; v < sources.size(); ++v) ASSERT_EQ(sources[v], v);
  // Each chain is walked from its end, so the only steps without an edge are the three from one
  // component to the next (fewer where a robot's path ends there).
  EXPECT_LE(s.added_odometry_edges, 3u);
}

INSTANTIATE_TEST_SUITE_P(Covers,
                         EveryPathCoverTest,
                         ::testing::Values(PathCover::kWalk, PathCover::kDepthFirst),
                         [](const ::testing::TestParamInfo<PathCover>& param_info) {
                           std::string name = ToString(param_info.param);
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// The paper's LKH-3 paths step between vertices without an edge only where they must; the walk
// comes close, where the depth-first cover jumps at every backtrack. The cover changes the
// order only: the same seed draws the same path lengths.
TEST(ScenarioTest, TheWalkJumpsFarLessOftenThanTheDepthFirstCover) {
  io::TorusOptions torus;
  torus.rings = 20;
  torus.poses_per_ring = 30;
  const PoseGraph<3> ring = ValueOrDie(io::GenerateTorus(torus)).noisy;
  const PoseGraph<2> city = City().noisy;
  for (std::uint64_t seed : {1, 2}) {
    ScenarioOptions options;
    options.seed = seed;
    options.paths = PathCover::kDepthFirst;
    const Scenario<2> city_depth_first = ValueOrDie(MakeScenario(city, options));
    const Scenario<3> ring_depth_first = ValueOrDie(MakeScenario(ring, options));
    options.paths = PathCover::kWalk;
    const Scenario<2> city_walk = ValueOrDie(MakeScenario(city, options));
    const Scenario<3> ring_walk = ValueOrDie(MakeScenario(ring, options));
    EXPECT_LT(3 * city_walk.added_odometry_edges, city_depth_first.added_odometry_edges)
        << "seed " << seed;
    EXPECT_LT(3 * ring_walk.added_odometry_edges, ring_depth_first.added_odometry_edges)
        << "seed " << seed;
    EXPECT_EQ(city_walk.path_lengths, city_depth_first.path_lengths);
    EXPECT_NE(city_walk.source_vertex, city_depth_first.source_vertex);
  }
}

TEST(ScenarioTest, PathLengthsAreUnevenAsInThePaper) {
  const Scenario<2> s = ValueOrDie(MakeScenario(City().noisy, ScenarioOptions{}));
  const auto [shortest, longest] =
      std::minmax_element(s.path_lengths.begin(), s.path_lengths.end());
  EXPECT_GE(*shortest, 3u);
  const double ratio = static_cast<double>(*longest) / static_cast<double>(*shortest);
  EXPECT_GT(ratio, 6.0);
  EXPECT_LT(ratio, 83.0);
}

TEST(ScenarioTest, EveryPathStepHasAnEdgeAndAddedOnesAreOdometry) {
  const io::GeneratedDataset<2> data = City();
  const Scenario<2> s = ValueOrDie(MakeScenario(data.noisy, ScenarioOptions{}, &data.ground_truth));
  EXPECT_EQ(s.graph.num_edges(), data.noisy.num_edges() + s.added_odometry_edges);
  std::set<std::pair<VertexIndex, VertexIndex>> pairs;
  for (const Edge<2>& e : s.graph.edges())
    pairs.insert({std::min(e.from, e.to), std::max(e.from, e.to)});
  for (VertexIndex v = 0; v + 1 < s.graph.num_vertices(); ++v) {
    if (s.graph.vertex(v).id.robot() != s.graph.vertex(v + 1).id.robot()) continue;
    EXPECT_TRUE(pairs.contains({v, v + 1})) << "step " << v;
  }
  // Added edges are measured from the ground truth.
  for (EdgeIndex e = data.noisy.num_edges(); e < s.graph.num_edges(); ++e) {
    const Edge<2>& edge = s.graph.edge(e);
    EXPECT_EQ(edge.kind, EdgeKind::kOdometry);
    const Pose<2> expected =
        data.ground_truth.vertex(s.source_vertex[edge.from])
            .pose.Between(data.ground_truth.vertex(s.source_vertex[edge.to]).pose);
    EXPECT_TRUE(IsApprox(edge.measurement, expected, 1e-12));
  }
}

TEST(ScenarioTest, WithoutGroundTruthAddedEdgesComeFromTheChosenPoses) {
  const PoseGraph<2> dataset = City().noisy;
  const std::vector<Pose<2>> chordal =
      ValueOrDie(solver::ChordalInitialization(dataset, ChordalWeighting::kSeSync));
  for (OdometrySource source : {OdometrySource::kChordal, OdometrySource::kInitial}) {
    ScenarioOptions options;
    options.odometry_source = source;
    const Scenario<2> s = ValueOrDie(MakeScenario(dataset, options));
    ASSERT_GT(s.added_odometry_edges, 0u);
    const std::vector<Pose<2>> poses =
        source == OdometrySource::kChordal ? chordal : dataset.Poses();
    for (EdgeIndex e = dataset.num_edges(); e < s.graph.num_edges(); ++e) {
      const Edge<2>& edge = s.graph.edge(e);
      const Pose<2> expected =
          poses[s.source_vertex[edge.from]].Between(poses[s.source_vertex[edge.to]]);
      EXPECT_TRUE(IsApprox(edge.measurement, expected, 1e-12)) << ToString(source);
    }
  }
}

TEST(ScenarioTest, StreamIsMergedByTimeAndEdgesArriveWithTheirLaterKeyframe) {
  const Scenario<2> s = ValueOrDie(MakeScenario(City().noisy, ScenarioOptions{}));
  ASSERT_EQ(s.stream.size(), s.graph.num_vertices());
  std::vector<std::size_t> position(s.graph.num_vertices());
  for (std::size_t i = 0; i < s.stream.size(); ++i) {
    position[s.stream[i].vertex] = i;
    if (i > 0) {
      EXPECT_LE(s.stream[i - 1].time, s.stream[i].time);
    }
  }
  std::vector<int> delivered(s.graph.num_edges(), 0);
  for (std::size_t i = 0; i < s.stream.size(); ++i) {
    for (EdgeIndex e : s.stream[i].edges) {
      ++delivered[e];
      const Edge<2>& edge = s.graph.edge(e);
      EXPECT_EQ(std::max(position[edge.from], position[edge.to]), i);
    }
  }
  EXPECT_TRUE(std::all_of(delivered.begin(), delivered.end(), [](int d) { return d == 1; }));
  // The longest path makes one keyframe per second, and every path ends at the same time.
  const std::size_t longest = *std::max_element(s.path_lengths.begin(), s.path_lengths.end());
  EXPECT_DOUBLE_EQ(s.stream.back().time, static_cast<double>(longest));
}

TEST(ScenarioTest, SameSeedSameScenario) {
  const PoseGraph<2> dataset = City().noisy;
  ScenarioOptions options;
  const Scenario<2> a = ValueOrDie(MakeScenario(dataset, options));
  const Scenario<2> b = ValueOrDie(MakeScenario(dataset, options));
  options.seed = 2;
  const Scenario<2> c = ValueOrDie(MakeScenario(dataset, options));
  EXPECT_EQ(a.source_vertex, b.source_vertex);
  EXPECT_EQ(a.path_lengths, b.path_lengths);
  EXPECT_NE(a.source_vertex, c.source_vertex);
}

TEST(ScenarioTest, BadOptionsAndTooSmallDatasetsAreErrors) {
  const PoseGraph<2> dataset = City().noisy;
  ScenarioOptions options;
  options.robots = 0;
  EXPECT_NE(MakeScenario(dataset, options).status().message().find("robots"), std::string::npos);
  options = {};
  options.rate = 0.0;
  EXPECT_FALSE(MakeScenario(dataset, options).ok());
  options = {};
  options.robots = 600;
  EXPECT_FALSE(MakeScenario(dataset, options).ok());
  io::ManhattanOptions tiny;
  tiny.poses = 20;
  const auto small = MakeScenario(ValueOrDie(io::GenerateManhattan(tiny)).noisy, ScenarioOptions{});
  ASSERT_FALSE(small.ok());
  EXPECT_NE(small.status().message().find("20 vertices"), std::string::npos);
}

}  // namespace
}  // namespace bdpgo::sim

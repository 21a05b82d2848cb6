#include <cmath>

#include <gtest/gtest.h>

#include <bdpgo/io/generators.hpp>
#include <bdpgo/solver/chordal_initialization.hpp>

#include "testing/testing.hpp"

namespace bdpgo::solver {
namespace {

using testing::ValueOrDie;

Pose<3> RotationAboutZ(double angle, const Eigen::Vector3d& t = Eigen::Vector3d::Zero()) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  r.topLeftCorner<2, 2>() = Rotation2(angle);
  return Pose<3>(r, t);
}

PoseGraph<3> GraphWithVertices(int n) {
  PoseGraph<3> graph;
  for (int k = 0; k < n; ++k) EXPECT_TRUE(graph.AddVertex(KeyframeId(0, k), Pose<3>()).ok());
  return graph;
}

void AddEdge(PoseGraph<3>* graph, VertexIndex from, VertexIndex to, const Pose<3>& measurement) {
  Edge<3> e;
  e.from = from;
  e.to = to;
  e.measurement = measurement;
  EXPECT_TRUE(graph->AddEdge(e).ok());
}

TEST(ChordalInitializationTest, RecoversTheTruthFromNoiseFreeMeasurements) {
  io::Grid3dOptions options;
  options.side = 5;
  PoseGraph<3> graph = ValueOrDie(io::GenerateGrid3d(options)).ground_truth;
  const std::vector<Pose<3>> truth = graph.Poses();
  Rng rng(3);
  for (VertexIndex v = 1; v < graph.num_vertices(); ++v)
    graph.SetPose(v, testing::RandomPose<3>(&rng));
  const std::vector<Pose<3>> poses = ValueOrDie(ChordalInitialization(graph));
  EXPECT_TRUE(testing::PosesNear<3>(poses, truth, 1e-8));
}

TEST(ChordalInitializationTest, PlanarNoiseFreeGraphIsRecoveredToo) {
  io::ManhattanOptions options;
  options.poses = 300;
  PoseGraph<2> graph = ValueOrDie(io::GenerateManhattan(options)).ground_truth;
  const std::vector<Pose<2>> truth = graph.Poses();
  for (VertexIndex v = 1; v < graph.num_vertices(); ++v) graph.SetPose(v, Pose<2>());
  EXPECT_TRUE(testing::PosesNear<2>(ValueOrDie(ChordalInitialization(graph)), truth, 1e-8));
}

TEST(ChordalInitializationTest, RotationTriangleSharesTheLoopError) {
  // solvers.md §7.7: a = 0.3, b = 0.5, c = 0.95 give θ1 = 0.349958 and θ2 = 0.900042.
  PoseGraph<3> graph = GraphWithVertices(3);
  AddEdge(&graph, 0, 1, RotationAboutZ(0.3));
  AddEdge(&graph, 1, 2, RotationAboutZ(0.5));
  AddEdge(&graph, 0, 2, RotationAboutZ(0.95));
  const std::vector<Pose<3>> poses =
      ValueOrDie(ChordalInitialization(graph, ChordalWeighting::kUnit));
  EXPECT_NEAR(Angle(poses[1].rotation().topLeftCorner<2, 2>()), 0.349958, 1e-6);
  EXPECT_NEAR(Angle(poses[2].rotation().topLeftCorner<2, 2>()), 0.900042, 1e-6);
}

TEST(ChordalInitializationTest, ParallelEdgesAverageRotationAndTranslation) {
  // solvers.md §7.6 and §7.8: R_1 = R_z((a + b)/2); t_1 = (τ_a t_a + τ_b t_b) / (τ_a + τ_b).
  PoseGraph<3> graph = GraphWithVertices(2);
  AddEdge(&graph, 0, 1, RotationAboutZ(0.3, Eigen::Vector3d(1, 0, 0)));
  Edge<3> second;
  second.from = 0;
  second.to = 1;
  second.measurement = RotationAboutZ(0.5, Eigen::Vector3d(2, 1, 0));
  second.information.topLeftCorner<3, 3>() *= 3.0;  // τ_b = 3 τ_a
  ASSERT_TRUE(graph.AddEdge(second).ok());
  const std::vector<Pose<3>> poses = ValueOrDie(ChordalInitialization(graph));
  EXPECT_TRUE(IsApprox(poses[1], RotationAboutZ(0.4, Eigen::Vector3d(1.75, 0.75, 0)), 1e-12));
}

TEST(ChordalInitializationTest, EveryComponentGetsAnAnchor) {
  PoseGraph<3> graph = GraphWithVertices(4);
  AddEdge(&graph, 0, 1, RotationAboutZ(0.1, Eigen::Vector3d(1, 0, 0)));
  AddEdge(&graph, 2, 3, RotationAboutZ(0.2, Eigen::Vector3d(0, 1, 0)));
  graph.SetPose(2, RotationAboutZ(1.0, Eigen::Vector3d(5, 5, 5)));
  EXPECT_EQ(GaugeAnchors(graph), (std::vector<bool>{true, false, true, false}));
  const std::vector<Pose<3>> poses = ValueOrDie(ChordalInitialization(graph));
  // Each component keeps its first pose and composes the measurement from it.
  EXPECT_TRUE(IsApprox(poses[1], RotationAboutZ(0.1, Eigen::Vector3d(1, 0, 0)), 1e-12));
  EXPECT_TRUE(IsApprox(
      poses[3], graph.vertex(2).pose * RotationAboutZ(0.2, Eigen::Vector3d(0, 1, 0)), 1e-12));
}

TEST(ChordalInitializationTest, FixedVerticesAreTheAnchors) {
  PoseGraph<3> graph = GraphWithVertices(3);
  AddEdge(&graph, 0, 1, RotationAboutZ(0.1, Eigen::Vector3d(1, 0, 0)));
  AddEdge(&graph, 1, 2, RotationAboutZ(0.1, Eigen::Vector3d(1, 0, 0)));
  graph.SetFixed(2, true);
  graph.SetPose(2, RotationAboutZ(0.5, Eigen::Vector3d(3, 3, 0)));
  EXPECT_EQ(GaugeAnchors(graph), (std::vector<bool>{false, false, true}));
  const std::vector<Pose<3>> poses = ValueOrDie(ChordalInitialization(graph));
  EXPECT_TRUE(IsApprox(poses[2], graph.vertex(2).pose, 0.0));
  EXPECT_TRUE(IsApprox(poses[1] * RotationAboutZ(0.1, Eigen::Vector3d(1, 0, 0)), poses[2], 1e-12));
}

TEST(ChordalInitializationTest, TheFirstAnchorIsTheLowestVertexHoldingTheGauge) {
  EXPECT_EQ(FirstGaugeAnchor(PoseGraph<3>()), kInvalidVertex);
  // The component {0, 1, 2} is held by its FIX-ed vertex 2, the component {3, 4} by vertex 3.
  PoseGraph<3> graph = GraphWithVertices(5);
  AddEdge(&graph, 0, 1, RotationAboutZ(0.1, Eigen::Vector3d(1, 0, 0)));
  AddEdge(&graph, 1, 2, RotationAboutZ(0.1, Eigen::Vector3d(1, 0, 0)));
  AddEdge(&graph, 3, 4, RotationAboutZ(0.1, Eigen::Vector3d(1, 0, 0)));
  graph.SetFixed(2, true);
  EXPECT_EQ(FirstGaugeAnchor(graph), 2U);
  graph.SetFixed(2, false);
  EXPECT_EQ(FirstGaugeAnchor(graph), 0U);
}

}  // namespace
}  // namespace bdpgo::solver

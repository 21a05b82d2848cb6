#include <cmath>
#include <numeric>

#include <Eigen/QR>
#include <gtest/gtest.h>

#include <bdpgo/core/rng.hpp>
#include <bdpgo/io/generators.hpp>
#include <bdpgo/solver/asapp.hpp>
#include <bdpgo/solver/riemannian.hpp>

#include "testing/testing.hpp"

namespace bdpgo::solver {
namespace {

PoseGraph<3> SmallGrid() {
  io::Grid3dOptions options;
  options.side = 5;
  options.noise = {0.1, 0.05};
  return testing::ValueOrDie(io::GenerateGrid3d(options)).noisy;
}

std::vector<RobotId> Blocks(std::size_t vertices, std::size_t robots) {
  std::vector<RobotId> owner(vertices);
  for (std::size_t v = 0; v < vertices; ++v) owner[v] = static_cast<RobotId>(v * robots / vertices);
  return owner;
}

AsappOptions Deterministic(int iterations) {
  AsappOptions options;
  options.timing = StepTiming::kModelled;
  options.time_budget_s = 0.0;
  options.max_iterations = iterations;
  return options;
}

TEST(RiemannianTest, ProjectedGradientLiesInTheTangentSpace) {
  Rng rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix3d y = testing::RandomPose<3>(&rng).rotation();
    Eigen::Matrix3d g;
    for (int k = 0; k < 9; ++k) g(k / 3, k % 3) = rng.Normal();
    const Eigen::Matrix3d xi = ProjectToTangent<3>(y, g);
    EXPECT_LT((y.transpose() * xi + xi.transpose() * y).norm(), 1e-12);
    // Projecting twice changes nothing, and a tangent vector projects to itself.
    EXPECT_LT((ProjectToTangent<3>(y, xi) - xi).norm(), 1e-12);
  }
}

TEST(RiemannianTest, QfRetractionStaysOnTheGroupAndFollowsTheStep) {
  Rng rng(6);
  const Eigen::Matrix3d y = testing::RandomPose<3>(&rng).rotation();
  Eigen::Matrix3d g;
  for (int k = 0; k < 9; ++k) g(k / 3, k % 3) = rng.Normal();
  const Eigen::Matrix3d xi = ProjectToTangent<3>(y, g);
  for (double t : {1e-1, 1e-2, 1e-3}) {
    const Eigen::Matrix3d r = QfRetraction<3>(y, t * xi);
    EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
    // A retraction agrees with Y + tξ to first order.
    EXPECT_LT((r - (y + t * xi)).norm(), 4.0 * t * t * xi.squaredNorm() + 1e-12) << t;
  }
}

TEST(RiemannianTest, QfRetractionIsTheQFactorWithAPositiveDiagonal) {
  // Against Householder QR with the signs fixed, on arbitrary full-rank matrices.
  Rng rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix3d m;
    for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = rng.Normal();
    const Eigen::HouseholderQR<Eigen::Matrix3d> qr(m);
    Eigen::Matrix3d q = qr.householderQ();
    const Eigen::Matrix3d r = qr.matrixQR().triangularView<Eigen::Upper>();
    for (int k = 0; k < 3; ++k) {
      if (r(k, k) < 0.0) q.col(k) = -q.col(k);
    }
    EXPECT_LT((QfRetraction<3>(Eigen::Matrix3d::Zero(), m) - q).norm(), 1e-9) << trial;
  }
  const Eigen::Matrix2d y = Rotation2(0.4);
  const Eigen::Matrix2d xi = ProjectToTangent<2>(y, Eigen::Matrix2d::Constant(0.1));
  EXPECT_TRUE(QfRetraction<2>(y, xi).isApprox(Rotation2(Angle(y + xi)), 1e-12));
}

TEST(AsappTest, SmallStepsDecreaseTheCost) {
  const PoseGraph<3> graph = SmallGrid();
  AsappOptions options = Deterministic(200);
  options.initialize_with_dgs = false;
  const AsappResult<3> r =
      testing::ValueOrDie(SolveAsapp(graph, Blocks(graph.num_vertices(), 4), 4, options));
  EXPECT_GT(r.step_size, 0.0);
  EXPECT_LT(r.summary.final.chordal, 0.9 * r.summary.initial.chordal);
  EXPECT_EQ(r.summary.initial.chordal, r.summary.input.chordal);
  EXPECT_EQ(r.summary.distributed.robot_iterations, std::vector<int>(4, 200));
}

TEST(AsappTest, StartsFromDgsAndImprovesOnIt) {
  const PoseGraph<3> graph = SmallGrid();
  const AsappResult<3> r = testing::ValueOrDie(
      SolveAsapp(graph, Blocks(graph.num_vertices(), 4), 4, Deterministic(300)));
  EXPECT_EQ(r.summary.initialization, "dgs");
  EXPECT_LT(r.summary.initial.chordal, r.summary.input.chordal);
  EXPECT_LE(r.summary.final.chordal, r.summary.initial.chordal);
  EXPECT_GT(r.summary.distributed.rotation_iterations, 0);
}

TEST(AsappTest, TheTruthIsAFixedPoint) {
  io::Grid3dOptions options;
  options.side = 4;
  const io::GeneratedDataset<3> data = testing::ValueOrDie(io::GenerateGrid3d(options));
  PoseGraph<3> graph;
  for (const Vertex<3>& v : data.ground_truth.vertices())
    testing::ValueOrDie(graph.AddVertex(v.id, v.pose));
  for (const Edge<3>& e : data.noisy.edges()) {
    Edge<3> exact = e;
    exact.measurement =
        data.ground_truth.vertex(e.from).pose.Between(data.ground_truth.vertex(e.to).pose);
    testing::ValueOrDie(graph.AddEdge(exact));
  }
  AsappOptions asapp = Deterministic(50);
  asapp.initialize_with_dgs = false;
  const AsappResult<3> r =
      testing::ValueOrDie(SolveAsapp(graph, Blocks(graph.num_vertices(), 3), 3, asapp));
  EXPECT_LT(r.summary.final.chordal, 1e-18);
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v)
    EXPECT_TRUE(IsApprox(r.poses[v], graph.vertex(v).pose, 1e-9)) << v;
}

TEST(AsappTest, BalancedRobotsTakeAsManyStepsAndUnbalancedOnesDoNot) {
  const PoseGraph<3> graph = SmallGrid();
  AsappOptions options = Deterministic(0);
  options.max_iterations = 0;
  options.time_budget_s = 0.05;
  const AsappResult<3> balanced =
      testing::ValueOrDie(SolveAsapp(graph, Blocks(graph.num_vertices(), 4), 4, options));
  std::vector<RobotId> skewed(graph.num_vertices(), 0);
  for (VertexIndex v = 0; v < 12; ++v) skewed[v] = 1 + v / 4;
  const AsappResult<3> unbalanced = testing::ValueOrDie(SolveAsapp(graph, skewed, 4, options));
  EXPECT_GT(balanced.summary.distributed.IterationImbalance(), 0.8);
  EXPECT_LT(unbalanced.summary.distributed.IterationImbalance(), 0.2);
  // The load each robot carried: its poses, and every edge counted at both ends.
  const DistributedStatistics& s = unbalanced.summary.distributed;
  EXPECT_EQ(s.robot_poses, (std::vector<std::size_t>{graph.num_vertices() - 12, 4, 4, 4}));
  EXPECT_EQ(std::accumulate(s.robot_edge_ends.begin(), s.robot_edge_ends.end(), std::size_t{0}),
            2 * graph.num_edges());
  EXPECT_NEAR(balanced.summary.time_s, 0.05, 0.01);
  EXPECT_GT(balanced.summary.distributed.comm_bytes, 0u);
  EXPECT_EQ(balanced.summary.distributed.comm_bytes % 32, 0u);
}

TEST(AsappTest, ModelledTimingIsReproducible) {
  const PoseGraph<3> graph = SmallGrid();
  AsappOptions options = Deterministic(0);
  options.time_budget_s = 0.02;
  const auto owner = Blocks(graph.num_vertices(), 5);
  const AsappResult<3> a = testing::ValueOrDie(SolveAsapp(graph, owner, 5, options));
  const AsappResult<3> b = testing::ValueOrDie(SolveAsapp(graph, owner, 5, options));
  EXPECT_EQ(a.summary.final.chordal, b.summary.final.chordal);
  EXPECT_EQ(a.summary.distributed.robot_iterations, b.summary.distributed.robot_iterations);
}

TEST(AsappTest, ACheckpointIsTheEstimateOfARunThatEndsThere) {
  const PoseGraph<3> graph = SmallGrid();
  const auto owner = Blocks(graph.num_vertices(), 5);
  AsappOptions options = Deterministic(0);
  options.time_budget_s = 0.0123457;  // between modelled steps, not on one
  const AsappResult<3> shorter = testing::ValueOrDie(SolveAsapp(graph, owner, 5, options));
  options.time_budget_s = 0.02;
  options.checkpoints_s = {0.0, 0.0123457};
  const AsappResult<3> longer = testing::ValueOrDie(SolveAsapp(graph, owner, 5, options));
  ASSERT_EQ(longer.checkpoints.size(), 2u);
  EXPECT_EQ(longer.checkpoints[1].time_s, 0.0123457);
  ASSERT_EQ(longer.checkpoints[1].poses.size(), shorter.poses.size());
  for (std::size_t v = 0; v < shorter.poses.size(); ++v) {
    EXPECT_EQ(longer.checkpoints[1].poses[v].translation(), shorter.poses[v].translation()) << v;
    EXPECT_EQ(longer.checkpoints[1].poses[v].rotation(), shorter.poses[v].rotation()) << v;
  }
  // At time 0 no robot has stepped: the estimate is the DGS start.
  const double start = longer.summary.initial.chordal;
  EXPECT_NEAR(ChordalCost<3>(graph, longer.checkpoints[0].poses, ChordalWeighting::kSeSync),
              start,
              1e-9 * start);
  // Recording does not change the run.
  options.checkpoints_s.clear();
  const AsappResult<3> unrecorded = testing::ValueOrDie(SolveAsapp(graph, owner, 5, options));
  EXPECT_EQ(unrecorded.summary.final.chordal, longer.summary.final.chordal);
  EXPECT_EQ(unrecorded.summary.time_s, longer.summary.time_s);
}

TEST(AsappTest, RejectsCheckpointsOutsideTheBudgetOrOutOfOrder) {
  const PoseGraph<3> graph = SmallGrid();
  const std::vector<RobotId> owner(graph.num_vertices(), 0);
  AsappOptions options;
  options.time_budget_s = 0.1;
  options.checkpoints_s = {0.2};
  const Status beyond = SolveAsapp(graph, owner, 1, options).status();
  EXPECT_NE(beyond.message().find("checkpoint 0 = 0.2 s"), std::string::npos) << beyond.message();
  options.checkpoints_s = {0.05, 0.01};
  EXPECT_NE(SolveAsapp(graph, owner, 1, options).status().message().find("checkpoint 1"),
            std::string::npos);
  options.checkpoints_s = {-0.01};
  EXPECT_FALSE(SolveAsapp(graph, owner, 1, options).ok());
}

TEST(AsappTest, RejectsBadOptions) {
  const PoseGraph<3> graph = SmallGrid();
  const std::vector<RobotId> owner(graph.num_vertices(), 0);
  AsappOptions options;
  options.time_budget_s = 0.0;
  EXPECT_FALSE(SolveAsapp(graph, owner, 1, options).ok());
  options = {};
  options.step_scale = 3.0;
  EXPECT_FALSE(SolveAsapp(graph, owner, 1, options).ok());
  options = {};
  options.latency_s = -1.0;
  EXPECT_FALSE(SolveAsapp(graph, owner, 1, options).ok());
}

}  // namespace
}  // namespace bdpgo::solver

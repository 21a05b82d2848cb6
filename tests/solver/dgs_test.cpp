#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include <bdpgo/core/elimination.hpp>
#include <bdpgo/core/rng.hpp>
#include <bdpgo/core/turn_order.hpp>
#include <bdpgo/io/generators.hpp>
#include <bdpgo/partition/connectivity_fixer.hpp>
#include <bdpgo/solver/dgs.hpp>

#include "testing/testing.hpp"

namespace bdpgo::solver {
namespace {

Pose<3> RotZ(double angle, const Eigen::Vector3d& t = Eigen::Vector3d::Zero()) {
  return Pose<3>(So3Exp(Eigen::Vector3d(0, 0, angle)), t);
}

PoseGraph<3> Graph(int vertices,
                   const std::vector<std::pair<int, int>>& pairs,
                   const std::vector<Pose<3>>& measurements) {
  PoseGraph<3> graph;
  for (int v = 0; v < vertices; ++v)
    testing::ValueOrDie(graph.AddVertex(KeyframeId(0, static_cast<SequenceId>(v)), Pose<3>()));
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    Edge<3> e;
    e.from = static_cast<VertexIndex>(pairs[k].first);
    e.to = static_cast<VertexIndex>(pairs[k].second);
    e.measurement = measurements[k];
    testing::ValueOrDie(graph.AddEdge(e));
  }
  return graph;
}

DgsOptions Tight() {
  DgsOptions options;
  options.rotation_threshold = 1e-12;
  options.pose_threshold = 1e-12;
  options.max_iterations = 5000;
  return options;
}

// Robot of each vertex: `robots` consecutive blocks of the dense order (connected for a walk).
std::vector<RobotId> Blocks(std::size_t vertices, std::size_t robots) {
  std::vector<RobotId> owner(vertices);
  for (std::size_t v = 0; v < vertices; ++v) owner[v] = static_cast<RobotId>(v * robots / vertices);
  return owner;
}

PoseGraph<3> SmallGrid(double translation_noise, double rotation_noise) {
  io::Grid3dOptions options;
  options.side = 5;
  options.noise = {translation_noise, rotation_noise};
  return testing::ValueOrDie(io::GenerateGrid3d(options)).noisy;
}

// A generated dataset with every measurement exact (from the ground truth), the initial values
// perturbed by about 0.3 (radians and metres) and vertex 0 fixed at the truth.
template <int D>
PoseGraph<D> NoiseFree(const io::GeneratedDataset<D>& data, std::uint64_t seed) {
  PoseGraph<D> graph;
  Rng rng(seed);
  for (VertexIndex v = 0; v < data.ground_truth.num_vertices(); ++v) {
    Tangent<D> xi;
    for (int k = 0; k < kTangentDim<D>; ++k) xi(k) = rng.Normal(0.0, 0.3);
    const Pose<D>& truth = data.ground_truth.vertex(v).pose;
    testing::ValueOrDie(
        graph.AddVertex(data.ground_truth.vertex(v).id, v == 0 ? truth : truth * Exp<D>(xi)));
  }
  graph.SetFixed(0, true);
  for (const Edge<D>& e : data.noisy.edges()) {
    Edge<D> exact = e;
    exact.measurement =
        data.ground_truth.vertex(e.from).pose.Between(data.ground_truth.vertex(e.to).pose);
    testing::ValueOrDie(graph.AddEdge(exact));
  }
  return graph;
}

PoseGraph<3> NoiseFreeGrid() {
  io::Grid3dOptions options;
  options.side = 5;
  return NoiseFree(testing::ValueOrDie(io::GenerateGrid3d(options)), 3);
}

// A chain of `n` poses, one metre apart, turning a little.
PoseGraph<3> Chain(int n) {
  std::vector<std::pair<int, int>> pairs;
  std::vector<Pose<3>> measurements;
  for (int v = 0; v + 1 < n; ++v) {
    pairs.emplace_back(v, v + 1);
    measurements.push_back(RotZ(0.05, Eigen::Vector3d::UnitX()));
  }
  return Graph(n, pairs, measurements);
}

TEST(DgsTest, TwoParallelEdgesAverageRotationAndTranslation) {
  // Vertex 0 is the anchor (identity). Edges R_z(a), R_z(b) with translations t_a, t_b: the
  // chordal optimum, which the two stages reach exactly, is R_z((a+b)/2) and (t_a + t_b)/2.
  const double a = 0.3;
  const double b = 0.5;
  const Eigen::Vector3d ta(1.0, 0.0, 0.0);
  const Eigen::Vector3d tb(1.2, 0.4, -0.2);
  const PoseGraph<3> graph = Graph(2, {{0, 1}, {0, 1}}, {RotZ(a, ta), RotZ(b, tb)});
  const DgsResult<3> r =
      testing::ValueOrDie(SolveDgs(graph, std::vector<RobotId>{0, 1}, 2, Tight()));
  EXPECT_TRUE(r.poses[0].rotation().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_TRUE(r.stage1_rotations[1].isApprox(RotZ((a + b) / 2).rotation(), 1e-9));
  EXPECT_TRUE(r.poses[1].rotation().isApprox(RotZ((a + b) / 2).rotation(), 1e-9));
  EXPECT_TRUE(r.poses[1].translation().isApprox((ta + tb) / 2, 1e-9));
}

TEST(DgsTest, RotationTriangleMatchesTheClosedForm) {
  // solvers.md §7.7 with a hard anchor R_0 = I: θ_1 = a + atan2(sin Δ, 2 + cos Δ),
  // θ_2 = a + b + atan2(2 sin Δ, 1 + 2 cos Δ), Δ = c − a − b, from three robots.
  const double a = 0.3, b = 0.5, c = 0.95;
  const PoseGraph<3> graph = Graph(3, {{0, 1}, {1, 2}, {0, 2}}, {RotZ(a), RotZ(b), RotZ(c)});
  const DgsResult<3> r =
      testing::ValueOrDie(SolveDgs(graph, std::vector<RobotId>{0, 1, 2}, 3, Tight()));
  EXPECT_NEAR(Angle(r.stage1_rotations[1].topLeftCorner<2, 2>()), 0.349958, 1e-6);
  EXPECT_NEAR(Angle(r.stage1_rotations[2].topLeftCorner<2, 2>()), 0.900042, 1e-6);
  const double delta = c - a - b;
  EXPECT_NEAR(Angle(r.stage1_rotations[1].topLeftCorner<2, 2>()),
              a + std::atan2(std::sin(delta), 2 + std::cos(delta)),
              1e-9);
}

TEST(DgsTest, NoiseFreeGraphsReachZeroCostUnderAnyConnectedPartition) {
  const PoseGraph<3> graph = NoiseFreeGrid();
  ASSERT_GT(ChordalCost<3>(graph, graph.Poses(), ChordalWeighting::kUnit), 1.0);
  for (std::size_t robots : {1u, 2u, 5u}) {
    const DgsResult<3> r =
        testing::ValueOrDie(SolveDgs(graph, Blocks(graph.num_vertices(), robots), robots, Tight()));
    EXPECT_LT(r.summary.final.dgs, 1e-12) << robots << " robots";
    EXPECT_EQ(r.summary.termination, TerminationType::kConverged);
  }
}

TEST(DgsTest, NoiseFree2dGraphsReachZeroCost) {
  io::ManhattanOptions options;
  options.poses = 300;
  const PoseGraph<2> graph = NoiseFree(testing::ValueOrDie(io::GenerateManhattan(options)), 4);
  for (std::size_t robots : {1u, 4u}) {
    const DgsResult<2> r =
        testing::ValueOrDie(SolveDgs(graph, Blocks(graph.num_vertices(), robots), robots, Tight()));
    EXPECT_LT(r.summary.final.dgs, 1e-12) << robots << " robots";
  }
}

TEST(DgsTest, FixedPointIsTheCentralizedTwoStageSolution) {
  const PoseGraph<3> graph = SmallGrid(0.1, 0.05);
  const DgsResult<3> central = testing::ValueOrDie(
      SolveDgs(graph, std::vector<RobotId>(graph.num_vertices(), 0), 1, Tight()));
  EXPECT_EQ(central.summary.iterations, 4);  // one robot: exact in each stage's first sweep
  for (DgsUpdate update : {DgsUpdate::kGaussSeidel, DgsUpdate::kJacobi}) {
    for (double relaxation : {1.0, 1.4}) {
      for (bool coarse : {false, true}) {
        if (update == DgsUpdate::kJacobi && relaxation != 1.0) continue;  // JOR diverges here
        DgsOptions options = Tight();
        options.update = update;
        options.relaxation = relaxation;
        options.coarse_correction = coarse;
        // The translation stage changes stage 2's start, not its fixed point.
        options.translation_stage = coarse;
        const DgsResult<3> distributed =
            testing::ValueOrDie(SolveDgs(graph, Blocks(graph.num_vertices(), 5), 5, options));
        double largest = 0.0;
        double scale = 0.0;
        for (VertexIndex v = 0; v < graph.num_vertices(); ++v) {
          largest = std::max(
              largest,
              (distributed.poses[v].translation() - central.poses[v].translation()).norm());
          largest = std::max(
              largest, (distributed.poses[v].rotation() - central.poses[v].rotation()).norm());
          scale = std::max(scale, central.poses[v].translation().norm());
        }
        EXPECT_LT(largest / scale, 1e-6)
            << ToString(update) << ", relaxation " << relaxation << ", coarse " << coarse;
        EXPECT_NEAR(distributed.summary.final.dgs,
                    central.summary.final.dgs,
                    1e-6 * central.summary.final.dgs);
      }
    }
  }
}

// A torus of 12 rings of 16 poses with noisy measurements, cut into 8 robots along the rings:
// the rotations' error must travel around the tube, one robot per sweep.
PoseGraph<3> NoisyTorus() {
  io::TorusOptions options;
  options.rings = 12;
  options.poses_per_ring = 16;
  options.noise = {0.05, 0.05};
  return testing::ValueOrDie(io::GenerateTorus(options)).noisy;
}

TEST(DgsTest, CoarseCorrectionCrossesTheSwarmInFewerRotationSweeps) {
  const PoseGraph<3> graph = NoisyTorus();
  const std::vector<RobotId> owner = Blocks(graph.num_vertices(), 8);
  DgsOptions options;
  options.rotation_threshold = 1e-6;
  options.max_iterations = 1000;
  const DgsResult<3> plain = testing::ValueOrDie(SolveDgs(graph, owner, 8, options));
  options.coarse_correction = true;
  const DgsResult<3> coarse = testing::ValueOrDie(SolveDgs(graph, owner, 8, options));
  EXPECT_EQ(coarse.summary.termination, TerminationType::kConverged);
  EXPECT_LT(2 * coarse.summary.distributed.rotation_iterations,
            plain.summary.distributed.rotation_iterations)
      << "plain " << plain.summary.distributed.rotation_iterations << ", coarse "
      << coarse.summary.distributed.rotation_iterations;
  // The same rotations; the pose stage, corrected too, stops at a threshold of its own.
  ASSERT_EQ(coarse.stage1_rotations.size(), plain.stage1_rotations.size());
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v)
    EXPECT_LT((coarse.stage1_rotations[v] - plain.stage1_rotations[v]).norm(), 1e-4) << v;
  EXPECT_LT(coarse.summary.final.dgs, (1 + 1e-3) * plain.summary.final.dgs);
}

// Information weights on measurements whose rotations are nearly exact make the rotations stiff:
// the pose stage's slow error is then the blocks' translations shifted against each other.
PoseGraph<3> StiffRotationGrid() {
  io::Grid3dOptions grid;
  grid.side = 6;
  grid.noise = {0.05, 1e-4};
  return testing::ValueOrDie(io::GenerateGrid3d(grid)).noisy;
}

DgsOptions StiffRotationOptions() {
  DgsOptions options;
  options.rotation_threshold = 1e-6;
  options.pose_threshold = 1e-6;
  options.max_iterations = 1000;
  options.weighting = ChordalWeighting::kSeSync;
  return options;
}

// The stiff-rotation grid over 8 robots solved with `base` and with `variant` of it, each result
// checked to converge to the same chordal cost.
struct StiffGridPair {
  DgsResult<3> plain;
  DgsResult<3> variant;
};
template <typename Variant>
StiffGridPair SolveStiffGrid(const DgsOptions& base, Variant variant) {
  const PoseGraph<3> graph = StiffRotationGrid();
  const std::vector<RobotId> owner = Blocks(graph.num_vertices(), 8);
  DgsOptions options = base;
  StiffGridPair pair{testing::ValueOrDie(SolveDgs(graph, owner, 8, options)), {}};
  variant(&options);
  pair.variant = testing::ValueOrDie(SolveDgs(graph, owner, 8, options));
  EXPECT_EQ(pair.plain.summary.termination, TerminationType::kConverged);
  EXPECT_EQ(pair.variant.summary.termination, TerminationType::kConverged);
  EXPECT_NEAR(pair.variant.summary.final.chordal,
              pair.plain.summary.final.chordal,
              1e-4 * pair.plain.summary.final.chordal);
  return pair;
}

TEST(DgsTest, CoarseCorrectionShiftsTheBlocksInFewerPoseSweeps) {
  // The correction of stage 2 removes the blocks' shifts.
  const StiffGridPair r =
      SolveStiffGrid(StiffRotationOptions(), [](DgsOptions* o) { o->coarse_correction = true; });
  const int plain_sweeps = r.plain.summary.distributed.pose_iterations;
  const int coarse_sweeps = r.variant.summary.distributed.pose_iterations;
  EXPECT_LT(2 * coarse_sweeps, plain_sweeps)
      << "plain " << plain_sweeps << ", coarse " << coarse_sweeps;
}

TEST(DgsTest, TheTranslationStageLeavesStageTwoLittleToDo) {
  // Stage 2 starts from the translations fitted to the projected rotations, with every separator
  // active, and converges to the same solution in a fraction of the sweeps: the translations'
  // slow error (StiffRotationGrid) is the translation stage's now.
  const StiffGridPair r =
      SolveStiffGrid(StiffRotationOptions(), [](DgsOptions* o) { o->translation_stage = true; });
  const DistributedStatistics& p = r.plain.summary.distributed;
  const DistributedStatistics& s = r.variant.summary.distributed;
  EXPECT_EQ(p.translation_iterations, 0);
  EXPECT_GE(s.translation_iterations, 2);
  EXPECT_EQ(s.rotation_iterations, p.rotation_iterations);
  EXPECT_LT(2 * s.pose_iterations, p.pose_iterations)
      << "plain " << p.pose_iterations << ", staged " << s.pose_iterations;
  EXPECT_EQ(r.variant.summary.iterations,
            s.rotation_iterations + s.translation_iterations + s.pose_iterations);
}

TEST(DgsTest, CoarseCorrectionShiftsTheBlocksInFewerTranslationSweeps) {
  // The translation stage's cost is a Laplacian in the translations, whose slow error (the
  // blocks shifted against each other) is what the correction removes.
  DgsOptions staged = StiffRotationOptions();
  staged.translation_stage = true;
  const StiffGridPair r =
      SolveStiffGrid(staged, [](DgsOptions* o) { o->coarse_correction = true; });
  const int plain_sweeps = r.plain.summary.distributed.translation_iterations;
  const int coarse_sweeps = r.variant.summary.distributed.translation_iterations;
  EXPECT_LT(2 * coarse_sweeps, plain_sweeps)
      << "plain " << plain_sweeps << ", coarse " << coarse_sweeps;
}

TEST(DgsTest, ReportsTheDistributedStatistics) {
  const PoseGraph<3> graph = SmallGrid(0.05, 0.01);
  const DgsResult<3> r = testing::ValueOrDie(SolveDgs(graph, Blocks(graph.num_vertices(), 4), 4));
  const DistributedStatistics& s = r.summary.distributed;
  EXPECT_EQ(s.robots, 4u);
  ASSERT_EQ(s.robot_time_s.size(), 4u);
  const double total = std::accumulate(s.robot_time_s.begin(), s.robot_time_s.end(), 0.0);
  EXPECT_GT(s.critical_path_s, 0.0);
  EXPECT_LE(s.critical_path_s, total);
  EXPECT_GT(s.Utilization(), 0.0);
  EXPECT_LE(s.Utilization(), 1.0);
  EXPECT_EQ(r.summary.iterations, s.rotation_iterations + s.pose_iterations);
  EXPECT_GE(s.rotation_iterations, 2);
  EXPECT_GT(s.comm_bytes, 0u);
  EXPECT_EQ(s.comm_bytes % 32, 0u);
  EXPECT_LT(r.summary.final.dgs, r.summary.initial.dgs);
  EXPECT_LT(r.summary.final.chi2, r.summary.initial.chi2);
}

TEST(DgsTest, TimingRepeatsChangeTheTimesOnly) {
  const PoseGraph<3> graph = SmallGrid(0.05, 0.01);
  const std::vector<RobotId> owner = Blocks(graph.num_vertices(), 4);
  DgsOptions repeated;
  repeated.timing_repeats = 3;
  const DgsResult<3> once = testing::ValueOrDie(SolveDgs(graph, owner, 4));
  const DgsResult<3> thrice = testing::ValueOrDie(SolveDgs(graph, owner, 4, repeated));
  ASSERT_EQ(once.poses.size(), thrice.poses.size());
  for (std::size_t v = 0; v < once.poses.size(); ++v) {
    EXPECT_EQ(once.poses[v].rotation(), thrice.poses[v].rotation());
    EXPECT_EQ(once.poses[v].translation(), thrice.poses[v].translation());
  }
  const DistributedStatistics& s = thrice.summary.distributed;
  EXPECT_EQ(s.DgsSweeps(), once.summary.distributed.DgsSweeps());
  EXPECT_EQ(s.comm_bytes, once.summary.distributed.comm_bytes);
  ASSERT_EQ(s.step_time_s.size(), 4u);
  // The totals and the critical path are those of the (median) step times.
  double critical_path = 0.0;
  for (std::size_t round = 0; round < s.step_time_s[0].size(); ++round) {
    double slowest = 0.0;
    for (const std::vector<double>& robot : s.step_time_s)
      slowest = std::max(slowest, robot[round]);
    critical_path += slowest;
  }
  EXPECT_DOUBLE_EQ(s.critical_path_s, critical_path);
  EXPECT_DOUBLE_EQ(thrice.summary.time_s, critical_path);
  EXPECT_NE(thrice.summary.message.find("over 3 timing runs"), std::string::npos)
      << thrice.summary.message;
  for (std::size_t r = 0; r < 4; ++r) {
    EXPECT_DOUBLE_EQ(s.robot_time_s[r],
                     std::accumulate(s.step_time_s[r].begin(), s.step_time_s[r].end(), 0.0));
  }
  repeated.timing_repeats = 0;
  const auto none = SolveDgs(graph, owner, 4, repeated);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.status().message().find("timing_repeats = 0"), std::string::npos)
      << none.status().message();
}

TEST(DgsTest, AShortSolveIsTimedByAsManyRunsAsFitItsBudget) {
  const PoseGraph<3> graph = SmallGrid(0.05, 0.01);
  const std::vector<RobotId> owner = Blocks(graph.num_vertices(), 4);
  DgsOptions options;
  options.timing_repeats = 3;
  // A solve of 64 poses takes about a millisecond: a minute fits the most runs, a nanosecond
  // none beyond the three.
  options.timing_budget_s = 60.0;
  const DgsResult<3> many = testing::ValueOrDie(SolveDgs(graph, owner, 4, options));
  EXPECT_EQ(many.summary.distributed.timing_runs, DgsOptions::kMaxTimingRuns);
  EXPECT_NE(many.summary.message.find("over 15 timing runs"), std::string::npos)
      << many.summary.message;
  options.timing_budget_s = 1e-9;
  const DgsResult<3> few = testing::ValueOrDie(SolveDgs(graph, owner, 4, options));
  EXPECT_EQ(few.summary.distributed.timing_runs, 3);
  for (std::size_t v = 0; v < many.poses.size(); ++v)
    EXPECT_EQ(many.poses[v].translation(), few.poses[v].translation());
  options.timing_budget_s = -1.0;
  const auto negative = SolveDgs(graph, owner, 4, options);
  ASSERT_FALSE(negative.ok());
  EXPECT_NE(negative.status().message().find("timing_budget_s = -1"), std::string::npos)
      << negative.status().message();
}

TEST(DgsTest, TheMedianRunTakesEachRobotsMedianInEachRound) {
  // Two robots, two rounds; the third run's robot 0 was interrupted in round 1.
  const std::vector<StepTimes> runs = {
      {{1.0, 2.0}, {3.0, 1.0}}, {{1.2, 2.2}, {2.0, 1.4}}, {{0.9, 9.0}, {2.5, 1.2}}};
  DistributedStatistics s;
  TakeMedianStepTimes(runs, &s);
  EXPECT_EQ(s.step_time_s, (StepTimes{{1.0, 2.2}, {2.5, 1.2}}));
  EXPECT_EQ(s.robot_time_s, (std::vector<double>{1.0 + 2.2, 2.5 + 1.2}));
  EXPECT_DOUBLE_EQ(s.critical_path_s, 2.5 + 2.2);
  // An even count takes the mean of the middle two.
  TakeMedianStepTimes(std::span(runs).first(2), &s);
  EXPECT_DOUBLE_EQ(s.step_time_s[1][0], 2.5);
  EXPECT_DOUBLE_EQ(s.step_time_s[0][1], 2.1);
}

TEST(DgsTest, ReportsEachRobotsPosesAndEdgeEnds) {
  // Chain 0–1–…–5, robot 0 owning 0..3 and robot 1 owning 4, 5: three internal edges and the
  // separator 3–4 give robot 0 seven edge ends, robot 1 one internal edge and the separator three.
  const PoseGraph<3> graph = Chain(6);
  const std::vector<RobotId> owner = {0, 0, 0, 0, 1, 1};
  const DgsResult<3> r = testing::ValueOrDie(SolveDgs(graph, owner, 2));
  const DistributedStatistics& s = r.summary.distributed;
  EXPECT_EQ(s.robot_ids, (std::vector<RobotId>{0, 1}));
  EXPECT_EQ(s.robot_poses, (std::vector<std::size_t>{4, 2}));
  EXPECT_EQ(s.robot_edge_ends, (std::vector<std::size_t>{7, 3}));
  // Each robot factors the chain of its free poses: robot 0's 1–2–3 (pose 0 anchors the gauge),
  // robot 1's 4–5.
  const auto chain_flops = [](std::size_t poses) {
    std::vector<std::pair<VertexIndex, VertexIndex>> links;
    for (VertexIndex v = 0; v + 1 < poses; ++v) links.emplace_back(v, v + 1);
    const Adjacency chain = AdjacencyFromEdges(poses, links);
    return FactorizationFlops(chain, ApproximateMinimumDegreeOrder(chain));
  };
  EXPECT_EQ(s.robot_factor_flops, (std::vector<double>{chain_flops(3), chain_flops(2)}));
  EXPECT_GT(chain_flops(3), chain_flops(2));
}

TEST(DgsTest, ABlockWhoseNeighboursGoFirstFactorsOncePerStage) {
  // The chain 0–…–5, robot 0 owning {0, 1} and {4, 5}, robot 1 {2, 3}: the blocks take turns in
  // that order, and only {4, 5} borders no block after it. With flagged initialization its first
  // sweep already sees every separator, so it factors once in each of the two stages; the
  // others factor twice, first without the separators to later blocks, then with them.
  const PoseGraph<3> graph = Chain(6);
  const std::vector<RobotId> owner = {0, 0, 1, 1, 0, 0};
  const std::vector<std::uint32_t> block_of = {0, 0, 1, 1, 2, 2};
  const std::vector<std::vector<VertexIndex>> borrowed = {{2}, {1, 4}, {3}};
  const std::vector<bool> has_anchor = {true, false, false};
  const BlockBorders borders{.block_of = block_of, .borrowed = borrowed, .has_anchor = has_anchor};
  const std::vector<std::uint32_t> order = BlockTurnOrder(borders);
  ASSERT_EQ(order, (std::vector<std::uint32_t>{0, 1, 2}));
  ASSERT_EQ(FactorsOncePerStage(borders, order), (std::vector<bool>{false, false, true}));

  const DgsResult<3> flagged = testing::ValueOrDie(SolveDgs(graph, owner, 2, Tight()));
  EXPECT_EQ(flagged.summary.distributed.robot_factorizations, (std::vector<int>{4 + 2, 4}));
  DgsOptions unflagged = Tight();
  unflagged.flagged_initialization = false;
  const DgsResult<3> every = testing::ValueOrDie(SolveDgs(graph, owner, 2, unflagged));
  EXPECT_EQ(every.summary.distributed.robot_factorizations, (std::vector<int>{2 + 2, 2}));
  // Robot 0 solves two blocks, {0, 1} borrowing 2 and {4, 5} borrowing 3; robot 1's {2, 3}
  // borrows 1 and 4.
  EXPECT_EQ(flagged.summary.distributed.robot_blocks, (std::vector<int>{2, 1}));
  EXPECT_EQ(flagged.summary.distributed.robot_borrowed_poses, (std::vector<std::size_t>{2, 2}));
}

TEST(DgsTest, CommunicationIsThirtyTwoBytesPerBorrowedPosePerSweep) {
  // A chain 0-1-2-3, robots {0,1} and {2,3}: one separator, each robot borrows one pose. Without
  // flagged initialization both robots read their borrowed pose in every sweep, and once more to
  // exchange the projected rotations.
  const PoseGraph<3> graph = Graph(4,
                                   {{0, 1}, {1, 2}, {2, 3}},
                                   {RotZ(0.1, Eigen::Vector3d::UnitX()),
                                    RotZ(0.2, Eigen::Vector3d::UnitX()),
                                    RotZ(0.3, Eigen::Vector3d::UnitX())});
  DgsOptions options = Tight();
  options.flagged_initialization = false;
  const DgsResult<3> r =
      testing::ValueOrDie(SolveDgs(graph, std::vector<RobotId>{0, 0, 1, 1}, 2, options));
  const int sweeps = r.summary.iterations;
  EXPECT_EQ(r.summary.distributed.comm_bytes, static_cast<std::size_t>(32 * 2 * (sweeps + 1)));
  // The coarse correction sends each block's row once per stage (two entries: its own and its
  // neighbour's) and its right-hand side before every sweep after the stage's first, as doubles,
  // to the other robot: in stage 1 each a 3×3 factor (72 B), in stage 2 a row entry is a weight
  // (8 B) and a right-hand side a translation (24 B).
  options.coarse_correction = true;
  const DgsResult<3> c =
      testing::ValueOrDie(SolveDgs(graph, std::vector<RobotId>{0, 0, 1, 1}, 2, options));
  const int rotation_corrections = c.summary.distributed.rotation_iterations - 1;
  const int pose_corrections = c.summary.distributed.pose_iterations - 1;
  EXPECT_EQ(c.summary.distributed.comm_bytes,
            static_cast<std::size_t>(32 * 2 * (c.summary.iterations + 1) + 72 * 2 * 2 +
                                     72 * 2 * rotation_corrections + 8 * 2 * 2 +
                                     24 * 2 * pose_corrections));
  // The translation stage reads the borrowed pose in each of its sweeps, and once more after it.
  options.coarse_correction = false;
  options.translation_stage = true;
  const DgsResult<3> t =
      testing::ValueOrDie(SolveDgs(graph, std::vector<RobotId>{0, 0, 1, 1}, 2, options));
  EXPECT_GE(t.summary.distributed.translation_iterations, 1);
  EXPECT_EQ(t.summary.distributed.comm_bytes,
            static_cast<std::size_t>(32 * 2 * (t.summary.iterations + 2)));
  // With both, the translation stage's correction sends rows and right-hand sides of the same
  // sizes as the pose stage's.
  options.coarse_correction = true;
  const DgsResult<3> b =
      testing::ValueOrDie(SolveDgs(graph, std::vector<RobotId>{0, 0, 1, 1}, 2, options));
  const DistributedStatistics& sb = b.summary.distributed;
  ASSERT_GE(sb.translation_iterations, 2);
  // A stage of `stage_sweeps` corrects before each sweep after its first, its rows sent at the
  // first.
  const auto corrections = [](int stage_sweeps, int row_bytes, int rhs_bytes) {
    return stage_sweeps < 2 ? 0 : 2 * row_bytes + 2 * rhs_bytes * (stage_sweeps - 1);
  };
  EXPECT_EQ(sb.comm_bytes,
            static_cast<std::size_t>(32 * 2 * (b.summary.iterations + 2) +
                                     corrections(sb.rotation_iterations, 2 * 72, 72) +
                                     corrections(sb.translation_iterations, 2 * 8, 24) +
                                     corrections(sb.pose_iterations, 2 * 8, 24)));
}

// A chain owned 0..29 by robot 0 (which holds the anchor, pose 0), 30..39 and 60..69 by robot 1,
// 40..59 and 70..79 by robot 2: robots 1 and 2 own two stretches each.
std::vector<RobotId> InterleavedChainOwners() {
  std::vector<RobotId> owner(80, 0);
  for (VertexIndex v = 30; v < 80; ++v) owner[v] = (v < 40 || (v >= 60 && v < 70)) ? 1 : 2;
  return owner;
}

TEST(DgsTest, WholePartsAreSingularUntilTheConnectivityFix) {
  // With one block per robot, robot 1 goes second; in its first sweep its stretch 60..69 borders
  // only robot 2, which has not updated yet: nothing ties it down.
  PoseGraph<3> graph = Chain(80);
  const std::vector<RobotId> owner = InterleavedChainOwners();
  DgsOptions whole;
  whole.robot_blocks = true;
  const auto singular = SolveDgs(graph, owner, 3, whole);
  ASSERT_FALSE(singular.ok());
  EXPECT_EQ(singular.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(singular.status().message().find("robot 1: 10 of its poses (e.g. r0:60)"),
            std::string::npos)
      << singular.status().message();
  // The connectivity fix joins each robot's stretches by an edge composed along the chain.
  const std::vector<partition::PartId> labels(owner.begin(), owner.end());
  const auto additional = partition::ConnectParts(graph, partition::Partition(3, labels));
  ASSERT_EQ(additional.size(), 2u);
  for (const Edge<3>& e : additional) testing::ValueOrDie(graph.AddEdge(e));
  const DgsResult<3> fixed = testing::ValueOrDie(SolveDgs(graph, owner, 3, whole));
  EXPECT_EQ(fixed.summary.distributed.additional_edges, 2u);
  EXPECT_LT(fixed.summary.final.dgs, 1e-6);
}

TEST(DgsTest, ComponentBlocksNeedNoFixAndSolveTheSameProblem) {
  // By default each stretch takes its own turn once its neighbours have updated: the unfixed
  // partition solves exactly in its first sweeps (the second confirms it; a third may be needed
  // for round-off to fall under 1e-12).
  const PoseGraph<3> graph = Chain(80);
  const DgsResult<3> r = testing::ValueOrDie(SolveDgs(graph, InterleavedChainOwners(), 3, Tight()));
  EXPECT_EQ(r.summary.termination, TerminationType::kConverged);
  EXPECT_LE(r.summary.iterations, 6);
  EXPECT_LT(r.summary.final.dgs, 1e-20);
  EXPECT_EQ(r.summary.distributed.robots, 3u);
  EXPECT_EQ(r.summary.distributed.robot_time_s.size(), 3u);
}

TEST(DgsTest, DivergenceIsReportedNotReturned) {
  // Over-relaxed block Jacobi diverges on this grid; the solve says so instead of returning NaN.
  const PoseGraph<3> graph = SmallGrid(0.1, 0.05);
  DgsOptions options = Tight();
  options.update = DgsUpdate::kJacobi;
  options.relaxation = 1.4;
  const auto diverged = SolveDgs(graph, Blocks(graph.num_vertices(), 5), 5, options);
  ASSERT_FALSE(diverged.ok());
  EXPECT_NE(diverged.status().message().find("diverged"), std::string::npos)
      << diverged.status().message();
}

TEST(DgsTest, RejectsBadPartitionsAndOptions) {
  const PoseGraph<3> graph = SmallGrid(0.05, 0.01);
  const auto short_owner = SolveDgs(graph, std::vector<RobotId>(3, 0), 1);
  ASSERT_FALSE(short_owner.ok());
  EXPECT_NE(short_owner.status().message().find("3 labels"), std::string::npos);
  std::vector<RobotId> owner(graph.num_vertices(), 0);
  owner[7] = 4;
  const auto unknown_robot = SolveDgs(graph, owner, 2);
  ASSERT_FALSE(unknown_robot.ok());
  EXPECT_NE(unknown_robot.status().message().find("pose 7 belongs to robot 4"), std::string::npos);
  DgsOptions options;
  options.relaxation = 2.0;
  EXPECT_FALSE(SolveDgs(graph, std::vector<RobotId>(graph.num_vertices(), 0), 1, options).ok());
}

}  // namespace
}  // namespace bdpgo::solver

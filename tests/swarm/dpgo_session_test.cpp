#include <gtest/gtest.h>

#include <bdpgo/io/generators.hpp>
#include <bdpgo/solver/dgs.hpp>
#include <bdpgo/solver/summary.hpp>

#include "swarm/swarm_testing.hpp"
#include "testing/testing.hpp"

namespace bdpgo::swarm {
namespace {

PoseGraph<2> City(double noise_scale, int poses = 300) {
  io::ManhattanOptions options;
  options.poses = poses;
  options.noise.translation_stddev *= noise_scale;
  options.noise.rotation_stddev *= noise_scale;
  return testing::ValueOrDie(io::GenerateManhattan(options)).noisy;
}

// Robot r owns the r-th quarter of the poses (a partition like the trajectory's).
std::vector<RobotId> Quarters(std::size_t n) {
  std::vector<RobotId> owner(n);
  for (std::size_t v = 0; v < n; ++v) owner[v] = static_cast<RobotId>(4 * v / n);
  return owner;
}

SessionOptions Information() {
  SessionOptions options;
  options.weighting = ChordalWeighting::kSeSync;
  return options;
}

SessionOptions Unit() {
  SessionOptions options;
  options.weighting = ChordalWeighting::kUnit;
  return options;
}

double Cost(const PoseGraph<2>& graph, const std::vector<Pose<2>>& poses) {
  return solver::EvaluateCosts<2>(graph, poses).chordal;
}

TEST(DpgoSessionTest, NetworkedDgsReachesTheInProcessCost) {
  const PoseGraph<2> graph = City(1.0);
  const std::vector<RobotId> owner = Quarters(graph.num_vertices());
  const std::vector<Pose<2>> networked =
      testing::RunSession(graph, owner, 4, SessionSolver::kDgs, Information());
  solver::DgsOptions in_process;
  in_process.weighting = ChordalWeighting::kSeSync;
  const auto reference = testing::ValueOrDie(solver::SolveDgs(graph, owner, 4, in_process));
  const double initial = Cost(graph, graph.Poses());
  const double expected = Cost(graph, reference.poses);
  EXPECT_LT(expected, 0.01 * initial);
  EXPECT_NEAR(Cost(graph, networked), expected, 0.05 * expected);
}

TEST(DpgoSessionTest, LostValuesAreSentAgain) {
  const PoseGraph<2> graph = City(1.0, 600);
  std::vector<RobotId> owner(graph.num_vertices());
  for (std::size_t v = 0; v < owner.size(); ++v)
    owner[v] = static_cast<RobotId>(10 * v / owner.size());
  const double reliable =
      Cost(graph, testing::RunSession(graph, owner, 10, SessionSolver::kDgs, Information()));
  // With the paper's latency and every tenth (fifth) delivery lost, resends repair the rounds.
  for (const auto& [loss, tolerance] : {std::pair{0.1, 0.02}, std::pair{0.2, 0.1}}) {
    const testing::LinkModel link{.loss = loss, .latency_s = 0.02, .tick_s = 0.05};
    const double lossy = Cost(
        graph, testing::RunSession(graph, owner, 10, SessionSolver::kDgs, Information(), link));
    EXPECT_NEAR(lossy, reliable, tolerance * reliable) << "loss " << loss;
  }
}

TEST(DpgoSessionTest, NoiseFreeGraphReachesZeroCost) {
  // Unit weights: the information of noise-free measurements is astronomically large.
  const PoseGraph<2> graph = City(1e-9);
  for (const std::vector<RobotId>& owner :
       {Quarters(graph.num_vertices()), std::vector<RobotId>(graph.num_vertices(), 2)}) {
    const std::vector<Pose<2>> poses =
        testing::RunSession(graph, owner, 4, SessionSolver::kDgs, Unit());
    EXPECT_LT(solver::EvaluateCosts<2>(graph, poses).dgs, 1e-6);
  }
}

// The city's DGS session, and the same with ASAPP steps for `seconds` after it.
std::pair<std::vector<Pose<2>>, std::vector<Pose<2>>> DgsAndAsapp(const PoseGraph<2>& graph,
                                                                  double seconds) {
  const std::vector<RobotId> owner = Quarters(graph.num_vertices());
  SessionOptions options = Information();
  std::vector<Pose<2>> dgs = testing::RunSession(graph, owner, 4, SessionSolver::kDgs, options);
  options.asapp_duration_s = seconds;
  return {std::move(dgs), testing::RunSession(graph, owner, 4, SessionSolver::kAsapp, options)};
}

TEST(DpgoSessionTest, AsappWithoutStepsReturnsTheDgsResult) {
  const PoseGraph<2> graph = City(1.0);
  const auto [dgs, asapp] = DgsAndAsapp(graph, 0.0);
  EXPECT_TRUE(testing::PosesNear<2>(asapp, dgs, 1e-12));
}

TEST(DpgoSessionTest, AsappStepsLowerTheCost) {
  const PoseGraph<2> graph = City(1.0);
  const auto [dgs, asapp] = DgsAndAsapp(graph, 1.0);
  EXPECT_LT(Cost(graph, asapp), Cost(graph, dgs));
}

}  // namespace
}  // namespace bdpgo::swarm

#include <gtest/gtest.h>

#include <bdpgo/core/costs.hpp>
#include <bdpgo/io/generators.hpp>
#include <bdpgo/solver/central.hpp>

#include "testing/testing.hpp"

namespace bdpgo::solver {
namespace {

using testing::ValueOrDie;

io::GeneratedDataset<3> SmallGrid() {
  io::Grid3dOptions options;
  options.side = 5;
  options.noise = {0.05, 0.05};
  return ValueOrDie(io::GenerateGrid3d(options));
}

TEST(CentralOptionsTest, DefaultsAreValid) { EXPECT_TRUE(CentralOptions().Validate().ok()); }

TEST(CentralOptionsTest, InvalidFieldsAreNamed) {
  CentralOptions options;
  options.max_iterations = 0;
  EXPECT_NE(options.Validate().message().find("max_iterations"), std::string::npos);
  options = {};
  options.function_tolerance = 2.0;
  EXPECT_NE(options.Validate().message().find("function_tolerance"), std::string::npos);
  options = {};
  options.num_threads = 0;
  EXPECT_NE(options.Validate().message().find("num_threads"), std::string::npos);
  PoseGraph<2> graph;
  EXPECT_EQ(SolveCentral(&graph, options).status().code(), StatusCode::kInvalidArgument);
}

TEST(CentralTest, NoiseFreeGraphConvergesToZeroCostFromAPerturbedStart) {
  PoseGraph<3> graph = SmallGrid().ground_truth;
  const std::vector<Pose<3>> truth = graph.Poses();
  Rng rng(4);
  for (VertexIndex v = 1; v < graph.num_vertices(); ++v) {
    Tangent<3> xi;
    for (int k = 0; k < 6; ++k) xi(k) = rng.Normal(0.0, 0.1);
    graph.SetPose(v, truth[v] * Exp<3>(xi));
  }
  CentralOptions options;
  options.initialization = InitializationType::kFile;
  const Summary summary = ValueOrDie(SolveCentral(&graph, options));
  EXPECT_EQ(summary.termination, TerminationType::kConverged);
  EXPECT_GT(summary.initial.chi2, 1.0);
  EXPECT_LT(summary.final.chi2, 1e-12);
  EXPECT_TRUE(testing::PosesNear<3>(graph.Poses(), truth, 1e-6));
}

TEST(CentralTest, NoisyGridIsOptimizedAndTheSummaryIsConsistent) {
  io::GeneratedDataset<3> data = SmallGrid();
  PoseGraph<3>& graph = data.noisy;
  const double input_chi2 = Chi2Cost<3>(graph, graph.Poses());
  const Summary summary = ValueOrDie(SolveCentral(&graph));
  EXPECT_EQ(summary.solver, "central");
  EXPECT_EQ(summary.cost, "chi2");
  EXPECT_EQ(summary.initialization, "chordal");
  EXPECT_EQ(summary.termination, TerminationType::kConverged);
  EXPECT_GT(summary.iterations, 0);
  EXPECT_DOUBLE_EQ(summary.input.chi2, input_chi2);
  EXPECT_LT(summary.initial.chi2, summary.input.chi2);  // the chordal initialization helps
  EXPECT_LT(summary.final.chi2, summary.initial.chi2);
  // The summary's final costs are those of the poses written back into the graph.
  EXPECT_DOUBLE_EQ(summary.final.chi2, Chi2Cost<3>(graph, graph.Poses()));
  EXPECT_DOUBLE_EQ(summary.final.chordal,
                   ChordalCost<3>(graph, graph.Poses(), ChordalWeighting::kSeSync));
  // χ² at the optimum is close to its expectation, the number of residual degrees of freedom.
  const double dof = 6.0 * (graph.num_edges() - (graph.num_vertices() - 1));
  EXPECT_GT(summary.final.chi2, 0.5 * dof);
  EXPECT_LT(summary.final.chi2, 1.5 * dof);
}

TEST(CentralTest, EachCostIsLowestWhereItIsMinimized) {
  io::GeneratedDataset<3> data = SmallGrid();
  PoseGraph<3> chi2_graph = data.noisy;
  PoseGraph<3> chordal_graph = data.noisy;
  CentralOptions options;
  const Summary chi2 = ValueOrDie(SolveCentral(&chi2_graph, options));
  options.cost = CostType::kChordal;
  const Summary chordal = ValueOrDie(SolveCentral(&chordal_graph, options));
  EXPECT_EQ(chordal.cost, "chordal");
  EXPECT_LE(chi2.final.chi2, chordal.final.chi2);
  EXPECT_LE(chordal.final.chordal, chi2.final.chordal);
}

TEST(CentralTest, PlanarGraphIsOptimized) {
  io::ManhattanOptions options;
  options.poses = 400;
  PoseGraph<2> graph = ValueOrDie(io::GenerateManhattan(options)).noisy;
  const Summary summary = ValueOrDie(SolveCentral(&graph));
  EXPECT_EQ(summary.termination, TerminationType::kConverged);
  EXPECT_LT(summary.final.chi2, summary.initial.chi2);
}

TEST(CentralTest, AnchorsDoNotMove) {
  io::GeneratedDataset<3> data = SmallGrid();
  PoseGraph<3>& graph = data.noisy;
  graph.SetFixed(7, true);
  const Pose<3> fixed = graph.vertex(7).pose;
  ASSERT_TRUE(SolveCentral(&graph).ok());
  EXPECT_TRUE(IsApprox(graph.vertex(7).pose, fixed, 1e-12));
}

TEST(CentralTest, GraphWithoutEdgesIsTriviallyConverged) {
  PoseGraph<2> graph;
  ASSERT_TRUE(graph.AddVertex(KeyframeId(0, 0), Pose<2>()).ok());
  const Summary summary = ValueOrDie(SolveCentral(&graph));
  EXPECT_EQ(summary.termination, TerminationType::kConverged);
  EXPECT_EQ(summary.iterations, 0);
}

TEST(CentralTest, NamesRoundTrip) {
  for (CostType c : {CostType::kChi2, CostType::kChordal}) {
    CostType parsed;
    ASSERT_TRUE(FromString(ToString(c), &parsed));
    EXPECT_EQ(parsed, c);
  }
  InitializationType init;
  EXPECT_TRUE(FromString("file", &init));
  EXPECT_EQ(init, InitializationType::kFile);
  EXPECT_FALSE(FromString("random", &init));
}

}  // namespace
}  // namespace bdpgo::solver

#include <gtest/gtest.h>

#include <bdpgo/core/costs.hpp>
#include <bdpgo/io/generators.hpp>

#include "testing/testing.hpp"

namespace bdpgo::io {
namespace {

using testing::ValueOrDie;

template <int D>
std::size_t CountKind(const PoseGraph<D>& g, EdgeKind kind) {
  std::size_t n = 0;
  for (const Edge<D>& e : g.edges()) n += e.kind == kind ? 1 : 0;
  return n;
}

// Properties every generated dataset has.
template <int D>
void ExpectWellFormed(const GeneratedDataset<D>& data) {
  const PoseGraph<D>& noisy = data.noisy;
  const PoseGraph<D>& truth = data.ground_truth;
  ASSERT_EQ(noisy.num_vertices(), truth.num_vertices());
  ASSERT_EQ(noisy.num_edges(), truth.num_edges());
  EXPECT_EQ(CountKind(noisy, EdgeKind::kOdometry), noisy.num_vertices() - 1);
  EXPECT_EQ(ConnectedComponents(BuildAdjacency(noisy)).count, 1u);
  // Exact measurements of the true poses: zero cost.
  EXPECT_LT(Chi2Cost<D>(truth, truth.Poses()), 1e-12);
  // Noisy measurements: positive cost at the truth, and dead reckoning starts at the true pose 0.
  EXPECT_GT(Chi2Cost<D>(noisy, truth.Poses()), 0.0);
  EXPECT_TRUE(IsApprox(noisy.vertex(0).pose, truth.vertex(0).pose, 0.0));
  // Edges come in the order a robot would make them: by their later vertex.
  for (EdgeIndex e = 1; e < noisy.num_edges(); ++e) {
    const auto later = [&](EdgeIndex k) { return std::max(noisy.edge(k).from, noisy.edge(k).to); };
    EXPECT_LE(later(e - 1), later(e));
  }
}

TEST(GeneratorsTest, Grid3dHasThePapersSize) {
  const GeneratedDataset<3> data = ValueOrDie(GenerateGrid3d({}));
  ExpectWellFormed(data);
  EXPECT_EQ(data.noisy.num_vertices(), 8000u);
  EXPECT_EQ(data.noisy.num_edges(), 22236u);
  // Every edge joins lattice neighbours one spacing apart.
  for (const Edge<3>& e : data.ground_truth.edges()) {
    ASSERT_NEAR(e.measurement.translation().norm(), 1.0, 1e-9);
  }
}

TEST(GeneratorsTest, TorusResemblesTorus3D) {
  const GeneratedDataset<3> data = ValueOrDie(GenerateTorus({}));
  ExpectWellFormed(data);
  EXPECT_EQ(data.noisy.num_vertices(), 5000u);
  EXPECT_EQ(data.noisy.num_edges(), 9048u);
}

TEST(GeneratorsTest, SphereResemblesSphereBignoise) {
  const GeneratedDataset<3> data = ValueOrDie(GenerateSphere({}));
  ExpectWellFormed(data);
  EXPECT_EQ(data.noisy.num_vertices(), 2200u);
  EXPECT_NEAR(static_cast<double>(data.noisy.num_edges()), 8647.0, 10.0);
  for (const Vertex<3>& v : data.ground_truth.vertices())
    ASSERT_NEAR(v.pose.translation().norm(), 100.0, 1e-9);
}

TEST(GeneratorsTest, ManhattanResemblesM3500) {
  const GeneratedDataset<2> data = ValueOrDie(GenerateManhattan({}));
  ExpectWellFormed(data);
  EXPECT_EQ(data.noisy.num_vertices(), 3500u);
  const std::size_t loops = CountKind(data.noisy, EdgeKind::kLoopClosure);
  EXPECT_GT(loops, 1000u);
  EXPECT_LT(loops, 3000u);
}

TEST(GeneratorsTest, SameSeedSameGraphOtherSeedOtherNoise) {
  Grid3dOptions options;
  options.side = 4;
  const auto a = ValueOrDie(GenerateGrid3d(options));
  const auto b = ValueOrDie(GenerateGrid3d(options));
  options.seed = 2;
  const auto c = ValueOrDie(GenerateGrid3d(options));
  ASSERT_EQ(a.noisy.num_edges(), b.noisy.num_edges());
  for (EdgeIndex e = 0; e < a.noisy.num_edges(); ++e) {
    EXPECT_TRUE(IsApprox(a.noisy.edge(e).measurement, b.noisy.edge(e).measurement, 0.0));
  }
  EXPECT_FALSE(IsApprox(a.noisy.vertex(10).pose, c.noisy.vertex(10).pose, 1e-6));
}

TEST(GeneratorsTest, NoiseLevelShowsInTheInformation) {
  ManhattanOptions options;
  options.poses = 50;
  options.noise = {0.2, 0.05};
  const auto data = ValueOrDie(GenerateManhattan(options));
  EXPECT_NEAR(data.noisy.edge(0).information(0, 0), 25.0, 1e-9);
  EXPECT_NEAR(data.noisy.edge(0).information(2, 2), 400.0, 1e-9);
}

TEST(GeneratorsTest, InvalidOptionsNameTheField) {
  Grid3dOptions grid;
  grid.side = 1;
  const auto bad_grid = GenerateGrid3d(grid);
  ASSERT_FALSE(bad_grid.ok());
  EXPECT_NE(bad_grid.status().message().find("side = 1 is out of range"), std::string::npos);

  TorusOptions torus;
  torus.noise.rotation_stddev = -1.0;
  const auto bad_torus = GenerateTorus(torus);
  ASSERT_FALSE(bad_torus.ok());
  EXPECT_NE(bad_torus.status().message().find("rotation_stddev"), std::string::npos);

  SphereOptions sphere;
  sphere.loop_closures_per_pose = 2;
  EXPECT_FALSE(GenerateSphere(sphere).ok());

  ManhattanOptions manhattan;
  manhattan.loop_closure_probability = 1.5;
  EXPECT_FALSE(GenerateManhattan(manhattan).ok());
}

TEST(GeneratorsTest, NamesRoundTrip) {
  for (const std::string& name : GeneratorNames()) {
    GeneratorType type;
    ASSERT_TRUE(FromString(name, &type));
    EXPECT_EQ(ToString(type), name);
  }
}

}  // namespace
}  // namespace bdpgo::io

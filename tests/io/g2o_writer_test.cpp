#include <sstream>

#include <gtest/gtest.h>

#include <bdpgo/io/g2o.hpp>
#include <bdpgo/io/generators.hpp>

#include "testing/testing.hpp"

namespace bdpgo::io {
namespace {

template <int D>
void ExpectSameGraph(const PoseGraph<D>& a, const PoseGraph<D>& b, double tolerance) {
  ASSERT_EQ(a.num_vertices(), b.num_vertices());
  ASSERT_EQ(a.num_edges(), b.num_edges());
  for (VertexIndex v = 0; v < a.num_vertices(); ++v) {
    EXPECT_EQ(a.vertex(v).id, b.vertex(v).id);
    EXPECT_EQ(a.vertex(v).fixed, b.vertex(v).fixed);
    EXPECT_TRUE(IsApprox(a.vertex(v).pose, b.vertex(v).pose, tolerance)) << "vertex " << v;
  }
  for (EdgeIndex e = 0; e < a.num_edges(); ++e) {
    EXPECT_EQ(a.edge(e).from, b.edge(e).from);
    EXPECT_EQ(a.edge(e).to, b.edge(e).to);
    EXPECT_EQ(a.edge(e).kind, b.edge(e).kind);
    EXPECT_TRUE(IsApprox(a.edge(e).measurement, b.edge(e).measurement, tolerance)) << "edge " << e;
    EXPECT_LE((a.edge(e).information - b.edge(e).information).cwiseAbs().maxCoeff(), tolerance);
  }
}

template <int D>
PoseGraph<D> RoundTrip(const PoseGraph<D>& graph) {
  std::ostringstream out;
  WriteG2o(graph, out);
  Result<AnyPoseGraph> read = ParseG2o(out.str(), "round-trip");
  EXPECT_TRUE(read.ok()) << read.status().ToString();
  return std::get<PoseGraph<D>>(std::move(read).value());
}

TEST(G2oWriterTest, SpatialRoundTripIsLossless) {
  TorusOptions options;
  options.rings = 4;
  options.poses_per_ring = 10;
  const GeneratedDataset<3> data = testing::ValueOrDie(GenerateTorus(options));
  ExpectSameGraph(data.noisy, RoundTrip(data.noisy), 1e-9);
}

TEST(G2oWriterTest, PlanarRoundTripKeepsFixedVerticesAndRobots) {
  ManhattanOptions options;
  options.poses = 200;
  PoseGraph<2> graph = testing::ValueOrDie(GenerateManhattan(options)).noisy;
  graph.SetFixed(3, true);
  PoseGraph<2> multi;
  ASSERT_TRUE(
      multi.AddVertex(KeyframeId(2, 7), Pose<2>(Rotation2(0.3), Eigen::Vector2d(1, 2))).ok());
  ASSERT_TRUE(multi.AddVertex(KeyframeId(5, 0), Pose<2>()).ok());
  Edge<2> e;
  e.from = 0;
  e.to = 1;
  ASSERT_TRUE(multi.AddEdge(e).ok());
  ExpectSameGraph(graph, RoundTrip(graph), 1e-9);
  ExpectSameGraph(multi, RoundTrip(multi), 1e-9);
}

TEST(G2oWriterTest, WritingToAMissingFolderFails) {
  const Status s = WriteG2oFile(PoseGraph<2>(), "/nonexistent-folder/x.g2o");
  EXPECT_EQ(s.code(), StatusCode::kIoError);
  EXPECT_NE(s.message().find("/nonexistent-folder/x.g2o"), std::string::npos);
}

}  // namespace
}  // namespace bdpgo::io

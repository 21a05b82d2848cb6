#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <bdpgo/io/g2o.hpp>

#include "testing/testing.hpp"

namespace bdpgo::io {
namespace {

using testing::TestDataPath;

struct BadInput {
  const char* file;
  const char* where;   // "file:line" suffix expected in the message, or "" for a whole-file error
  const char* reason;  // a fragment of the reason
};

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, IsRejectedWithFileLineAndReason) {
  const BadInput& bad = GetParam();
  const std::filesystem::path path = TestDataPath(std::string("bad/") + bad.file);
  const Result<AnyPoseGraph> graph = ReadG2oFile(path);
  ASSERT_FALSE(graph.ok()) << bad.file << " was accepted";
  const std::string message = graph.status().message();
  EXPECT_NE(message.find(path.string() + bad.where), std::string::npos) << message;
  EXPECT_NE(message.find(bad.reason), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures,
    BadInputTest,
    ::testing::Values(
        BadInput{"empty.g2o", ": no vertex or edge records", "no vertex"},
        BadInput{"comments_only.g2o", ": no vertex or edge records", "no vertex"},
        BadInput{"missing_field.g2o", ":2:", "missing field 4 (theta)"},
        BadInput{"non_numeric.g2o", ":3:", "field 4 (y) is not a number: 'zero'"},
        BadInput{"nan.g2o", ":2:", "field 2 (x) is not finite: 'nan'"},
        BadInput{"inf.g2o", ":3:", "(information) is not finite: 'inf'"},
        BadInput{"duplicate_vertex.g2o", ":3:", "duplicate vertex id 1 (first defined at"},
        BadInput{"unknown_vertex.g2o", ":4:", "refers to vertex 2, which the file does not define"},
        BadInput{"self_loop.g2o", ":3:", "self-loop on vertex 1"},
        BadInput{"asymmetric_information.g2o", ":3:", "not symmetric"},
        BadInput{
            "indefinite_blocks.g2o", ":3:", "not positive definite, not even its diagonal blocks"},
        BadInput{"bad_quaternion.g2o", ":2:", "quaternion norm 0.9 is not 1"},
        BadInput{"mixed_dimensions.g2o", ":3:", "a 3D record in a 2D graph (first record at"},
        BadInput{"wrong_information_count.g2o",
                 ":3:",
                 "expected 6 information values (upper triangle) or 9"},
        BadInput{"negative_id.g2o", ":1:", "not a non-negative integer id: '-1'"},
        BadInput{"extra_field.g2o", ":1:", "unexpected extra field 5: '7'"},
        BadInput{"fix_unknown.g2o", ":2:", "FIX names vertex 3"}),
    [](const ::testing::TestParamInfo<BadInput>& param_info) {
      std::string name = param_info.param.file;
      name = name.substr(0, name.find('.'));
      return name;
    });

TEST(G2oReaderTest, IndefiniteInformationIsRepairedWithOneWarning) {
  ReadReport report;
  const Result<AnyPoseGraph> graph =
      ReadG2oFile(TestDataPath("bad/indefinite_information.g2o"), {}, &report);
  ASSERT_TRUE(graph.ok()) << graph.status().ToString();
  EXPECT_EQ(report.repaired_information, 1u);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("1 information matrix(es)"), std::string::npos);
  const auto& g = std::get<PoseGraph<2>>(*graph);
  Information<2> expected = Information<2>::Identity();  // the cross term 3 is dropped
  EXPECT_EQ(g.edge(0).information, expected);
}

TEST(G2oReaderTest, StrictRejectsIndefiniteInformation) {
  const Result<AnyPoseGraph> graph =
      ReadG2oFile(TestDataPath("bad/indefinite_information.g2o"), ReadOptions{.strict = true});
  ASSERT_FALSE(graph.ok());
  EXPECT_NE(graph.status().message().find("indefinite_information.g2o:4:"), std::string::npos);
  EXPECT_NE(graph.status().message().find("--strict"), std::string::npos);
}

TEST(G2oReaderTest, UnknownTagsAreSkippedWithOneCountingWarning) {
  ReadReport report;
  const Result<AnyPoseGraph> graph = ReadG2oFile(TestDataPath("unknown_tags.g2o"), {}, &report);
  ASSERT_TRUE(graph.ok()) << graph.status().ToString();
  EXPECT_EQ(report.unknown_tag_lines, 3u);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_EQ(report.warnings[0],
            "skipped 3 record(s) with unknown tags (VERTEX_XY, PARAMS_SE2OFFSET)");
  EXPECT_EQ(std::get<PoseGraph<2>>(*graph).num_vertices(), 2u);
}

TEST(G2oReaderTest, BlankLinesAndCommentsAreNotRecords) {
  ReadReport report;
  const Result<AnyPoseGraph> graph =
      ReadG2oFile(TestDataPath("comments_and_blanks.g2o"), {}, &report);
  ASSERT_TRUE(graph.ok()) << graph.status().ToString();
  const auto& g = std::get<PoseGraph<3>>(*graph);
  EXPECT_EQ(g.num_vertices(), 2u);
  EXPECT_EQ(g.num_edges(), 1u);
  EXPECT_EQ(report.unknown_tag_lines, 0u);
  EXPECT_TRUE(report.warnings.empty());
  // The second quaternion is off unit norm by 2e-8 and is renormalized.
  EXPECT_EQ(report.renormalized_quaternions, 1u);
  EXPECT_NEAR(g.vertex(1).pose.rotation().determinant(), 1.0, 1e-15);
}

TEST(G2oReaderTest, ReadsPlanarGraphWithFixAndEdgeKinds) {
  const Result<AnyPoseGraph> graph = ReadG2oFile(TestDataPath("small_2d.g2o"));
  ASSERT_TRUE(graph.ok()) << graph.status().ToString();
  ASSERT_EQ(Dimension(*graph), 2);
  const auto& g = std::get<PoseGraph<2>>(*graph);
  EXPECT_EQ(g.num_vertices(), 4u);
  EXPECT_EQ(g.num_edges(), 5u);
  EXPECT_TRUE(g.vertex(0).fixed);
  EXPECT_FALSE(g.vertex(1).fixed);
  EXPECT_EQ(g.edge(0).kind, EdgeKind::kOdometry);
  EXPECT_EQ(g.edge(3).kind, EdgeKind::kLoopClosure);  // 3 -> 0
  EXPECT_NEAR(Angle(g.vertex(2).pose.rotation()), 1.6, 1e-15);
  EXPECT_DOUBLE_EQ(g.edge(1).information(2, 2), 400.0);
}

TEST(G2oReaderTest, EdgeOnlyFileComposesInitialValuesAlongABreadthFirstTree) {
  ReadReport report;
  const Result<AnyPoseGraph> graph = ReadG2oFile(TestDataPath("edge_only_2d.g2o"), {}, &report);
  ASSERT_TRUE(graph.ok()) << graph.status().ToString();
  EXPECT_TRUE(report.composed_initial_values);
  const auto& g = std::get<PoseGraph<2>>(*graph);
  ASSERT_EQ(g.num_vertices(), 3u);
  EXPECT_EQ(g.vertex(0).id.raw(), 5u);  // ascending ids; the lowest is the root
  EXPECT_TRUE(IsApprox(g.vertex(0).pose, Pose<2>::Identity(), 1e-15));
  // 5 -> 6 forwards.
  EXPECT_TRUE(IsApprox(
      g.vertex(1).pose, Pose<2>(Rotation2(std::numbers::pi / 2), Eigen::Vector2d(1, 0)), 1e-12));
  // 7 is reached from 5 through the edge 7 -> 5, walked backwards: T7 = T5 · Z⁻¹.
  EXPECT_TRUE(IsApprox(g.vertex(2).pose, Pose<2>(Rotation2(0), Eigen::Vector2d(0, -2)), 1e-12));
}

TEST(G2oReaderTest, ParsesFromMemoryWithTheGivenSourceName) {
  const Result<AnyPoseGraph> graph =
      ParseG2o("VERTEX_SE2 0 0 0 0\nVERTEX_SE2 0 1 1 1\n", "robot3/keyframes");
  ASSERT_FALSE(graph.ok());
  EXPECT_NE(graph.status().message().find("robot3/keyframes:2:"), std::string::npos);
}

TEST(G2oReaderTest, MissingFileIsAnIoError) {
  const Result<AnyPoseGraph> graph = ReadG2oFile(TestDataPath("does_not_exist.g2o"));
  ASSERT_FALSE(graph.ok());
  EXPECT_EQ(graph.status().code(), StatusCode::kIoError);
}

TEST(G2oReaderTest, AcceptsLeadingPlusAndExponents) {
  const Result<AnyPoseGraph> graph = ParseG2o("VERTEX_SE2 0 +1.5e0 -2E-1 0\n", "mem");
  ASSERT_TRUE(graph.ok()) << graph.status().ToString();
  EXPECT_DOUBLE_EQ(std::get<PoseGraph<2>>(*graph).vertex(0).pose.translation().x(), 1.5);
}

}  // namespace
}  // namespace bdpgo::io

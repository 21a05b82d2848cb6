#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <bdpgo/partition/factor_work.hpp>
#include <bdpgo/partition/measured_work.hpp>

namespace bdpgo::partition {
namespace {

// A path of `n` vertices.
Adjacency Path(VertexIndex n) {
  std::vector<std::pair<VertexIndex, VertexIndex>> edges;
  for (VertexIndex v = 0; v + 1 < n; ++v) edges.emplace_back(v, v + 1);
  return AdjacencyFromEdges(n, edges);
}

// Vertices 0 .. n/2 − 1 in part 0, the others in part 1.
std::vector<PartId> TwoHalves(VertexIndex n) {
  std::vector<PartId> labels(n, 0);
  for (VertexIndex v = n / 2; v < n; ++v) labels[v] = 1;
  return labels;
}

// What a part's measured share of the time over its predicted share is, before the bounds.
std::vector<double> MeasuredOverPredicted(const Adjacency& graph,
                                          const std::vector<PartId>& labels,
                                          const std::vector<double>& seconds) {
  const std::vector<double> predicted = PartFactorWork(graph, labels, seconds.size());
  double total_time = 0.0;
  double total_work = 0.0;
  for (std::size_t p = 0; p < seconds.size(); ++p) {
    total_time += seconds[p];
    total_work += predicted[p];
  }
  std::vector<double> ratio;
  for (std::size_t p = 0; p < seconds.size(); ++p)
    ratio.push_back((seconds[p] / total_time) / (predicted[p] / total_work));
  return ratio;
}

TEST(MeasuredWorkTest, APartsScaleIsItsMeasuredShareOverItsPredictedShare) {
  const Adjacency path = Path(40);
  const std::vector<PartId> labels = TwoHalves(40);
  MeasuredWorkScales scales;
  EXPECT_EQ(scales.PartScales(labels, 2), std::vector<double>({1.0, 1.0}));  // nothing measured
  const std::vector<double> seconds = {1.1e-3, 0.9e-3};
  ASSERT_TRUE(scales.Observe(path, labels, seconds, true, 3).ok());
  const std::vector<double> expected = MeasuredOverPredicted(path, labels, seconds);
  const std::vector<double> got = scales.PartScales(labels, 2);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_NEAR(got[0], expected[0], 1e-12);
  EXPECT_NEAR(got[1], expected[1], 1e-12);
  // The part that took more of the time than predicted weighs more.
  EXPECT_GT(got[0], 1.0);
  EXPECT_LT(got[1], 1.0);
}

// The scales after a solve of a 40-pose path in two halves that took `seconds`.
MeasuredWorkScales ObservedOnHalves(const std::vector<double>& seconds) {
  MeasuredWorkScales scales;
  EXPECT_TRUE(scales.Observe(Path(40), TwoHalves(40), seconds, true, 3).ok());
  return scales;
}

TEST(MeasuredWorkTest, OneSolveMovesAPredictionByAtMostTheBound) {
  const std::vector<double> got = ObservedOnHalves({9.0, 1.0}).PartScales(TwoHalves(40), 2);
  EXPECT_DOUBLE_EQ(got[0], 1.0 / kMeasuredScaleBound);
  EXPECT_DOUBLE_EQ(got[1], kMeasuredScaleBound);
}

TEST(MeasuredWorkTest, ThePosesCarryTheirFactorsIntoTheNextPartition) {
  const MeasuredWorkScales scales = ObservedOnHalves({1.2, 0.8});
  const std::vector<double> measured = scales.PartScales(TwoHalves(40), 2);
  // Ten more poses arrive in part 1, and a repartition gives part 0's last ten poses to part 1
  // and part 1's first ten to a new part 2.
  std::vector<PartId> next(50, 1);
  for (VertexIndex v = 0; v < 10; ++v) next[v] = 0;
  for (VertexIndex v = 20; v < 30; ++v) next[v] = 2;
  const std::vector<double> got = scales.PartScales(next, 3);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_DOUBLE_EQ(got[0], measured[0]);  // ten of its own poses
  // Ten of part 0's, ten of part 1's and ten new poses, which count 1.
  EXPECT_NEAR(got[1], (10.0 * measured[0] + 10.0 * measured[1] + 10.0) / 30.0, 1e-12);
  EXPECT_DOUBLE_EQ(got[2], measured[1]);
  EXPECT_EQ(scales.PartScales(std::vector<PartId>(50, kNoPart), 2), std::vector<double>({1, 1}));
}

TEST(MeasuredWorkTest, BadTimesAreRefusedAndChangeNothing) {
  const Adjacency path = Path(30);
  std::vector<PartId> labels(30, 0);
  for (VertexIndex v = 10; v < 20; ++v) labels[v] = 1;
  for (VertexIndex v = 20; v < 30; ++v) labels[v] = 2;
  MeasuredWorkScales scales;
  ASSERT_TRUE(scales.Observe(path, labels, std::vector<double>{1.3, 1.0, 1.0}, true, 3).ok());
  const std::vector<double> before = scales.PartScales(labels, 3);
  const auto refused = [&](std::vector<double> seconds, const std::string& says) {
    const Status s = scales.Observe(path, labels, seconds, true, 3);
    EXPECT_EQ(s.code(), StatusCode::kInvalidArgument) << says;
    EXPECT_NE(s.message().find(says), std::string::npos) << s.message();
    EXPECT_EQ(scales.PartScales(labels, 3), before) << says;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  refused({1.0, nan, 1.0}, "robot 1: its time nan s is not a finite non-negative number");
  refused({1.0, 1.0, -1.0}, "robot 2: its time -1 s");
  refused({1.0, std::numeric_limits<double>::infinity(), 1.0}, "robot 1: its time inf s");
  refused({0.0, 1.0, 1.0}, "robot 0: its part has 10 poses but its time is 0");
  refused({1.0, 1.0}, "2 robot times for a partition of 3 parts");
  // A part without poses has no time to give.
  labels.assign(30, 0);
  EXPECT_TRUE(scales.Observe(path, labels, std::vector<double>{1.0, 0.0, 0.0}, true, 3).ok());
  EXPECT_DOUBLE_EQ(scales.PartScales(labels, 3)[0], 1.0);
}

}  // namespace
}  // namespace bdpgo::partition

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <bdpgo/io/generators.hpp>
#include <bdpgo/partition/factor_work.hpp>
#include <bdpgo/partition/incremental_partitioner.hpp>
#include <bdpgo/partition/metrics.hpp>

#include "testing/testing.hpp"

namespace bdpgo::partition {
namespace {

// A 10³ grid streamed in trajectory order, keyframe v made by robot v % 4 (interleaved robots),
// each keyframe arriving with its edges to earlier ones.
struct Stream {
  std::vector<std::vector<VertexIndex>> neighbours;
  std::size_t robots = 4;
};

Stream GridStream() {
  io::Grid3dOptions options;
  options.side = 10;
  const PoseGraph<3> graph = testing::ValueOrDie(io::GenerateGrid3d(options)).noisy;
  Stream s;
  s.neighbours.resize(graph.num_vertices());
  for (const Edge<3>& e : graph.edges())
    s.neighbours[std::max(e.from, e.to)].push_back(std::min(e.from, e.to));
  return s;
}

IncrementalPartitioner StreamThrough(const Stream& stream,
                                     IncrementalOptions options,
                                     std::vector<RobotId> robot_of = {}) {
  options.num_parts = stream.robots;
  IncrementalPartitioner partitioner(options);
  for (VertexIndex v = 0; v < stream.neighbours.size(); ++v) {
    const RobotId robot = robot_of.empty() ? v % stream.robots : robot_of[v];
    partitioner.AddKeyframe(robot, stream.neighbours[v]);
  }
  return partitioner;
}

TEST(IncrementalPartitionerTest, BaselineKeepsEveryKeyframeWithItsRobot) {
  const Stream stream = GridStream();
  const IncrementalPartitioner p =
      StreamThrough(stream, IncrementalOptions::PaperRule(PartitionMethod::kBaseline));
  for (VertexIndex v = 0; v < stream.neighbours.size(); ++v)
    EXPECT_EQ(p.partition().part(v), v % 4);
  EXPECT_EQ(p.statistics().repartitions, 0u);
  EXPECT_EQ(p.statistics().keyframes, 1000u);
}

TEST(IncrementalPartitionerTest, RepartitionsEveryDnKeyframes) {
  const Stream stream = GridStream();
  for (PartitionMethod method :
       {PartitionMethod::kNoFennel, PartitionMethod::kProposed, PartitionMethod::kMetis}) {
    const IncrementalPartitioner p = StreamThrough(stream, IncrementalOptions::PaperRule(method));
    EXPECT_EQ(p.statistics().repartitions, 10u) << ToString(method);
    // The run ends on a repartition (1000 = 10 · 100): the tolerance of 3 % holds.
    const PartitionMetrics m = ComputeMetrics(p.CurrentAdjacency(), p.partition());
    EXPECT_LE(static_cast<double>(m.largest_part), 1.03 * 250 + 1) << ToString(method);
  }
}

TEST(IncrementalPartitionerTest, ProposedBeatsBaselineOnUnevenRobots) {
  const Stream stream = GridStream();
  // Robot 0 makes 85 % of the keyframes.
  std::vector<RobotId> robot_of;
  for (VertexIndex v = 0; v < stream.neighbours.size(); ++v)
    robot_of.push_back(v % 20 < 17 ? 0 : 1 + v % 3);
  const IncrementalPartitioner baseline =
      StreamThrough(stream, IncrementalOptions::PaperRule(PartitionMethod::kBaseline), robot_of);
  const IncrementalPartitioner proposed =
      StreamThrough(stream, IncrementalOptions::PaperRule(PartitionMethod::kProposed), robot_of);
  const PartitionMetrics b = ComputeMetrics(baseline.CurrentAdjacency(), baseline.partition());
  const PartitionMetrics p = ComputeMetrics(proposed.CurrentAdjacency(), proposed.partition());
  EXPECT_GT(b.imbalance, 5.0);
  EXPECT_LT(p.imbalance, 1.1);
  EXPECT_LT(p.cut, b.cut);
  EXPECT_GT(proposed.statistics().placement_time_s, 0.0);
}

TEST(IncrementalPartitionerTest, FennelKeepsPartsUnderTheCapBetweenRepartitions) {
  const Stream stream = GridStream();
  IncrementalOptions options = IncrementalOptions::PaperRule(PartitionMethod::kProposed);
  options.num_parts = 4;
  options.repartition_interval = 1000000;  // never: FENNEL alone
  IncrementalPartitioner p(options);
  for (VertexIndex v = 0; v < stream.neighbours.size(); ++v) {
    p.AddKeyframe(0, stream.neighbours[v]);  // one robot makes everything
    const auto sizes = p.partition().sizes();
    ASSERT_LE(*std::max_element(sizes.begin(), sizes.end()), p.fennel().capacity())
        << "keyframe " << v;
  }
  EXPECT_EQ(p.statistics().repartitions, 0u);
}

double WorkImbalance(const IncrementalPartitioner& p) {
  return ComputeMetrics(p.CurrentAdjacency(), p.partition()).work_imbalance;
}

TEST(IncrementalPartitionerTest, WorkOptionsBalanceTheSolversWork) {
  // The grid stream, the first 300 keyframes with loop closures to the keyframes 2 and 5 before.
  Stream stream = GridStream();
  for (VertexIndex v = 5; v < 300; ++v) {
    stream.neighbours[v].push_back(v - 2);
    stream.neighbours[v].push_back(v - 5);
  }
  IncrementalOptions by_count;
  IncrementalOptions by_work;
  by_work.fennel.max_work_imbalance = 1.05;
  by_work.repartition.work_tolerance = 0.03;
  const IncrementalPartitioner count = StreamThrough(stream, by_count);
  const IncrementalPartitioner work = StreamThrough(stream, by_work);
  EXPECT_GT(WorkImbalance(count), WorkImbalance(work) + 0.05) << WorkImbalance(work);
  EXPECT_LT(ComputeMetrics(work.CurrentAdjacency(), work.partition()).imbalance, 1.10);
  // FENNEL alone with the paper's load limit (ν = 1.1, no max imbalance), one robot making every
  // keyframe: the work cap keeps the dense corner's parts from filling up by count alone.
  by_count.repartition_interval = by_work.repartition_interval = 1000000;
  by_count.growth_trigger = by_work.growth_trigger = 0.0;
  by_count.fennel = FennelOptions{};
  by_work.fennel = FennelOptions{.max_work_imbalance = 1.05};
  const std::vector<RobotId> one_robot(stream.neighbours.size(), 0);
  const double fennel_count = WorkImbalance(StreamThrough(stream, by_count, one_robot));
  const double fennel_work = WorkImbalance(StreamThrough(stream, by_work, one_robot));
  EXPECT_LT(fennel_work, fennel_count - 0.02) << fennel_work << " " << fennel_count;
}

TEST(IncrementalPartitionerTest, WorkSizedPartsBalanceTheWork) {
  // The grid stream, the first 300 keyframes with loop closures to four keyframes before.
  Stream stream = GridStream();
  for (VertexIndex v = 9; v < 300; ++v) {
    for (VertexIndex back : {2, 3, 5, 9}) stream.neighbours[v].push_back(v - back);
  }
  IncrementalOptions by_count;
  IncrementalOptions by_work;
  by_work.repartition.part_size = PartSize::kWork;
  const IncrementalPartitioner count = StreamThrough(stream, by_count);
  const IncrementalPartitioner work = StreamThrough(stream, by_work);
  EXPECT_GT(WorkImbalance(count), WorkImbalance(work) + 0.05) << WorkImbalance(work);
  // The pose counts are what gives: the dense corner's parts hold fewer poses.
  EXPECT_GT(ComputeMetrics(work.CurrentAdjacency(), work.partition()).imbalance,
            ComputeMetrics(count.CurrentAdjacency(), count.partition()).imbalance);
}

// The heaviest part's predicted DGS work over the mean, on a pose graph of `dimension`.
double FactorWorkImbalance(const IncrementalPartitioner& p, int dimension = 3) {
  const std::vector<double> work = PartFactorWork(
      p.CurrentAdjacency(), p.partition().labels(), p.partition().num_parts(), true, dimension);
  double total = 0.0;
  for (double w : work) total += w;
  return *std::max_element(work.begin(), work.end()) * static_cast<double>(work.size()) / total;
}

TEST(IncrementalPartitionerTest, FactorBalanceEvensThePredictedDgsWork) {
  // The grid stream with a dense core: keyframes 300–599 also close loops 2, 5 and 9 back.
  Stream stream = GridStream();
  for (VertexIndex v = 300; v < 600; ++v) {
    for (VertexIndex back : {2, 5, 9}) stream.neighbours[v].push_back(v - back);
  }
  IncrementalOptions by_count;
  by_count.growth_trigger = 0.0;  // the last repartition at the last keyframe
  IncrementalOptions by_factor = by_count;
  by_factor.factor_balance.tolerance = 0.03;
  const IncrementalPartitioner count = StreamThrough(stream, by_count);
  const IncrementalPartitioner factor = StreamThrough(stream, by_factor);
  EXPECT_GT(FactorWorkImbalance(count), FactorWorkImbalance(factor) + 0.03)
      << FactorWorkImbalance(factor) << " " << FactorWorkImbalance(count);
  EXPECT_EQ(factor.statistics().repartitions, count.statistics().repartitions);
  // Once the parts average 200 poses (the repartitions at 800, 850, …, 1000 keyframes), the
  // repartitions balance each part's work density instead of the count.
  EXPECT_EQ(factor.statistics().repartitions, 20u);
  EXPECT_GE(factor.statistics().density_weighted_repartitions, 3u);
  EXPECT_LE(factor.statistics().density_weighted_repartitions, 5u);
  EXPECT_EQ(count.statistics().density_weighted_repartitions, 0u);
  // No part grew past the size cap, 1.15 × n/k.
  const std::span<const std::size_t> sizes = factor.partition().sizes();
  EXPECT_LE(static_cast<double>(*std::max_element(sizes.begin(), sizes.end())),
            by_factor.factor_balance.max_size_imbalance * 1000.0 / 4.0);
}

TEST(IncrementalPartitionerTest, TheFactorBalanceWeighsA2dGraphsWorkAs2d) {
  // The dense-core grid stream, balanced as a 3D and as a 2D pose graph.
  Stream stream = GridStream();
  for (VertexIndex v = 300; v < 600; ++v) {
    for (VertexIndex back : {2, 5, 9}) stream.neighbours[v].push_back(v - back);
  }
  IncrementalOptions as_3d;
  as_3d.growth_trigger = 0.0;
  as_3d.factor_balance.tolerance = 0.03;
  IncrementalOptions as_2d = as_3d;
  as_2d.repartition.dimension = 2;
  const IncrementalPartitioner balanced_3d = StreamThrough(stream, as_3d);
  const IncrementalPartitioner balanced_2d = StreamThrough(stream, as_2d);
  // Each ends within the tolerance under its own dimension's weights, by different moves.
  EXPECT_LE(FactorWorkImbalance(balanced_3d, 3), 1.03);
  EXPECT_LE(FactorWorkImbalance(balanced_2d, 2), 1.03);
  EXPECT_NE(std::vector<PartId>(balanced_2d.partition().labels().begin(),
                                balanced_2d.partition().labels().end()),
            std::vector<PartId>(balanced_3d.partition().labels().begin(),
                                balanced_3d.partition().labels().end()));
}

TEST(IncrementalPartitionerTest, FactorRefinementsKeepTheBalanceBetweenRepartitions) {
  // The dense-core grid stream, cut 30 keyframes after its last repartition (at 950).
  Stream stream = GridStream();
  for (VertexIndex v = 300; v < 600; ++v) {
    for (VertexIndex back : {2, 5, 9}) stream.neighbours[v].push_back(v - back);
  }
  stream.neighbours.resize(980);
  IncrementalOptions options;
  options.growth_trigger = 0.0;  // a repartition every 50 keyframes
  options.factor_balance.tolerance = 0.03;
  options.factor_refine_interval = 0;
  const IncrementalPartitioner after_repartitions_only = StreamThrough(stream, options);
  options.factor_refine_interval = 5;
  const IncrementalPartitioner refined = StreamThrough(stream, options);
  // At every fifth keyframe from the first repartition's (50) on, 55, 60, …, 980, but for the
  // 18 where a repartition (100, 150, …, 950) balanced the parts already.
  EXPECT_EQ(refined.statistics().repartitions, 19u);
  EXPECT_EQ(refined.statistics().factor_refinements, (980u - 55u) / 5u + 1u - 18u);
  EXPECT_GT(refined.statistics().refinement_migrations, 0u);
  EXPECT_EQ(after_repartitions_only.statistics().factor_refinements, 0u);
  EXPECT_EQ(after_repartitions_only.statistics().refinement_migrations, 0u);
  // FENNEL's 30 placements since the last repartition drifted the balance; the refinement at the
  // last keyframe evened it again.
  ASSERT_GT(FactorWorkImbalance(after_repartitions_only), 1.03);
  EXPECT_LT(FactorWorkImbalance(refined), FactorWorkImbalance(after_repartitions_only));
  // Without the factor balance there is nothing to refine.
  options.factor_balance.tolerance = 0.0;
  EXPECT_EQ(StreamThrough(stream, options).statistics().factor_refinements, 0u);
}

TEST(IncrementalPartitionerTest, TheTimeFeedbackMovesPosesOutOfAPartMeasuredSlow) {
  // The dense-core grid stream, its last repartition at 950 keyframes; two partitioners alike
  // but for the feedback, through 975 keyframes.
  Stream stream = GridStream();
  for (VertexIndex v = 300; v < 600; ++v) {
    for (VertexIndex back : {2, 5, 9}) stream.neighbours[v].push_back(v - back);
  }
  IncrementalOptions options;
  options.num_parts = stream.robots;
  options.growth_trigger = 0.0;
  options.factor_balance.tolerance = 0.03;
  IncrementalPartitioner plain(options);
  options.time_feedback = true;
  IncrementalPartitioner learning(options);
  const auto add = [&](VertexIndex from, VertexIndex to) {
    for (VertexIndex v = from; v < to; ++v) {
      plain.AddKeyframe(v % stream.robots, stream.neighbours[v]);
      learning.AddKeyframe(v % stream.robots, stream.neighbours[v]);
    }
  };
  add(0, 975);
  ASSERT_TRUE(std::equal(plain.partition().labels().begin(),
                         plain.partition().labels().end(),
                         learning.partition().labels().begin()));
  // A solve where robot 0 took 40 % more than its predicted share, the others their share.
  std::vector<double> seconds =
      PartFactorWork(learning.CurrentAdjacency(), learning.partition().labels(), stream.robots);
  for (double& s : seconds) s *= 1e-9;
  seconds[0] *= 1.4;
  ASSERT_TRUE(learning.ObserveDgsTimes(seconds).ok());
  // The refinement at 980 keyframes gives part 0 less to do.
  add(975, 980);
  EXPECT_LT(learning.partition().size(0), plain.partition().size(0));
  EXPECT_GT(learning.statistics().refinement_migrations, plain.statistics().refinement_migrations);

  // Times the partitioner cannot use are refused.
  const Status unasked = plain.ObserveDgsTimes(seconds);
  EXPECT_EQ(unasked.code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(unasked.message().find("without time_feedback"), std::string::npos)
      << unasked.message();
  const Status short_list = learning.ObserveDgsTimes(std::span(seconds).first(3));
  EXPECT_NE(short_list.message().find("3 robot times for a swarm of 4 robots"), std::string::npos)
      << short_list.message();
  seconds[2] = -1.0;
  EXPECT_NE(learning.ObserveDgsTimes(seconds).message().find("robot 2: its time -1 s"),
            std::string::npos);
  // The feedback corrects the factor balance, and needs it.
  options.factor_balance.tolerance = 0.0;
  EXPECT_NE(options.Validate().message().find("needs the factor balance"), std::string::npos);
}

TEST(IncrementalPartitionerTest, GrowthTriggerRepartitionsEarlyWhileTheGraphIsSmall) {
  const Stream stream = GridStream();
  IncrementalOptions options = IncrementalOptions::PaperRule(PartitionMethod::kProposed);
  options.num_parts = 4;
  options.growth_trigger = 0.1;
  IncrementalPartitioner p(options);
  std::vector<std::size_t> repartitioned_at;
  for (VertexIndex v = 0; v < stream.neighbours.size(); ++v) {
    const std::size_t before = p.statistics().repartitions;
    p.AddKeyframe(v % 4, stream.neighbours[v]);
    if (p.statistics().repartitions > before) repartitioned_at.push_back(v + 1);
  }
  // First at 4 keyframes (at least num_parts), then after 10 % growth, never more than dn apart.
  ASSERT_GE(repartitioned_at.size(), 3u);
  EXPECT_EQ(repartitioned_at[0], 4u);
  for (std::size_t i = 1; i < repartitioned_at.size(); ++i) {
    const double previous = static_cast<double>(repartitioned_at[i - 1]);
    const auto expected = std::min<std::size_t>(
        100, std::max<std::size_t>(4, static_cast<std::size_t>(std::ceil(0.1 * previous))));
    EXPECT_EQ(repartitioned_at[i] - repartitioned_at[i - 1], expected) << "after " << previous;
  }
  EXPECT_GT(p.statistics().repartitions, 10u);
}

TEST(IncrementalPartitionerTest, CurrentSizeCapacityKeepsEveryPartNearTheMean) {
  const Stream stream = GridStream();
  IncrementalOptions options = IncrementalOptions::PaperRule(PartitionMethod::kProposed);
  options.num_parts = 4;
  options.repartition_interval = 1000000;
  options.fennel.capacity_from_current_size = true;
  IncrementalPartitioner p(options);
  for (VertexIndex v = 0; v < stream.neighbours.size(); ++v) {
    p.AddKeyframe(0, stream.neighbours[v]);
    const auto sizes = p.partition().sizes();
    const double limit = std::ceil(1.1 * (v + 1) / 4.0 - 1e-9);
    ASSERT_LE(static_cast<double>(*std::max_element(sizes.begin(), sizes.end())), limit)
        << "keyframe " << v;
  }
}

TEST(IncrementalPartitionerTest, DefaultRuleKeepsTheImbalanceLowerThanThePapersRule) {
  // One robot makes everything, so only the partitioner spreads the keyframes.
  const Stream stream = GridStream();
  const auto worst_imbalance_after_200 = [&](IncrementalOptions options) {
    options.num_parts = 4;
    IncrementalPartitioner p(options);
    double worst = 0.0;
    for (VertexIndex v = 0; v < stream.neighbours.size(); ++v) {
      p.AddKeyframe(0, stream.neighbours[v]);
      if (v >= 200)
        worst = std::max(worst, ComputeMetrics(p.CurrentAdjacency(), p.partition()).imbalance);
    }
    return worst;
  };
  const double ours = worst_imbalance_after_200(IncrementalOptions{});
  const double paper =
      worst_imbalance_after_200(IncrementalOptions::PaperRule(PartitionMethod::kProposed));
  EXPECT_LE(ours, 1.10);
  EXPECT_LT(ours, paper);
}

TEST(IncrementalPartitionerTest, PaperRuleIsThePapersFixedInterval) {
  const IncrementalOptions paper = IncrementalOptions::PaperRule(PartitionMethod::kNoFennel);
  EXPECT_EQ(paper.method, PartitionMethod::kNoFennel);
  EXPECT_EQ(paper.repartition_interval, 100u);
  EXPECT_EQ(paper.growth_trigger, 0.0);
  EXPECT_EQ(paper.fennel.nu, 1.1);
  EXPECT_FALSE(paper.fennel.capacity_from_current_size);
  EXPECT_EQ(paper.fennel.max_imbalance, 0.0);
  EXPECT_EQ(paper.repartition.backend, RepartitionBackend::kScotch);
  EXPECT_TRUE(paper.Validate().ok());
}

TEST(IncrementalPartitionerTest, OptionsAreValidated) {
  EXPECT_TRUE(IncrementalOptions{}.Validate().ok());
  IncrementalOptions options;
  options.num_parts = 0;
  EXPECT_FALSE(options.Validate().ok());
  options = {};
  options.repartition_interval = 0;
  EXPECT_FALSE(options.Validate().ok());
  options = {};
  options.growth_trigger = -1.0;
  EXPECT_FALSE(options.Validate().ok());
  options = {};
  options.factor_balance.tolerance = 2.0;
  EXPECT_FALSE(options.Validate().ok());
  // Two ways of saying what a part's size is: refused, naming both.
  options = {};
  options.factor_balance.tolerance = 0.03;
  options.repartition.part_size = PartSize::kWork;
  const Status both = options.Validate();
  EXPECT_NE(both.message().find("factor balance"), std::string::npos) << both.message();
  EXPECT_NE(both.message().find("part_size work"), std::string::npos) << both.message();
  for (const std::string& name : PartitionMethodNames()) {
    PartitionMethod method;
    ASSERT_TRUE(FromString(name, &method));
    EXPECT_EQ(ToString(method), name);
  }
}

}  // namespace
}  // namespace bdpgo::partition

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include <gtest/gtest.h>

#include <bdpgo/io/generators.hpp>
#include <bdpgo/partition/metrics.hpp>
#include <bdpgo/partition/repartitioner.hpp>
#include <bdpgo/partition/work.hpp>

#include "testing/testing.hpp"

namespace bdpgo::partition {
namespace {

Adjacency GridAdjacency(int side) {
  io::Grid3dOptions options;
  options.side = side;
  return BuildAdjacency(testing::ValueOrDie(io::GenerateGrid3d(options)).noisy);
}

// A stale input like the one BDPGO sees: a good partition of the first 90 %, the last 10 % dumped
// into part 0.
std::vector<PartId> StaleLabels(const Adjacency& graph, std::size_t k) {
  RepartitionOptions options;
  options.backend = RepartitionBackend::kMetis;
  const std::size_t n = graph.num_vertices();
  std::vector<PartId> labels =
      CreateRepartitioner(options)->Repartition(graph, std::vector<PartId>(n, kNoPart), k).labels;
  for (std::size_t v = n - n / 10; v < n; ++v) labels[v] = 0;
  return labels;
}

// A 10³ grid whose first 300 vertices also have loop closures to the vertices 2 and 5 later: their
// degrees, and so their work, are about twice the others'.
Adjacency SkewedGridAdjacency() {
  io::Grid3dOptions options;
  options.side = 10;
  PoseGraph<3> graph = testing::ValueOrDie(io::GenerateGrid3d(options)).noisy;
  for (VertexIndex v = 0; v + 5 < 300; ++v) {
    for (VertexIndex w : {v + 2, v + 5}) {
      Edge<3> loop_closure;
      loop_closure.from = v;
      loop_closure.to = w;
      EXPECT_TRUE(graph.AddEdge(loop_closure).ok());
    }
  }
  return BuildAdjacency(graph);
}

// The heaviest part's sum of `weights` over the mean: the quantity a weight tolerance bounds.
double HeaviestWeightOverMean(const std::vector<std::uint32_t>& weights,
                              const std::vector<PartId>& labels,
                              std::size_t k) {
  const std::vector<double> parts = PartWork(weights, labels, k);
  const double total = std::accumulate(parts.begin(), parts.end(), 0.0);
  return *std::max_element(parts.begin(), parts.end()) / (total / static_cast<double>(k));
}

// The same for the solvers' work (work.hpp), which the work tolerance bounds.
double HeaviestWorkOverMean(const Adjacency& graph,
                            const std::vector<PartId>& labels,
                            std::size_t k) {
  return HeaviestWeightOverMean(WorkWeights(graph, kAsappWorkPerPose3d), labels, k);
}

double MaxPartOverAverage(const std::vector<PartId>& labels, std::size_t k) {
  std::vector<std::size_t> sizes(k, 0);
  for (PartId p : labels) ++sizes[p];
  return static_cast<double>(*std::max_element(sizes.begin(), sizes.end())) /
         (static_cast<double>(labels.size()) / static_cast<double>(k));
}

class RepartitionerTest : public ::testing::TestWithParam<RepartitionBackend> {
 protected:
  std::unique_ptr<Repartitioner> Make(double em = 0.01) {
    RepartitionOptions options;
    options.backend = GetParam();
    options.migration_cost = em;
    return CreateRepartitioner(options);
  }
};

TEST_P(RepartitionerTest, EmptyGraphGivesNoLabels) {
  const RepartitionResult r = Make()->Repartition(BuildAdjacency(PoseGraph<2>()), {}, 10);
  EXPECT_TRUE(r.labels.empty());
}

TEST_P(RepartitionerTest, OnePartLabelsEverythingZero) {
  const Adjacency graph = GridAdjacency(4);
  const RepartitionResult r = Make()->Repartition(graph, std::vector<PartId>(64, 3), 1);
  EXPECT_EQ(r.labels, std::vector<PartId>(64, 0));
}

TEST_P(RepartitionerTest, FewerVerticesThanPartsGivesOneVertexPerPart) {
  io::ManhattanOptions options;
  options.poses = 6;
  const Adjacency graph = BuildAdjacency(testing::ValueOrDie(io::GenerateManhattan(options)).noisy);
  const std::vector<PartId> old = {7, 7, 2, kNoPart, 12, 1};
  const RepartitionResult r = Make()->Repartition(graph, old, 10);
  ASSERT_EQ(r.labels.size(), 6u);
  std::vector<PartId> sorted = r.labels;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) << "distinct parts";
  EXPECT_TRUE(std::all_of(sorted.begin(), sorted.end(), [](PartId p) { return p < 10; }));
  EXPECT_EQ(r.labels[0], 7u);  // kept its old part
  EXPECT_EQ(r.labels[2], 2u);
}

TEST_P(RepartitionerTest, DisconnectedInputAndStaleLabelsAreHandled) {
  // Two grids side by side with no edge between them; old labels include parts ≥ k.
  const Adjacency one = GridAdjacency(5);
  Adjacency two = one;
  const auto n = static_cast<std::uint32_t>(one.num_vertices());
  for (std::size_t k = 1; k < one.offsets.size(); ++k)
    two.offsets.push_back(one.offsets[k] + one.offsets.back());
  for (VertexIndex t : one.targets) two.targets.push_back(t + n);
  std::vector<PartId> old(2 * n, 15);  // a robot that left: labels ≥ k
  const RepartitionResult r = Make()->Repartition(two, old, 4);
  ASSERT_EQ(r.labels.size(), 2u * n);
  EXPECT_LE(MaxPartOverAverage(r.labels, 4), 1.03 + 1e-9);
  EXPECT_EQ(r.migrated, 0u);  // no vertex had a valid old part
}

TEST_P(RepartitionerTest, IdenticalCallsGiveIdenticalLabels) {
  const Adjacency graph = GridAdjacency(8);
  const std::vector<PartId> old = StaleLabels(graph, 10);
  auto repartitioner = Make();
  const RepartitionResult a = repartitioner->Repartition(graph, old, 10);
  const RepartitionResult b = repartitioner->Repartition(graph, old, 10);
  const RepartitionResult c = Make()->Repartition(graph, old, 10);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.labels, c.labels);
}

TEST_P(RepartitionerTest, BalanceToleranceHoldsAndTheCutImproves) {
  const Adjacency graph = GridAdjacency(10);
  const std::vector<PartId> old = StaleLabels(graph, 10);
  const RepartitionResult r = Make()->Repartition(graph, old, 10);
  EXPECT_NE(r.backend, "kept");
  EXPECT_LE(MaxPartOverAverage(r.labels, 10), 1.03 + 1e-9);
  EXPECT_GT(MaxPartOverAverage(old, 10), 1.5);  // the input was far from balanced
  EXPECT_EQ(r.cut_pairs, ComputeMetrics(graph, Partition(10, r.labels)).cut_pairs);
  EXPECT_EQ(r.migrated, Partition(10, r.labels).CountMigrations(Partition(10, old)));
}

TEST_P(RepartitionerTest, InputsWithFewOrNoOldPartsArePartitionedByTheBackendItself) {
  // Scotch 7.0.3's graphRepart crashes when most vertices have no old part; the wrapper must not.
  const Adjacency graph = GridAdjacency(8);
  const std::size_t n = graph.num_vertices();
  std::vector<PartId> old(n, kNoPart);
  const RepartitionResult none = Make()->Repartition(graph, old, 10);
  for (std::size_t v = 0; v < n / 20; ++v) old[v] = static_cast<PartId>(v % 10);
  const RepartitionResult few = Make()->Repartition(graph, old, 10);
  for (const RepartitionResult* r : {&none, &few}) {
    EXPECT_EQ(r->backend, std::string(ToString(GetParam())));  // no fallback was needed
    EXPECT_LE(MaxPartOverAverage(r->labels, 10), 1.03 + 1e-9);
  }
  EXPECT_EQ(none.migrated, 0u);
}

TEST_P(RepartitionerTest, APartWithoutOldVerticesIsFilled) {
  // A robot joining the swarm brings an empty part. Scotch 7.0.3's graphRepart crashes on
  // inputs like this one (a path folded into rows of 30 with rungs between the rows; four full
  // parts and an empty fifth), so its wrapper defers to METIS.
  constexpr std::size_t kColumns = 30;
  constexpr std::size_t n = 822;
  Adjacency graph;
  graph.offsets.push_back(0);
  for (std::size_t v = 0; v < n; ++v) {
    for (std::size_t w : {v - kColumns, v - 1, v + 1, v + kColumns}) {
      if (w < n) graph.targets.push_back(static_cast<VertexIndex>(w));
    }
    graph.offsets.push_back(static_cast<std::uint32_t>(graph.targets.size()));
  }
  std::vector<PartId> old(n, kNoPart);
  for (std::size_t v = 0; v < 800; ++v) old[v] = static_cast<PartId>(v / 200);
  const RepartitionResult r = Make()->Repartition(graph, old, 5);
  EXPECT_LE(MaxPartOverAverage(r.labels, 5), 1.03 + 1e-9);
  EXPECT_GT(std::count(r.labels.begin(), r.labels.end(), PartId{4}), 0);
  if (GetParam() == RepartitionBackend::kScotch) {
    EXPECT_EQ(r.backend, "metis");
  }
}

INSTANTIATE_TEST_SUITE_P(Backends,
                         RepartitionerTest,
                         ::testing::Values(RepartitionBackend::kScotch,
                                           RepartitionBackend::kMetis,
                                           RepartitionBackend::kUraPick),
                         [](const ::testing::TestParamInfo<RepartitionBackend>& param_info) {
                           std::string name = ToString(param_info.param);
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// The skewed grid and its stale labels, repartitioned into 10 parts by a backend.
struct SkewedGridRepartition {
  Adjacency graph = SkewedGridAdjacency();
  std::vector<PartId> old = StaleLabels(graph, 10);

  [[nodiscard]] RepartitionResult Run(RepartitionOptions options,
                                      RepartitionBackend backend) const {
    options.backend = backend;
    return CreateRepartitioner(options)->Repartition(graph, old, 10);
  }
};

TEST_P(RepartitionerTest, WorkToleranceBalancesTheWorkAsWellAsTheCount) {
  const SkewedGridRepartition skewed;
  const Adjacency& graph = skewed.graph;
  const RepartitionResult by_count = skewed.Run({}, GetParam());
  const RepartitionResult by_work = skewed.Run({.work_tolerance = 0.05}, GetParam());
  EXPECT_NE(by_work.backend, "kept");
  // Balancing the count alone leaves the dense corner's parts with more work.
  const double count_only = HeaviestWorkOverMean(graph, by_count.labels, 10);
  EXPECT_GT(count_only, 1.10);
  // Both constraints hold (a pose's work is below 0.5 % of a part's here), and the metric
  // (heaviest over lightest) falls too.
  EXPECT_LE(HeaviestWorkOverMean(graph, by_work.labels, 10), 1.05 + 1e-9) << count_only;
  EXPECT_LT(ComputeMetrics(graph, Partition(10, by_work.labels)).work_imbalance,
            ComputeMetrics(graph, Partition(10, by_count.labels)).work_imbalance);
  EXPECT_LE(MaxPartOverAverage(by_work.labels, 10), 1.03);
}

TEST_P(RepartitionerTest, WorkSizedPartsBalanceTheWorkAndLeaveTheCountsFree) {
  const SkewedGridRepartition skewed;
  const Adjacency& graph = skewed.graph;
  const RepartitionResult by_count = skewed.Run({}, GetParam());
  const RepartitionResult by_work = skewed.Run({.part_size = PartSize::kWork}, GetParam());
  EXPECT_NE(by_work.backend, "kept");
  EXPECT_GT(HeaviestWorkOverMean(graph, by_count.labels, 10), 1.10);
  // The tolerance bounds the work now (a pose's work is below 0.5 % of a part's here).
  EXPECT_LE(HeaviestWorkOverMean(graph, by_work.labels, 10), 1.03 + 1e-9);
  // The dense corner's parts hold fewer poses: the counts differ by more than the 3 % a
  // pose-count balance allows, within the guard of kWorkSizedCountTolerance.
  const double largest = MaxPartOverAverage(by_work.labels, 10);
  EXPECT_GT(largest, 1.03);
  EXPECT_LE(largest, 1.0 + kWorkSizedCountTolerance + 1e-9);
  // One constraint, not two: the cut stays near the pose-count balance's, below the cut of the
  // two constraints of work_tolerance.
  const RepartitionResult by_both = skewed.Run({.work_tolerance = 0.03}, GetParam());
  EXPECT_LE(by_work.cut_pairs, by_both.cut_pairs);
}

// Weights `heavy` on the first 300 vertices, `light` on the others.
std::vector<std::uint32_t> SteppedWeights(std::size_t n, std::uint32_t heavy, std::uint32_t light) {
  std::vector<std::uint32_t> weights(n, light);
  std::fill(weights.begin(), weights.begin() + 300, heavy);
  return weights;
}

TEST_P(RepartitionerTest, WeightedBalanceEvensTheCallersWeightsInsteadOfTheCount) {
  const Adjacency graph = GridAdjacency(10);
  const std::vector<PartId> old = StaleLabels(graph, 10);
  const std::vector<std::uint32_t> weights = SteppedWeights(graph.num_vertices(), 5, 4);
  RepartitionOptions options;
  options.backend = GetParam();
  const RepartitionResult by_count = CreateRepartitioner(options)->Repartition(graph, old, 10);
  EXPECT_GT(HeaviestWeightOverMean(weights, by_count.labels, 10), 1.05);
  const std::optional<RepartitionResult> weighted = CreateRepartitioner(options)->Repartition(
      graph, old, 10, {.weights = weights, .tolerance = 0.03, .count_tolerance = 0.15});
  ASSERT_TRUE(weighted.has_value());
  EXPECT_LE(HeaviestWeightOverMean(weights, weighted->labels, 10), 1.03 + 1e-9);
  // The heavy vertices' parts are smaller: the counts differ by more than the options' 3 %, and
  // by no more than the balance's 15 %.
  const double largest = MaxPartOverAverage(weighted->labels, 10);
  EXPECT_GT(largest, 1.03);
  EXPECT_LE(largest, 1.15 + 1e-9);
  EXPECT_EQ(weighted->migrated,
            Partition(10, weighted->labels).CountMigrations(Partition(10, old)));
}

TEST(WorkTest, AnAsappPoseWeighsItsDimensionsWorkPlusTwoPerNeighbour) {
  EXPECT_EQ(WorkPerPose(WorkModel::kAsapp, 3), 7u);
  EXPECT_EQ(WorkPerPose(WorkModel::kAsapp, 2), 13u);
  const Adjacency graph = GridAdjacency(2);  // a cube: every corner has 3 neighbours
  for (int dimension : {2, 3}) {
    const std::uint32_t per_pose = WorkPerPose(WorkModel::kAsapp, dimension);
    const std::vector<std::uint32_t> work = WorkWeights(graph, per_pose);
    ASSERT_EQ(work.size(), 8u);
    for (std::uint32_t w : work) EXPECT_EQ(w, per_pose + 2u * 3u) << dimension;
  }
  EXPECT_EQ(VertexWork(0, 5), 5u);
}

TEST(WorkTest, ADgsPoseWeighsLittleMoreThanItsEdgeEndsInEveryDimension) {
  for (int dimension : {2, 3}) {
    EXPECT_EQ(WorkPerPose(WorkModel::kDgs, dimension), 1u) << dimension;
    EXPECT_LT(WorkPerPose(WorkModel::kDgs, dimension), WorkPerPose(WorkModel::kAsapp, dimension));
  }
  EXPECT_EQ(VertexWork(3, WorkPerPose(WorkModel::kDgs, 3)), 7u);
  EXPECT_STREQ(ToString(WorkModel::kDgs), "dgs");
  EXPECT_STREQ(ToString(WorkModel::kAsapp), "asapp");
}

TEST(WorkTest, APosesWorkFollowsTheModelAndTheDimension) {
  RepartitionOptions options;
  options.dimension = 4;
  EXPECT_NE(options.Validate().message().find("dimension = 4 must be 2 or 3"), std::string::npos);
  options.dimension = 2;
  options.work_model = WorkModel::kAsapp;
  EXPECT_EQ(options.PoseWork(), 13u);
  options.work_model = WorkModel::kDgs;
  EXPECT_EQ(options.PoseWork(), 1u);
}

TEST(ScotchRepartitionerTest, MigrationsFallAsTheMigrationCostRises) {
  const Adjacency graph = GridAdjacency(12);
  const std::vector<PartId> old = StaleLabels(graph, 10);
  std::vector<double> migrated;
  for (double em : {0.01, 0.1, 1.0}) {
    double total = 0.0;
    for (std::uint64_t seed : {1, 2, 3}) {
      RepartitionOptions options;
      options.migration_cost = em;
      options.seed = seed;
      const RepartitionResult r = CreateRepartitioner(options)->Repartition(graph, old, 10);
      EXPECT_EQ(r.backend, "scotch") << "em " << em << " seed " << seed;
      total += static_cast<double>(r.migrated);
    }
    migrated.push_back(total / 3.0);
  }
  EXPECT_LE(migrated[1], migrated[0]);
  EXPECT_LT(migrated[2], migrated[0]);
}

TEST(RepartitionOptionsTest, DefaultsAreValidAndRangesAreNamed) {
  EXPECT_TRUE(RepartitionOptions{}.Validate().ok());
  RepartitionOptions options;
  options.migration_cost = 0.004;
  EXPECT_NE(options.Validate().message().find("migration_cost"), std::string::npos);
  options = {};
  options.imbalance_tolerance = -0.1;
  EXPECT_NE(options.Validate().message().find("imbalance_tolerance"), std::string::npos);
  options = {};
  options.work_tolerance = 1.5;
  EXPECT_NE(options.Validate().message().find("work_tolerance"), std::string::npos);
  // The work as the part size and as a second constraint at once is refused, by name.
  options = {};
  options.part_size = PartSize::kWork;
  EXPECT_TRUE(options.Validate().ok());
  options.work_tolerance = 0.02;
  const Status both = options.Validate();
  EXPECT_NE(both.message().find("work_tolerance"), std::string::npos) << both.message();
  EXPECT_NE(both.message().find("part_size work"), std::string::npos) << both.message();
  for (const std::string& name : RepartitionBackendNames()) {
    RepartitionBackend backend;
    ASSERT_TRUE(FromString(name, &backend));
    EXPECT_EQ(ToString(backend), name);
  }
  for (const std::string& name : PartSizeNames()) {
    PartSize size;
    ASSERT_TRUE(FromString(name, &size));
    EXPECT_EQ(ToString(size), name);
  }
}

}  // namespace
}  // namespace bdpgo::partition

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/core/enum_names.hpp>
#include <bdpgo/partition/incremental_partitioner.hpp>
#include <bdpgo/partition/work.hpp>

namespace bdpgo::partition {
namespace {

constexpr EnumNames<PartitionMethod, 4> kMethodNames = {{
    {PartitionMethod::kBaseline, "baseline"},
    {PartitionMethod::kNoFennel, "nofennel"},
    {PartitionMethod::kProposed, "proposed"},
    {PartitionMethod::kMetis, "metis"},
}};

// A pose's weight in a density-weighted repartition when its part's predicted work per pose is
// the graph's mean; integers for METIS and Scotch, fine enough that densities 2 % apart differ.
constexpr double kDensityWeightScale = 64.0;
// The density-weighted repartition waits until parts average this many poses: in smaller parts a
// part's work density says more about its shape (its pieces, its boundary) than about the fill
// of its region, and on Intel (parts under 125 poses) those repartitions left more pieces per
// part and a slower DGS (docs/partition.md). The refinements between repartitions run at every
// size.
constexpr std::size_t kDensityRepartitionMinPartSize = 200;

RepartitionOptions RepartitionOptionsFor(const IncrementalOptions& options) {
  RepartitionOptions repartition = options.repartition;
  if (options.method == PartitionMethod::kMetis) repartition.backend = RepartitionBackend::kMetis;
  return repartition;
}

}  // namespace

const char* ToString(PartitionMethod method) { return NameOf(kMethodNames, method); }
bool FromString(std::string_view name, PartitionMethod* method) {
  return ValueOf(kMethodNames, name, method);
}
std::vector<std::string> PartitionMethodNames() { return AllNames(kMethodNames); }

IncrementalOptions IncrementalOptions::PaperRule(PartitionMethod method) {
  IncrementalOptions options;
  options.method = method;
  options.repartition_interval = 100;
  options.growth_trigger = 0.0;
  options.fennel = FennelOptions{};
  options.repartition.backend = RepartitionBackend::kScotch;
  return options;
}

Status IncrementalOptions::Validate() const {
  if (num_parts < 1 || num_parts > KeyframeId::kMaxRobot + 1) {
    return Status::InvalidArgument(fmt::format("num_parts = {} must be in [1, 256]", num_parts));
  }
  if (repartition_interval < 1) return Status::InvalidArgument("repartition_interval must be >= 1");
  if (!(growth_trigger >= 0.0 && growth_trigger <= 10.0)) {
    return Status::InvalidArgument(
        fmt::format("growth_trigger = {:g} must be in [0, 10]", growth_trigger));
  }
  BDPGO_RETURN_IF_ERROR(fennel.Validate());
  BDPGO_RETURN_IF_ERROR(factor_balance.Validate());
  if (time_feedback && factor_balance.tolerance == 0.0) {
    return Status::InvalidArgument(
        "the time feedback corrects the factor balance's prediction; it needs the factor balance");
  }
  if (factor_balance.tolerance > 0.0 && repartition.part_size == PartSize::kWork) {
    return Status::InvalidArgument(
        "the factor balance and part_size work both say what a part's size is; choose one");
  }
  return repartition.Validate();
}

IncrementalPartitioner::IncrementalPartitioner(const IncrementalOptions& options)
    : options_(options),
      partition_(options.num_parts, 0),
      fennel_(options.num_parts, options.fennel),
      repartitioner_(CreateRepartitioner(RepartitionOptionsFor(options))),
      part_work_(options.num_parts, 0.0) {
  BDPGO_ASSERT(options.Validate().ok(), "validate IncrementalOptions first");
}

void IncrementalPartitioner::AddKeyframe(RobotId robot, std::span<const VertexIndex> neighbours) {
  BDPGO_ASSERT(robot < options_.num_parts, "robot out of range");
  const auto v = static_cast<VertexIndex>(neighbours_.size());
  neighbours_.emplace_back();
  Link(v, neighbours);
  statistics_.edges += neighbours.size();
  ++statistics_.keyframes;

  const Stopwatch placement;
  partition_.AddVertex();
  const PartId part = Place(robot, v);
  partition_.Assign(v, part);
  part_work_[part] += VertexWork(neighbours_[v].size(), options_.repartition.PoseWork());
  statistics_.placement_time_s += placement.ElapsedSeconds();

  if (options_.method == PartitionMethod::kBaseline) return;
  ++since_repartition_;
  if (RepartitionDue()) {
    Repartition();
  } else if (RefinementDue()) {
    RefineFactorWork();
  }
}

void IncrementalPartitioner::Link(VertexIndex v, std::span<const VertexIndex> neighbours) {
  auto& mine = neighbours_[v];
  for (VertexIndex w : neighbours) {
    BDPGO_ASSERT(w <= v, "edges arrive with their later keyframe");
    if (w == v) continue;
    const auto at = std::lower_bound(mine.begin(), mine.end(), w);
    if (at != mine.end() && *at == w) continue;
    mine.insert(at, w);
    neighbours_[w].push_back(v);  // v is the newest vertex: the list stays sorted
    part_work_[partition_.part(w)] += static_cast<double>(kWorkPerEdgeEnd);
  }
}

bool IncrementalPartitioner::RepartitionDue() const {
  const bool interval_reached = since_repartition_ >= options_.repartition_interval;
  const bool grown =
      options_.growth_trigger > 0.0 && since_repartition_ >= options_.num_parts &&
      static_cast<double>(since_repartition_) >=
          options_.growth_trigger * static_cast<double>(statistics_.keyframes - since_repartition_);
  return interval_reached || grown;
}

bool IncrementalPartitioner::RefinementDue() const {
  return options_.factor_balance.tolerance > 0.0 && options_.factor_refine_interval > 0 &&
         repartitioned_ && statistics_.keyframes % options_.factor_refine_interval == 0;
}

bool IncrementalPartitioner::PartsLargeEnough(std::size_t vertices) const {
  return vertices >= kDensityRepartitionMinPartSize * options_.num_parts;
}

Status IncrementalPartitioner::ObserveDgsTimes(std::span<const double> seconds_by_part) {
  if (!options_.time_feedback) {
    return Status::FailedPrecondition(
        "robot times were given to a partitioner without time_feedback");
  }
  if (seconds_by_part.size() != options_.num_parts) {
    return Status::InvalidArgument(fmt::format(
        "{} robot times for a swarm of {} robots", seconds_by_part.size(), options_.num_parts));
  }
  return measured_scales_.Observe(CurrentAdjacency(),
                                  partition_.labels(),
                                  seconds_by_part,
                                  options_.factor_balance.flagged_pose_stage,
                                  options_.repartition.dimension);
}

std::vector<double> IncrementalPartitioner::BalanceFactors(const Adjacency& adjacency,
                                                           std::vector<PartId>* labels) const {
  const std::vector<double> scales = options_.time_feedback
                                         ? measured_scales_.PartScales(*labels, options_.num_parts)
                                         : std::vector<double>();
  return BalanceFactorWork(adjacency,
                           labels,
                           options_.num_parts,
                           options_.factor_balance,
                           options_.repartition.dimension,
                           scales)
      .part_work;
}

void IncrementalPartitioner::RefineFactorWork() {
  const Stopwatch watch;
  const Adjacency adjacency = CurrentAdjacency();
  std::vector<PartId> labels(partition_.labels().begin(), partition_.labels().end());
  const std::vector<double> predicted_work = BalanceFactors(adjacency, &labels);
  statistics_.refinement_migrations += Adopt(adjacency, std::move(labels), predicted_work);
  ++statistics_.factor_refinements;
  statistics_.refinement_time_s += watch.ElapsedSeconds();
}

std::size_t IncrementalPartitioner::Adopt(const Adjacency& adjacency,
                                          std::vector<PartId> labels,
                                          std::span<const double> predicted_work) {
  const Partition before = std::move(partition_);
  partition_ = Partition(options_.num_parts, std::move(labels));
  if (!predicted_work.empty()) UpdateWorkDensity(predicted_work);
  part_work_ = PartWork(WorkWeights(adjacency, options_.repartition.PoseWork()),
                        partition_.labels(),
                        options_.num_parts);
  return partition_.CountMigrations(before);
}

PartId IncrementalPartitioner::Place(RobotId robot, VertexIndex v) {
  if (options_.method == PartitionMethod::kBaseline ||
      options_.method == PartitionMethod::kNoFennel) {
    return robot;
  }
  const double seen_vertices = static_cast<double>(statistics_.keyframes);
  const double seen_edges = static_cast<double>(statistics_.edges);
  if (!repartitioned_ || fennel_.expected_vertices() < seen_vertices) {
    fennel_.SetExpectedSize(seen_vertices, std::max(seen_edges, fennel_.expected_edges()));
  }
  std::vector<PartId> neighbour_parts;
  neighbour_parts.reserve(neighbours_[v].size());
  for (VertexIndex w : neighbours_[v]) neighbour_parts.push_back(partition_.part(w));
  const std::vector<std::size_t> weighted = FennelSizes();
  return fennel_.Choose(
      neighbour_parts,
      weighted.empty() ? partition_.sizes() : std::span<const std::size_t>(weighted),
      {},
      {.parts = part_work_,
       .vertex = static_cast<double>(
           VertexWork(neighbours_[v].size(), options_.repartition.PoseWork()))});
}

void IncrementalPartitioner::Repartition() {
  const Stopwatch watch;
  const Adjacency adjacency = CurrentAdjacency();
  RepartitionResult result = RepartitionGraph(adjacency);
  std::vector<double> predicted_work;  // by part, with the factor balance
  if (options_.factor_balance.tolerance > 0.0) {
    predicted_work = BalanceFactors(adjacency, &result.labels);
  }
  statistics_.migrations += Adopt(adjacency, std::move(result.labels), predicted_work);
  fennel_.UpdateParameters(statistics_.keyframes, statistics_.edges, options_.repartition_interval);
  statistics_.repartition_time_s += watch.ElapsedSeconds();
  ++statistics_.repartitions;
  since_repartition_ = 0;
  repartitioned_ = true;
}

RepartitionResult IncrementalPartitioner::RepartitionGraph(const Adjacency& adjacency) {
  if (!work_density_.empty() && PartsLargeEnough(adjacency.num_vertices())) {
    const std::vector<std::uint32_t> weights = DensityWeights();
    const WeightedBalance balance{.weights = weights,
                                  .tolerance = options_.factor_balance.tolerance,
                                  .count_tolerance = DensityCountTolerance()};
    std::optional<RepartitionResult> weighted =
        repartitioner_->Repartition(adjacency, partition_.labels(), options_.num_parts, balance);
    if (weighted) {
      ++statistics_.density_weighted_repartitions;
      return *std::move(weighted);
    }
  }
  return repartitioner_->Repartition(adjacency, partition_.labels(), options_.num_parts);
}

double IncrementalPartitioner::DensityCountTolerance() const {
  const double lightest = *std::min_element(work_density_.begin(), work_density_.end());
  const double needed = options_.repartition.imbalance_tolerance + 1.0 / lightest - 1.0;
  return std::min(needed, options_.factor_balance.max_size_imbalance - 1.0);
}

std::vector<std::uint32_t> IncrementalPartitioner::DensityWeights() const {
  std::vector<std::uint32_t> weights;
  weights.reserve(partition_.labels().size());
  for (PartId p : partition_.labels()) {
    BDPGO_ASSERT(p < options_.num_parts, "every keyframe has its part from the moment it arrives");
    weights.push_back(static_cast<std::uint32_t>(
        std::max(1L, std::lround(kDensityWeightScale * work_density_[p]))));
  }
  return weights;
}

void IncrementalPartitioner::UpdateWorkDensity(std::span<const double> part_work) {
  const double total_work = std::accumulate(part_work.begin(), part_work.end(), 0.0);
  const std::span<const std::size_t> sizes = partition_.sizes();
  const auto total_size = static_cast<double>(std::accumulate(sizes.begin(), sizes.end(), 0UL));
  work_density_.assign(options_.num_parts, 1.0);
  if (total_work <= 0.0) return;
  for (PartId p = 0; p < options_.num_parts; ++p) {
    if (sizes[p] > 0) {
      work_density_[p] = part_work[p] / static_cast<double>(sizes[p]) * total_size / total_work;
    }
  }
}

std::vector<std::size_t> IncrementalPartitioner::FennelSizes() const {
  if (!work_density_.empty()) return DensityWeightedSizes();
  if (options_.repartition.part_size == PartSize::kWork) return WorkSizes();
  return {};
}

std::vector<std::size_t> IncrementalPartitioner::WorkSizes() const {
  const double total_work = std::accumulate(part_work_.begin(), part_work_.end(), 0.0);
  const std::span<const std::size_t> counts = partition_.sizes();
  const auto placed = static_cast<double>(std::accumulate(counts.begin(), counts.end(), 0UL));
  if (total_work <= 0.0) return {counts.begin(), counts.end()};
  std::vector<std::size_t> sizes(options_.num_parts);
  for (std::size_t p = 0; p < options_.num_parts; ++p) {
    sizes[p] = static_cast<std::size_t>(std::lround(part_work_[p] / total_work * placed));
  }
  return sizes;
}

std::vector<std::size_t> IncrementalPartitioner::DensityWeightedSizes() const {
  std::vector<std::size_t> sizes(options_.num_parts);
  for (std::size_t p = 0; p < options_.num_parts; ++p) {
    sizes[p] = static_cast<std::size_t>(std::lround(
        static_cast<double>(partition_.size(static_cast<PartId>(p))) * work_density_[p]));
  }
  return sizes;
}

Adjacency IncrementalPartitioner::CurrentAdjacency() const {
  Adjacency adjacency;
  adjacency.offsets.reserve(neighbours_.size() + 1);
  adjacency.offsets.push_back(0);
  adjacency.targets.reserve(2 * statistics_.edges);
  for (const auto& list : neighbours_) {
    adjacency.targets.insert(adjacency.targets.end(), list.begin(), list.end());
    adjacency.offsets.push_back(static_cast<std::uint32_t>(adjacency.targets.size()));
  }
  return adjacency;
}

}  // namespace bdpgo::partition

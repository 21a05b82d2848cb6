// The two-stage incremental partitioner of BDPGO: every new keyframe is placed at once (FENNEL in
// the proposed method), and every dn keyframes the whole graph seen so far is repartitioned.
//
// Methods:
//  - baseline: a keyframe belongs to the robot that made it, forever;
//  - nofennel: new keyframes go to their own robot's part; repartition every dn;
//  - proposed: FENNEL places new keyframes; repartition every dn (the paper's BDPGO);
//  - metis:    FENNEL places new keyframes; every dn, METIS from scratch with the labels matched
//              to the old ones (a reference for what a full re-partition achieves).
// FENNEL uses the counts seen so far until the first repartition, then the expected counts of
// UpdateFENNELParam (never fewer than those seen).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/partition/factor_work.hpp>
#include <bdpgo/partition/fennel.hpp>
#include <bdpgo/partition/measured_work.hpp>
#include <bdpgo/partition/partition.hpp>
#include <bdpgo/partition/repartitioner.hpp>

namespace bdpgo::partition {

enum class PartitionMethod { kBaseline, kNoFennel, kProposed, kMetis };
const char* ToString(PartitionMethod method);
bool FromString(std::string_view name, PartitionMethod* method);
std::vector<std::string> PartitionMethodNames();

// The defaults are bdpgo's: chosen on the six benchmark datasets (docs/partition.md) to keep
// λ_imb under 1.10 with a lower cut than the paper's rule, within 5 % of a METIS-from-scratch per
// keyframe. PaperRule() gives the paper's exact rule.
struct IncrementalOptions {
  PartitionMethod method = PartitionMethod::kProposed;
  std::size_t num_parts = 10;             // robots, ≥ 1
  std::size_t repartition_interval = 50;  // dn, keyframes between repartitions, ≥ 1
  // Also repartition once the graph has grown by this fraction since the last repartition (and by
  // at least num_parts keyframes). While the graph is small this comes long before dn keyframes,
  // and the repartitions then cost little; 0 turns it off (the paper's fixed dn). In [0, 10].
  double growth_trigger = 0.05;
  // The solvers' work (work.hpp) is balanced only on request. With repartition.part_size kWork a
  // part's size is its work in both stages: FENNEL sees each part's work in poses of the mean
  // work, the repartitions balance the work and leave the pose counts free. It evens ASAPP's
  // iterations for a cut a few percent larger (docs/partition.md). fennel.max_work_imbalance and
  // repartition.work_tolerance balance the work besides the pose count instead, at the price of a
  // much larger cut and a slower repartition.
  FennelOptions fennel = {.nu = 1.03, .capacity_from_current_size = true, .max_imbalance = 1.10};
  RepartitionOptions repartition = {.backend = RepartitionBackend::kUraPick};  // metis: ignored
  // After each repartition, even the parts' predicted DGS work (factor_work.hpp); off unless its
  // tolerance is set. Once parts average 200 poses, the repartition itself then balances each
  // pose's share of its part's predicted work at the last balance (to the same tolerance, the
  // pose counts within what that needs, at most max_size_imbalance) instead of the count;
  // repartition.work_tolerance is not used there.
  FactorBalanceOptions factor_balance;
  // With the factor balance: also refine the labels FENNEL has grown (BalanceFactorWork, no
  // repartition) at every keyframe count that is a multiple of this, once a repartition has
  // run, since its placements drift the parts' predicted work from the balance left there, and
  // which parts factor once depends on the labels of the moment (docs/partition.md). A divisor
  // of the solve interval refines just before every solve. 0: after repartitions only.
  std::size_t factor_refine_interval = 5;
  // With the factor balance: scale each part's predicted work by what the robots' measured times
  // said of it at the last solve (ObserveDgsTimes; measured_work.hpp). The partitions then follow
  // the machine's clock, so runs of the same scenario no longer give the same partitions (nor
  // sweeps, costs or traffic), only alike ones.
  bool time_feedback = false;

  // The paper's rule: a repartition every dn = 100 keyframes only, FENNEL's load limit
  // ⌈1.1·n_v/k⌉ from the expected count, Scotch graphRepart.
  static IncrementalOptions PaperRule(PartitionMethod method);
  [[nodiscard]] Status Validate() const;
};

// Wall time and work of the partitioner, for the overhead figures.
struct IncrementalStatistics {
  std::size_t keyframes = 0;
  std::size_t edges = 0;
  std::size_t repartitions = 0;
  // Of those, the ones that balanced the factor balance's work density instead of the count.
  std::size_t density_weighted_repartitions = 0;
  std::size_t migrations = 0;  // summed over repartitions
  // The factor balance's refinements between repartitions (factor_refine_interval), and the
  // poses they moved.
  std::size_t factor_refinements = 0;
  std::size_t refinement_migrations = 0;
  double placement_time_s = 0.0;    // FENNEL (or the baseline rule), all keyframes
  double repartition_time_s = 0.0;  // all repartitions
  double refinement_time_s = 0.0;   // all refinements between repartitions
};

class IncrementalPartitioner {
 public:
  explicit IncrementalPartitioner(const IncrementalOptions& options);  // options must be valid

  // Adds the next keyframe (its vertex index is the number of keyframes so far) made by `robot`
  // (< num_parts), together with the edges that arrive with it: `neighbours` are the vertices
  // (already added, or the keyframe itself, which is ignored) at their other ends.
  void AddKeyframe(RobotId robot, std::span<const VertexIndex> neighbours);

  // With time_feedback: the robots' times at a DGS solve of the current partition, one per part
  // (0 for a part without poses), for the factor balance from now on (MeasuredWorkScales).
  // Refused as MeasuredWorkScales::Observe refuses, or without time_feedback.
  Status ObserveDgsTimes(std::span<const double> seconds_by_part);

  [[nodiscard]] const Partition& partition() const { return partition_; }
  [[nodiscard]] const IncrementalStatistics& statistics() const { return statistics_; }
  [[nodiscard]] const IncrementalOptions& options() const { return options_; }
  // The graph seen so far (distinct neighbours).
  [[nodiscard]] Adjacency CurrentAdjacency() const;
  [[nodiscard]] const Fennel& fennel() const { return fennel_; }

 private:
  PartId Place(RobotId robot, VertexIndex v);
  void Repartition();
  // Records new vertex v's edges to `neighbours` (earlier vertices, repeats and v itself
  // ignored) in both adjacency lists, and their ends' work in the neighbours' parts.
  void Link(VertexIndex v, std::span<const VertexIndex> neighbours);
  // Whether dn keyframes have come since the last repartition, or the growth trigger's share.
  [[nodiscard]] bool RepartitionDue() const;
  [[nodiscard]] bool RefinementDue() const;
  // Whether parts of a graph of `vertices` poses average enough poses for the work density to
  // say something about their fill (kDensityRepartitionMinPartSize).
  [[nodiscard]] bool PartsLargeEnough(std::size_t vertices) const;
  // The factor balance's refinement of the current labels, between repartitions.
  void RefineFactorWork();
  // BalanceFactorWork of `labels` with the factor balance's options and, with time_feedback,
  // the measured scales of their parts; returns each part's predicted work at the end.
  std::vector<double> BalanceFactors(const Adjacency& adjacency, std::vector<PartId>* labels) const;
  // Makes `labels` the partition, with each part's predicted DGS work under them when the
  // factor balance gave it; returns the poses that changed part.
  std::size_t Adopt(const Adjacency& adjacency,
                    std::vector<PartId> labels,
                    std::span<const double> predicted_work);
  // With the factor balance (after its first run, on parts of 200 poses or more), a repartition
  // that balances each pose's share of its part's predicted work, DensityWeights(), within the
  // factor tolerance rather than the pose count, so that the refinement starts nearer a balance
  // of the predicted work (Cubicle's repartitions left it at 1.29 × the mean on average); the
  // count-balanced repartition where that fails or the parts are smaller.
  RepartitionResult RepartitionGraph(const Adjacency& adjacency);
  // Each pose's weight: its part's work density, scaled to an integer.
  [[nodiscard]] std::vector<std::uint32_t> DensityWeights() const;
  // The pose-count tolerance of that repartition: what a part of the lightest density needs to
  // reach the mean work (beyond the count's own tolerance), at most the factor balance's cap.
  [[nodiscard]] double DensityCountTolerance() const;
  // work_density_ from each part's predicted work under the current partition.
  void UpdateWorkDensity(std::span<const double> part_work);
  // The part sizes FENNEL compares: the density-weighted ones with the factor balance, the work
  // ones with part_size kWork, else empty (the pose counts).
  [[nodiscard]] std::vector<std::size_t> FennelSizes() const;
  // Each part's work in poses of the mean work per pose.
  [[nodiscard]] std::vector<std::size_t> WorkSizes() const;
  // Each part's size times its work density (the factor balance's).
  [[nodiscard]] std::vector<std::size_t> DensityWeightedSizes() const;

  IncrementalOptions options_;
  Partition partition_;
  Fennel fennel_;
  std::unique_ptr<Repartitioner> repartitioner_;
  std::vector<std::vector<VertexIndex>> neighbours_;  // sorted, distinct
  std::vector<double> part_work_;                     // WorkWeights summed by part
  // With the factor balance: each part's predicted DGS work per pose at the last repartition,
  // relative to the whole graph's. FENNEL sees a part's size times it, so that the poses it
  // places between repartitions go where the factor balance left room, not to the parts it made
  // smaller because their factors are dense.
  std::vector<double> work_density_;
  MeasuredWorkScales measured_scales_;  // with time_feedback
  std::size_t since_repartition_ = 0;
  bool repartitioned_ = false;
  IncrementalStatistics statistics_;
};

}  // namespace bdpgo::partition

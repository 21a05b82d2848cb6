// The second stage of BDPGO: repartition the whole graph seen so far, keeping most vertices in
// place (the role of the Unified Repartitioning Algorithm in the paper). Backends:
//  - scotch: SCOTCH_graphRepart with an explicit multilevel strategy and a migration cost (the
//    default; partitioning.md measured it against the alternatives);
//  - metis: METIS k-way from scratch, with the new labels greedily matched to the old ones;
//  - ura-pick: both, keeping the balanced candidate with the lower cut + em·migrated, which is
//    URA's own choice between diffusion and scratch-remap.
//
// Contract of every backend: the graph is a symmetric adjacency without self-loops; old labels
// ≥ k or kNoPart mean "no old part". n = 0 gives no labels, k = 1 labels everything 0, n ≤ k gives
// one vertex per part. Results are checked (labels < k, balance within the tolerance, no empty
// part when n ≥ k); a failed check falls back to METIS, and if that fails too the old labels are
// kept, with unlabelled vertices given to the smallest parts. Identical calls give identical
// labels.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/core/status.hpp>
#include <bdpgo/partition/partition.hpp>
#include <bdpgo/partition/work.hpp>

namespace bdpgo::partition {

enum class RepartitionBackend { kScotch, kMetis, kUraPick };
const char* ToString(RepartitionBackend backend);
bool FromString(std::string_view name, RepartitionBackend* backend);
std::vector<std::string> RepartitionBackendNames();

// What a part's size is when the parts are balanced: its pose count (the paper's), or the solvers'
// work its poses bring (work.hpp), which is what each of its robot's solver steps costs.
enum class PartSize { kPoses, kWork };
const char* ToString(PartSize size);
bool FromString(std::string_view name, PartSize* size);
std::vector<std::string> PartSizeNames();

// With PartSize::kWork the pose counts are free to differ, but no part may hold more than
// (1 + this) × n/k poses: a guard against a degenerate result, far above the spread the work's
// balance needs (docs/partition.md).
inline constexpr double kWorkSizedCountTolerance = 0.5;

struct RepartitionOptions {
  RepartitionBackend backend = RepartitionBackend::kScotch;
  PartSize part_size = PartSize::kPoses;
  // Largest part allowed, relative to the mean part size: 0.03 means max part ≤ ⌈1.03·n/k⌉ poses
  // (part_size kPoses) or 1.03 × the mean work (kWork). In [0, 1].
  double imbalance_tolerance = 0.03;
  // em: the cost of moving one vertex, in cut edges (ParMETIS itr = 1/em). Scotch resolves it to
  // 0.01, and below 0.005 ignores migration altogether, so it must be ≥ 0.01.
  double migration_cost = 0.01;
  // With part_size kPoses, also balance the solvers' work (work.hpp) to within this fraction of
  // the mean: both constraints then hold. 0 balances the pose count only (the paper's). In [0, 1];
  // 0 with kWork, where imbalance_tolerance bounds the work.
  double work_tolerance = 0.0;
  // Whose robot times the work predicts (work.hpp): the solver that will run on the parts.
  WorkModel work_model = WorkModel::kAsapp;
  // The pose graph's dimension, 2 or 3, which the caller that knows the graph sets: a pose's own
  // work depends on it.
  int dimension = 3;
  std::uint64_t seed = 1;
  [[nodiscard]] Status Validate() const;
  // A pose's own work besides its edge ends: WorkPerPose(work_model, dimension).
  [[nodiscard]] std::uint32_t PoseWork() const { return WorkPerPose(work_model, dimension); }
};

// A balance the caller sets for one repartition: every part's sum of `weights` (one per vertex)
// within `tolerance` of the mean instead of its vertex count, which may then differ from n/k by
// `count_tolerance`. Both tolerances in [0, 1].
struct WeightedBalance {
  std::span<const std::uint32_t> weights;
  double tolerance = 0.03;
  double count_tolerance = 0.15;
};

struct RepartitionResult {
  std::vector<PartId> labels;
  std::string backend;        // the backend whose labels these are ("scotch", "metis", "kept")
  std::size_t migrated = 0;   // vertices with an old part that changed part
  std::size_t cut_pairs = 0;  // of the result
};

class Repartitioner {
 public:
  virtual ~Repartitioner() = default;
  Repartitioner() = default;
  Repartitioner(const Repartitioner&) = delete;
  Repartitioner& operator=(const Repartitioner&) = delete;

  [[nodiscard]] virtual const char* name() const = 0;
  // `old_labels` has one entry per vertex of `graph`. k ≥ 1.
  virtual RepartitionResult Repartition(const Adjacency& graph,
                                        std::span<const PartId> old_labels,
                                        std::size_t num_parts) = 0;
  // The same with the caller's balance in place of the options' (their work_tolerance is not
  // used), or nullopt when no backend meets it: the caller then decides what to fall back to.
  virtual std::optional<RepartitionResult> Repartition(const Adjacency& graph,
                                                       std::span<const PartId> old_labels,
                                                       std::size_t num_parts,
                                                       const WeightedBalance& balance) = 0;
};

// Options must be valid.
std::unique_ptr<Repartitioner> CreateRepartitioner(const RepartitionOptions& options);

}  // namespace bdpgo::partition

// The work a part gives DGS's robot, predicted from the part's structure, and a refinement that
// evens it out.
//
// A DGS robot factors its part's matrix (twice per stage, mostly: once for the neighbours that
// have updated, once for all) and back-substitutes with that factor every sweep, so its time
// follows its factor's fill, which balancing pose counts or edge ends does not control: on
// Cubicle's full graph ten parts within 6 % in poses and edge ends had AMD factors of 99k to
// 273k block flops, and robot times of 13 to 32 ms. The prediction is, for each piece of the part
// (a DGS block), the flops of the AMD factor of its internal graph, halved where every block the
// piece borders takes its turn before it (it then factors once per stage: core/turn_order.hpp),
// plus DgsWorkWeights::per_vertex_work for each unit of DgsVertexWork (the linearization and the
// sweeps' per-pose and per-edge terms) and DgsWorkWeights::per_block for each piece (a block's
// own set-up, steps and messages in every round). Which pieces factor once depends on the labels
// of every part, so the prediction is of a whole labelling. Against the robots' measured times
// under the protocol it leaves 3–4.5 % rms within a solve (docs/partition.md).
#pragma once

#include <span>
#include <vector>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/core/status.hpp>
#include <bdpgo/partition/partition.hpp>

namespace bdpgo::partition {

// What the prediction adds to a factorization's block flops, in the same unit. Fitted on the
// robots' measured times under the protocol (docs/partition.md): in 2D a block flop (of 3 × 3
// blocks) costs more, next to a pose's and an edge's terms, than in 3D, and in both a block's
// fixed costs come to about a hundred flops.
struct DgsWorkWeights {
  double per_vertex_work = 0.0;  // per unit of DgsVertexWork
  double per_block = 0.0;        // per piece of a part
};

// The weights for pose graphs of `dimension` (2 or 3).
constexpr DgsWorkWeights DgsWorkWeightsAt(int dimension) {
  return dimension == 2 ? DgsWorkWeights{.per_vertex_work = 5.0, .per_block = 100.0}
                        : DgsWorkWeights{.per_vertex_work = 10.0, .per_block = 100.0};
}

// A DGS sweep's terms for a pose with `degree` distinct neighbours, in half terms: 1.5 per pose
// (its diagonal block) and one per edge end, the units DgsWorkWeights::per_vertex_work was
// fitted in.
constexpr double DgsVertexWork(std::size_t degree) {
  return 3.0 + 2.0 * static_cast<double>(degree);
}

// Each part's predicted DGS work on a pose graph of `dimension` (2 or 3); unlabelled vertices
// (kNoPart) count in no part. The gauge anchors are taken as DGS's default ones, the first vertex
// of each connected component. With `flagged_pose_stage` false every piece counts as factoring
// once (see FactorBalanceOptions). Each part's work is multiplied by its entry of `part_scale`
// when given (one per part).
std::vector<double> PartFactorWork(const Adjacency& graph,
                                   std::span<const PartId> labels,
                                   std::size_t num_parts,
                                   bool flagged_pose_stage = true,
                                   int dimension = 3,
                                   std::span<const double> part_scale = {});

// The heaviest part's work over the mean (1 when every part is empty): what the factor balance
// evens.
double HeaviestOverMean(const std::vector<double>& work);

struct FactorBalanceOptions {
  // Move vertices until the heaviest part's predicted work is within (1 + tolerance) × the mean.
  // 0 turns the refinement off. In [0, 1].
  double tolerance = 0.0;
  // No part grows past this multiple of n/k poses, or ⌈n/k⌉ + 1 where that is more (parts of a
  // few poses); the lighter parts take the moved poses. In [1, 2]. At 1.15 the cap stopped the
  // refinement short of its tolerance in most of Cubicle's repartitions (docs/partition.md).
  double max_size_imbalance = 1.3;
  std::size_t max_rounds = 256;  // trials of a batch move, ≥ 1
  // DGS starts its pose stage, where nearly all its factorization flops are, flagged: a block
  // factors it twice unless every block it borders goes before it in the turns. False where
  // every block factors it once (DGS's translation stage, or every separator from the first
  // sweep), and every piece counts at half its flops.
  bool flagged_pose_stage = true;
  [[nodiscard]] Status Validate() const;
};

struct FactorBalanceResult {
  std::size_t moved = 0;   // vertices that changed part
  std::size_t rounds = 0;  // batch moves tried
  double before = 0.0;     // heaviest part's predicted work / the mean
  double after = 0.0;
  std::vector<double> part_work;  // each part's predicted work at the end
};

// Moves batches of boundary vertices from the heaviest part to a lighter neighbouring part (or a
// piece of it that borders no other part, a component of the whole graph, to any lighter part)
// while that lowers both the heaviest part and the parts' excess over the mean
// (Σ (work / mean − 1)² over the parts above it), never splitting a part into more components
// than it had (a piece a batch would cut off goes with it) and never growing one past the size
// cap; ends at the labelling with the lowest heaviest-to-mean ratio it passed through.
// Deterministic. Options must be valid; the work is predicted as PartFactorWork does on a pose
// graph of `dimension` (2 or 3), which the adjacency does not carry, and each part's is
// multiplied by its entry of `part_scale` when given (one per part: what the robots' measured
// times said of the prediction, MeasuredWorkScales).
FactorBalanceResult BalanceFactorWork(const Adjacency& graph,
                                      std::vector<PartId>* labels,
                                      std::size_t num_parts,
                                      const FactorBalanceOptions& options,
                                      int dimension = 3,
                                      std::span<const double> part_scale = {});

}  // namespace bdpgo::partition

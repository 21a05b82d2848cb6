// What the robots' measured DGS times say of the predicted work (factor_work.hpp), carried by the
// poses from one solve to the partitions after it.
//
// The prediction misses the robots' times within a solve by 2–4 % rms, and the miss is the
// part's: two runs of one partition repeat each robot's deviation at a correlation of 0.87–0.89,
// yet no feature of the part's structure tried (poses, edges, separators, borrowed poses, index
// runs, flops × factorizations) explains more than a fifth of it. Between solves 10 keyframes
// apart, where the partitions differ by the refinements' few moves and FENNEL's ten placements,
// the deviation repeats (Cubicle: 0.87), so the swarm's last solve tells the balance how far off
// each part's prediction is (docs/partition.md, "The robots' measured times").
//
// Each pose records its part's factor at the last solve: the part's share of the robots' time
// over its share of the predicted work, within [kMeasuredScaleBound, 1 / kMeasuredScaleBound].
// A part of a later partition scales its prediction by the mean of its poses' factors, a pose
// that arrived since counting 1: a part the refinement changed by a few poses keeps its factor,
// one a repartition made of several old parts gets their blend.
#pragma once

#include <span>
#include <vector>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/core/status.hpp>
#include <bdpgo/partition/partition.hpp>

namespace bdpgo::partition {

// The bounds of a factor: one solve's times never move a part's prediction by more than this.
inline constexpr double kMeasuredScaleBound = 0.7;

class MeasuredWorkScales {
 public:
  // Records the robots' times `seconds_by_part` (one per part, 0 for a part without poses) at a
  // DGS solve of `labels` on `graph`, whose work PartFactorWork predicts with
  // `flagged_pose_stage` and `dimension`. Refused, with nothing recorded, when a time is
  // negative or not finite, when a part with poses has none, or when there is not one per part.
  Status Observe(const Adjacency& graph,
                 std::span<const PartId> labels,
                 std::span<const double> seconds_by_part,
                 bool flagged_pose_stage,
                 int dimension);

  // Each of `num_parts` parts' scale under `labels`: the mean factor of its poses, 1 for a pose
  // no solve recorded (or a part without poses). All 1 before the first observation.
  [[nodiscard]] std::vector<double> PartScales(std::span<const PartId> labels,
                                               std::size_t num_parts) const;

 private:
  std::vector<double> pose_factor_;  // by vertex, as of the last observation
};

}  // namespace bdpgo::partition

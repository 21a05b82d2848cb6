// The paper's partition quality metrics, defined once.
//
//  λ_imb = max|P_i| / min|P_i| over the parts in use (non-empty parts);
//  the work imbalance is the same ratio of the parts' solver work (work.hpp), not in the paper;
//  λ_cut = |E_cut| / |V|, with E_cut the vertex pairs joined by at least one edge whose ends lie
//          in different parts (parallel measurements count once: they travel together);
//  λ_vol = comm / |V|, with comm = Σ_v |D(v)| and D(v) the other parts that hold a neighbour of v;
//  comm(P) in bytes = σ_p · comm, σ_p = 32 bytes per pose (an int32 id and 7 float32), as in the
//          paper's evaluation scripts.
// Unassigned vertices count in |V| but in no part.
#pragma once

#include <cstddef>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/partition/partition.hpp>
#include <bdpgo/partition/work.hpp>

namespace bdpgo::partition {

inline constexpr std::size_t kBytesPerPose = 32;

struct PartitionMetrics {
  std::size_t vertices = 0;
  std::size_t parts_in_use = 0;
  std::size_t largest_part = 0;
  std::size_t smallest_part = 0;  // over parts in use
  std::size_t cut_pairs = 0;
  std::size_t communication_volume = 0;  // Σ_v |D(v)|
  double imbalance = 0.0;                // λ_imb; 1 for one part in use, 0 for none
  double work_imbalance = 0.0;           // likewise, of the parts' work
  double cut = 0.0;                      // λ_cut
  double volume = 0.0;                   // λ_vol
  [[nodiscard]] std::size_t CommunicationBytes() const {
    return kBytesPerPose * communication_volume;
  }
};

// `partition` has one label per vertex of `adjacency`.
// The work imbalance weighs each pose at `work_per_pose` (WorkPerPose of the solver and the
// graph's dimension).
PartitionMetrics ComputeMetrics(const Adjacency& adjacency,
                                const Partition& partition,
                                std::uint32_t work_per_pose = kAsappWorkPerPose3d);

}  // namespace bdpgo::partition

// The solvers' work a pose brings to its robot: the weight the partitioning stages balance when
// the parts are sized by their work, or besides the pose count. An ASAPP step costs about 3.5
// edge terms per pose (its retraction and projection) plus one term per edge end; the constants
// were fitted on ASAPP's measured step times on the full graphs (docs/partition.md). They count
// half terms, so that METIS and Scotch get integer weights.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/partition/partition.hpp>

namespace bdpgo::partition {

inline constexpr std::uint32_t kWorkPerPose = 7;
inline constexpr std::uint32_t kWorkPerEdgeEnd = 2;

// The work of a pose with `degree` distinct neighbours.
constexpr std::uint32_t VertexWork(std::size_t degree) {
  return kWorkPerPose + kWorkPerEdgeEnd * static_cast<std::uint32_t>(degree);
}

// VertexWork of every vertex of the graph.
std::vector<std::uint32_t> WorkWeights(const Adjacency& graph);

// Each part's work: `work` (one WorkWeights entry per vertex) summed by label; unlabelled
// vertices (kNoPart) count in no part.
std::vector<double> PartWork(std::span<const std::uint32_t> work,
                             std::span<const PartId> labels,
                             std::size_t num_parts);

}  // namespace bdpgo::partition

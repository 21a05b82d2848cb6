// The solvers' work a pose brings to its robot: the weight the partitioning stages balance when
// the parts are sized by their work, or besides the pose count. An ASAPP step costs one term per
// edge end plus, per pose (its retraction and projection), about 3.5 edge terms in 3D and 6.5 in
// 2D, where an edge's terms are the cheaper; the constants were fitted on ASAPP's measured step
// times on the full graphs (docs/partition.md). They count half terms, so that METIS and Scotch
// get integer weights.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/partition/partition.hpp>

namespace bdpgo::partition {

inline constexpr std::uint32_t kWorkPerPose3d = 7;
inline constexpr std::uint32_t kWorkPerPose2d = 13;
inline constexpr std::uint32_t kWorkPerEdgeEnd = 2;

// The work per pose of a pose graph of dimension 2 or 3.
constexpr std::uint32_t WorkPerPose(int dimension) {
  return dimension == 2 ? kWorkPerPose2d : kWorkPerPose3d;
}

// The work of a pose with `degree` distinct neighbours, at `per_pose` for the pose itself.
constexpr std::uint32_t VertexWork(std::size_t degree, std::uint32_t per_pose) {
  return per_pose + kWorkPerEdgeEnd * static_cast<std::uint32_t>(degree);
}

// VertexWork of every vertex of the graph.
std::vector<std::uint32_t> WorkWeights(const Adjacency& graph, std::uint32_t per_pose);

// Each part's work: `work` (one WorkWeights entry per vertex) summed by label; unlabelled
// vertices (kNoPart) count in no part.
std::vector<double> PartWork(std::span<const std::uint32_t> work,
                             std::span<const PartId> labels,
                             std::size_t num_parts);

}  // namespace bdpgo::partition

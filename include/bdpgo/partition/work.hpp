// The solvers' work a pose brings to its robot: the weight the partitioning stages balance when
// the parts are sized by their work, or besides the pose count. It is one term per edge end plus
// a pose's own, which depends on the solver. An ASAPP step costs, per pose (its retraction and
// projection), about 3.5 edge terms in 3D and 6.5 in 2D, where an edge's terms are the cheaper;
// a DGS robot's time follows its edge ends alone (its factor and sweeps grow with the edges), and
// a pose weighs the least a weight can. The constants were fitted on the solvers' measured robot
// times (docs/partition.md). They count half terms, so that METIS and Scotch get integer
// weights.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/partition/partition.hpp>

namespace bdpgo::partition {

// Whose robot times a part's work predicts.
enum class WorkModel { kAsapp, kDgs };
const char* ToString(WorkModel model);

inline constexpr std::uint32_t kAsappWorkPerPose3d = 7;
inline constexpr std::uint32_t kAsappWorkPerPose2d = 13;
inline constexpr std::uint32_t kDgsWorkPerPose = 1;
inline constexpr std::uint32_t kWorkPerEdgeEnd = 2;

// The work per pose of `model`'s solver on a pose graph of dimension 2 or 3.
constexpr std::uint32_t WorkPerPose(WorkModel model, int dimension) {
  if (model == WorkModel::kDgs) return kDgsWorkPerPose;
  return dimension == 2 ? kAsappWorkPerPose2d : kAsappWorkPerPose3d;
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

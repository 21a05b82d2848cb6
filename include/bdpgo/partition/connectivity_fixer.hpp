// DGS solves each robot's part exactly, so each part must be internally connected (solvers.md §5).
// For every part whose induced subgraph falls apart, its first component (the one holding the
// part's lowest vertex index) is joined to each other component by a shortest path (unit edge
// costs) through the whole graph. The path's measurements are composed into one new edge between
// the two end vertices, both in the part, with the sum of the path's covariances as its covariance
// (as the BDPGO scripts do; this counts information twice, a pragmatic approximation).
#pragma once

#include <vector>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/partition/partition.hpp>

namespace bdpgo::partition {

// The additional edges (kind kAdditional) that make every part connected. Adding them to `graph`
// leaves each part's induced subgraph connected, provided the whole graph is connected between
// the part's components. Unassigned vertices belong to no part.
template <int D>
std::vector<Edge<D>> ConnectParts(const PoseGraph<D>& graph, const Partition& partition);

}  // namespace bdpgo::partition

// Private to sim: the order in which a scenario's robots, one after another, walk the dataset.
#pragma once

#include <vector>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/core/rng.hpp>
#include <bdpgo/sim/scenario.hpp>

namespace bdpgo::sim::detail {

// Every vertex once, as `cover` walks the graph (sim/scenario.hpp, PathCover). Consecutive
// vertices share an edge except where the walk is stuck and jumps; the scenario cuts the order
// into its robots' paths.
std::vector<VertexIndex> PathCoverOrder(const Adjacency& adjacency, PathCover cover, Rng* rng);

}  // namespace bdpgo::sim::detail

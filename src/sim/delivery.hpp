// Private to sim: attaching each edge to the later of its two keyframes in a scenario's stream.
#pragma once

#include <bdpgo/sim/scenario.hpp>

namespace bdpgo::sim::detail {

// Fills stream[i].edges; the stream must hold every vertex of the graph exactly once.
template <int D>
void DeliverEdges(Scenario<D>* scenario);

}  // namespace bdpgo::sim::detail

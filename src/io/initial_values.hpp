// Private to io: initial values for graphs that come without them (edge-only g2o files).
#pragma once

#include <bdpgo/core/pose_graph.hpp>

namespace bdpgo::io::detail {

// Sets every pose by composing measurements along a breadth-first spanning tree. Each connected
// component is rooted at its lowest vertex index (the lowest id, since edge-only vertices are
// created in ascending id order), which is placed at the identity. An edge walked backwards
// contributes its inverse.
template <int D>
void ComposeInitialValues(PoseGraph<D>* graph);

}  // namespace bdpgo::io::detail

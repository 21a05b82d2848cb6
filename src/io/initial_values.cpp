#include "io/initial_values.hpp"

#include <deque>
#include <vector>

namespace bdpgo::io::detail {

template <int D>
void ComposeInitialValues(PoseGraph<D>* graph) {
  const std::size_t n = graph->num_vertices();
  // Incident edges per vertex, in file order, so the tree is the same on every run.
  std::vector<std::vector<EdgeIndex>> incident(n);
  for (EdgeIndex e = 0; e < graph->num_edges(); ++e) {
    incident[graph->edge(e).from].push_back(e);
    incident[graph->edge(e).to].push_back(e);
  }
  std::vector<bool> placed(n, false);
  std::deque<VertexIndex> queue;
  for (VertexIndex root = 0; root < n; ++root) {
    if (placed[root]) continue;
    placed[root] = true;
    graph->SetPose(root, Pose<D>::Identity());
    queue.push_back(root);
    while (!queue.empty()) {
      const VertexIndex v = queue.front();
      queue.pop_front();
      for (EdgeIndex e : incident[v]) {
        const Edge<D>& edge = graph->edge(e);
        const bool forward = edge.from == v;
        const VertexIndex w = forward ? edge.to : edge.from;
        if (placed[w]) continue;
        placed[w] = true;
        const Pose<D>& base = graph->vertex(v).pose;
        graph->SetPose(w, forward ? base * edge.measurement : base * edge.measurement.Inverse());
        queue.push_back(w);
      }
    }
  }
}

template void ComposeInitialValues<2>(PoseGraph<2>*);
template void ComposeInitialValues<3>(PoseGraph<3>*);

}  // namespace bdpgo::io::detail

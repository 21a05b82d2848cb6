#include <algorithm>
#include <limits>
#include <optional>

#include <Eigen/LU>

#include <bdpgo/partition/connectivity_fixer.hpp>

namespace bdpgo::partition {
namespace {

constexpr std::uint32_t kUnvisited = std::numeric_limits<std::uint32_t>::max();

// Incident edges of every vertex, in edge order.
template <int D>
std::vector<std::vector<EdgeIndex>> IncidentEdges(const PoseGraph<D>& graph) {
  std::vector<std::vector<EdgeIndex>> incident(graph.num_vertices());
  for (EdgeIndex e = 0; e < graph.num_edges(); ++e) {
    incident[graph.edge(e).from].push_back(e);
    incident[graph.edge(e).to].push_back(e);
  }
  return incident;
}

template <int D>
VertexIndex OtherEnd(const Edge<D>& edge, VertexIndex v) {
  return edge.from == v ? edge.to : edge.from;
}

// Components of the subgraph induced by part p: a label per vertex of the part, kUnvisited for
// vertices outside it; components numbered in order of their lowest vertex.
template <int D>
std::vector<std::uint32_t> PartComponents(const PoseGraph<D>& graph,
                                          const std::vector<std::vector<EdgeIndex>>& incident,
                                          const Partition& partition,
                                          PartId p,
                                          std::uint32_t* count) {
  std::vector<std::uint32_t> label(graph.num_vertices(), kUnvisited);
  std::vector<VertexIndex> stack;
  *count = 0;
  for (VertexIndex start = 0; start < graph.num_vertices(); ++start) {
    if (partition.part(start) != p || label[start] != kUnvisited) continue;
    label[start] = *count;
    stack.push_back(start);
    while (!stack.empty()) {
      const VertexIndex v = stack.back();
      stack.pop_back();
      for (EdgeIndex e : incident[v]) {
        const VertexIndex w = OtherEnd(graph.edge(e), v);
        if (partition.part(w) != p || label[w] != kUnvisited) continue;
        label[w] = *count;
        stack.push_back(w);
      }
    }
    ++*count;
  }
  return label;
}

// Composes the edges of a path given as (edge, walked forwards) from its first vertex.
template <int D>
Edge<D> ComposePath(const PoseGraph<D>& graph,
                    VertexIndex from,
                    VertexIndex to,
                    const std::vector<std::pair<EdgeIndex, bool>>& path) {
  Pose<D> relative;
  TangentMatrix<D> covariance = TangentMatrix<D>::Zero();
  for (const auto& [e, forwards] : path) {
    const Edge<D>& edge = graph.edge(e);
    relative = relative * (forwards ? edge.measurement : edge.measurement.Inverse());
    covariance += edge.information.inverse();
  }
  Edge<D> composed;
  composed.from = from;
  composed.to = to;
  composed.measurement = relative;
  composed.information = covariance.inverse();
  composed.information = 0.5 * (composed.information + composed.information.transpose()).eval();
  composed.kind = EdgeKind::kAdditional;
  return composed;
}

// Breadth-first search through the whole graph from every vertex with label[v] == source, to the
// nearest vertex with label[v] == target. Returns the composed edge, or nothing if unreachable.
template <int D>
std::optional<Edge<D>> ShortestConnection(const PoseGraph<D>& graph,
                                          const std::vector<std::vector<EdgeIndex>>& incident,
                                          const std::vector<std::uint32_t>& label,
                                          std::uint32_t source,
                                          std::uint32_t target) {
  const std::size_t n = graph.num_vertices();
  std::vector<EdgeIndex> reached_by(n, kUnvisited);
  std::vector<VertexIndex> parent(n, kInvalidVertex);
  std::vector<bool> seen(n, false);
  std::vector<VertexIndex> queue;
  for (VertexIndex v = 0; v < n; ++v) {
    if (label[v] == source) {
      seen[v] = true;
      queue.push_back(v);
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const VertexIndex v = queue[head];
    if (label[v] == target) {
      std::vector<std::pair<EdgeIndex, bool>> path;
      VertexIndex at = v;
      while (parent[at] != kInvalidVertex) {
        const Edge<D>& edge = graph.edge(reached_by[at]);
        path.emplace_back(reached_by[at], edge.to == at);
        at = parent[at];
      }
      std::reverse(path.begin(), path.end());
      return ComposePath(graph, at, v, path);
    }
    for (EdgeIndex e : incident[v]) {
      const VertexIndex w = OtherEnd(graph.edge(e), v);
      if (seen[w]) continue;
      seen[w] = true;
      parent[w] = v;
      reached_by[w] = e;
      queue.push_back(w);
    }
  }
  return std::nullopt;
}

}  // namespace

template <int D>
std::vector<Edge<D>> ConnectParts(const PoseGraph<D>& graph, const Partition& partition) {
  BDPGO_ASSERT(partition.num_vertices() == graph.num_vertices(), "one label per vertex");
  const auto incident = IncidentEdges(graph);
  std::vector<Edge<D>> added;
  for (PartId p = 0; p < partition.num_parts(); ++p) {
    std::uint32_t count = 0;
    std::vector<std::uint32_t> label = PartComponents(graph, incident, partition, p, &count);
    for (std::uint32_t c = 1; c < count; ++c) {
      std::optional<Edge<D>> edge = ShortestConnection(graph, incident, label, 0, c);
      if (!edge) continue;  // the graph itself does not connect them
      added.push_back(*edge);
      for (std::uint32_t& l : label) {
        if (l == c) l = 0;  // component c now belongs to the first one
      }
    }
  }
  return added;
}

template std::vector<Edge<2>> ConnectParts<2>(const PoseGraph<2>&, const Partition&);
template std::vector<Edge<3>> ConnectParts<3>(const PoseGraph<3>&, const Partition&);

}  // namespace bdpgo::partition

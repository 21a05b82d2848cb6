#include <algorithm>

#include <fmt/format.h>

#include <bdpgo/core/assert.hpp>
#include <bdpgo/core/pose_graph.hpp>

namespace bdpgo {

EdgeKind ClassifyEdge(KeyframeId from, KeyframeId to) {
  const bool consecutive = from.robot() == to.robot() && (from.sequence() + 1 == to.sequence() ||
                                                          to.sequence() + 1 == from.sequence());
  return consecutive ? EdgeKind::kOdometry : EdgeKind::kLoopClosure;
}

template <int D>
Result<VertexIndex> PoseGraph<D>::AddVertex(KeyframeId id, const Pose<D>& pose) {
  if (index_of_.contains(id)) {
    return Status::InvalidArgument(fmt::format("duplicate vertex id {}", id.raw()));
  }
  if (!pose.rotation().allFinite() || !pose.translation().allFinite()) {
    return Status::InvalidArgument(fmt::format("vertex {} has a non-finite pose", id.raw()));
  }
  const auto index = static_cast<VertexIndex>(vertices_.size());
  vertices_.push_back({id, pose, false});
  index_of_.emplace(id, index);
  return index;
}

template <int D>
Result<EdgeIndex> PoseGraph<D>::AddEdge(const Edge<D>& edge) {
  if (edge.from >= vertices_.size() || edge.to >= vertices_.size()) {
    return Status::InvalidArgument(
        fmt::format("edge {} -> {} names a vertex index that does not exist", edge.from, edge.to));
  }
  if (edge.from == edge.to) {
    return Status::InvalidArgument(
        fmt::format("self-loop on vertex {}", vertices_[edge.from].id.raw()));
  }
  if (!edge.measurement.rotation().allFinite() || !edge.measurement.translation().allFinite() ||
      !edge.information.allFinite()) {
    return Status::InvalidArgument(fmt::format("edge {} -> {} has a non-finite value",
                                               vertices_[edge.from].id.raw(),
                                               vertices_[edge.to].id.raw()));
  }
  const auto index = static_cast<EdgeIndex>(edges_.size());
  edges_.push_back(edge);
  return index;
}

template <int D>
std::optional<VertexIndex> PoseGraph<D>::FindVertex(KeyframeId id) const {
  const auto it = index_of_.find(id);
  if (it == index_of_.end()) return std::nullopt;
  return it->second;
}

template <int D>
const Vertex<D>& PoseGraph<D>::vertex(VertexIndex index) const {
  BDPGO_ASSERT(index < vertices_.size(), "vertex index out of range");
  return vertices_[index];
}

template <int D>
const Edge<D>& PoseGraph<D>::edge(EdgeIndex index) const {
  BDPGO_ASSERT(index < edges_.size(), "edge index out of range");
  return edges_[index];
}

template <int D>
void PoseGraph<D>::SetPose(VertexIndex index, const Pose<D>& pose) {
  BDPGO_ASSERT(index < vertices_.size(), "vertex index out of range");
  vertices_[index].pose = pose;
}

template <int D>
void PoseGraph<D>::SetFixed(VertexIndex index, bool fixed) {
  BDPGO_ASSERT(index < vertices_.size(), "vertex index out of range");
  vertices_[index].fixed = fixed;
}

template <int D>
std::vector<Pose<D>> PoseGraph<D>::Poses() const {
  std::vector<Pose<D>> poses;
  poses.reserve(vertices_.size());
  for (const Vertex<D>& v : vertices_) poses.push_back(v.pose);
  return poses;
}

template <int D>
void PoseGraph<D>::SetPoses(std::span<const Pose<D>> poses) {
  BDPGO_ASSERT(poses.size() == vertices_.size(), "one pose per vertex");
  for (std::size_t i = 0; i < poses.size(); ++i) vertices_[i].pose = poses[i];
}

int Dimension(const AnyPoseGraph& graph) { return graph.index() == 0 ? 2 : 3; }

template <int D>
Adjacency BuildAdjacency(const PoseGraph<D>& graph) {
  std::vector<std::pair<VertexIndex, VertexIndex>> ends;
  ends.reserve(graph.num_edges());
  for (const Edge<D>& e : graph.edges()) ends.emplace_back(e.from, e.to);
  return AdjacencyFromEdges(graph.num_vertices(), ends);
}

Adjacency AdjacencyFromEdges(std::size_t n,
                             const std::vector<std::pair<VertexIndex, VertexIndex>>& edges) {
  // Both ends of every edge placed by a counting sort on the vertex, then each vertex's list
  // sorted and its repeats dropped in place: three allocations, not one per vertex.
  Adjacency adjacency;
  adjacency.offsets.assign(n + 1, 0);
  for (auto [a, b] : edges) {
    BDPGO_ASSERT(a != b && a < n && b < n, "an edge between two vertices of the graph");
    ++adjacency.offsets[a + 1];
    ++adjacency.offsets[b + 1];
  }
  for (std::size_t v = 0; v < n; ++v) adjacency.offsets[v + 1] += adjacency.offsets[v];
  adjacency.targets.resize(adjacency.offsets[n]);
  std::vector<std::uint32_t> next(adjacency.offsets.begin(), adjacency.offsets.end() - 1);
  for (auto [a, b] : edges) {
    adjacency.targets[next[a]++] = b;
    adjacency.targets[next[b]++] = a;
  }
  // Compacting never writes past what it has read (kept ≤ p).
  std::uint32_t kept = 0;
  for (std::size_t v = 0; v < n; ++v) {
    const std::uint32_t first = adjacency.offsets[v];
    const std::uint32_t last = adjacency.offsets[v + 1];
    std::sort(adjacency.targets.begin() + first, adjacency.targets.begin() + last);
    adjacency.offsets[v] = kept;
    for (std::uint32_t p = first; p < last; ++p) {
      if (p == first || adjacency.targets[p] != adjacency.targets[p - 1])
        adjacency.targets[kept++] = adjacency.targets[p];
    }
  }
  adjacency.offsets[n] = kept;
  adjacency.targets.resize(kept);
  return adjacency;
}

Components ConnectedComponents(const Adjacency& adjacency) {
  const std::size_t n = adjacency.num_vertices();
  constexpr std::uint32_t kUnlabelled = std::numeric_limits<std::uint32_t>::max();
  Components components;
  components.label.assign(n, kUnlabelled);
  std::vector<VertexIndex> stack;
  for (VertexIndex start = 0; start < n; ++start) {
    if (components.label[start] != kUnlabelled) continue;
    const std::uint32_t label = components.count++;
    components.label[start] = label;
    stack.push_back(start);
    while (!stack.empty()) {
      const VertexIndex v = stack.back();
      stack.pop_back();
      for (std::uint32_t k = adjacency.offsets[v]; k < adjacency.offsets[v + 1]; ++k) {
        const VertexIndex w = adjacency.targets[k];
        if (components.label[w] == kUnlabelled) {
          components.label[w] = label;
          stack.push_back(w);
        }
      }
    }
  }
  return components;
}

template class PoseGraph<2>;
template class PoseGraph<3>;
template Adjacency BuildAdjacency<2>(const PoseGraph<2>&);
template Adjacency BuildAdjacency<3>(const PoseGraph<3>&);

}  // namespace bdpgo

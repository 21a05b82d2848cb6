// The pose graph: keyframes (vertices) with their current pose estimates, and relative-pose
// measurements (edges) between them.
#pragma once

#include <optional>
#include <span>
#include <unordered_map>
#include <utility>
#include <variant>
#include <vector>

#include <bdpgo/core/pose.hpp>
#include <bdpgo/core/status.hpp>
#include <bdpgo/core/types.hpp>

namespace bdpgo {

template <int D>
struct Vertex {
  KeyframeId id;
  Pose<D> pose;  // the current estimate (the initial value of a freshly read file)
  bool fixed = false;
};

template <int D>
struct Edge {
  VertexIndex from = kInvalidVertex;
  VertexIndex to = kInvalidVertex;
  Pose<D> measurement;  // pose `to` expressed in the frame of pose `from`
  Information<D> information = Information<D>::Identity();  // tangent order [translation; rotation]
  EdgeKind kind = EdgeKind::kLoopClosure;
};

// Kind of a measurement between two keyframes: consecutive sequence numbers of one robot are
// odometry, everything else is a loop closure.
EdgeKind ClassifyEdge(KeyframeId from, KeyframeId to);

template <int D>
class PoseGraph {
 public:
  static constexpr int kDimension = D;

  PoseGraph() = default;

  // Adds a keyframe. A duplicate id is an error and leaves the graph unchanged.
  Result<VertexIndex> AddVertex(KeyframeId id, const Pose<D>& pose);
  // Adds a measurement between existing vertices. Unknown indices, a self-loop or a non-finite
  // value are errors and leave the graph unchanged.
  Result<EdgeIndex> AddEdge(const Edge<D>& edge);

  [[nodiscard]] std::optional<VertexIndex> FindVertex(KeyframeId id) const;
  [[nodiscard]] std::size_t num_vertices() const { return vertices_.size(); }
  [[nodiscard]] std::size_t num_edges() const { return edges_.size(); }
  [[nodiscard]] const Vertex<D>& vertex(VertexIndex index) const;
  [[nodiscard]] const Edge<D>& edge(EdgeIndex index) const;
  [[nodiscard]] std::span<const Vertex<D>> vertices() const { return vertices_; }
  [[nodiscard]] std::span<const Edge<D>> edges() const { return edges_; }

  void SetPose(VertexIndex index, const Pose<D>& pose);
  void SetFixed(VertexIndex index, bool fixed);
  // The current estimates, by dense index.
  [[nodiscard]] std::vector<Pose<D>> Poses() const;
  // Replaces every estimate; `poses` has one entry per vertex.
  void SetPoses(std::span<const Pose<D>> poses);

 private:
  std::vector<Vertex<D>> vertices_;
  std::vector<Edge<D>> edges_;
  std::unordered_map<KeyframeId, VertexIndex> index_of_;
};

using PoseGraph2 = PoseGraph<2>;
using PoseGraph3 = PoseGraph<3>;
// A graph whose dimension is known only at run time (the CLI reads either kind of file).
using AnyPoseGraph = std::variant<PoseGraph<2>, PoseGraph<3>>;

int Dimension(const AnyPoseGraph& graph);

// Vertex-to-vertex adjacency of a graph, ignoring edge direction and multiplicity.
struct Adjacency {
  std::vector<std::uint32_t> offsets;  // neighbours of v are targets[offsets[v] .. offsets[v+1])
  std::vector<VertexIndex> targets;
  [[nodiscard]] std::size_t num_vertices() const {
    return offsets.empty() ? 0 : offsets.size() - 1;
  }
};
template <int D>
Adjacency BuildAdjacency(const PoseGraph<D>& graph);
// The adjacency of n vertices joined by `edges` (pairs of distinct vertices below n; direction
// and repeats ignored), each vertex's neighbours ascending.
Adjacency AdjacencyFromEdges(std::size_t n,
                             const std::vector<std::pair<VertexIndex, VertexIndex>>& edges);

// Connected components: a label in [0, count) per vertex, labelled in order of first vertex.
struct Components {
  std::vector<std::uint32_t> label;
  std::uint32_t count = 0;
};
Components ConnectedComponents(const Adjacency& adjacency);

}  // namespace bdpgo

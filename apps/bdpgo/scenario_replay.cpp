#include "scenario_replay.hpp"

#include <bdpgo/core/assert.hpp>

namespace bdpgo::cli {

namespace {

// `options` at dimension D, which sets a pose's work: only the replay knows the graph's.
template <int D>
partition::IncrementalOptions AtDimension(partition::IncrementalOptions options) {
  options.repartition.dimension = D;
  return options;
}

}  // namespace

template <int D>
ScenarioReplay<D>::ScenarioReplay(const sim::Scenario<D>& scenario,
                                  const partition::IncrementalOptions& options)
    : scenario_(scenario),
      partitioner_(AtDimension<D>(options)),
      arrival_(scenario.graph.num_vertices(), kInvalidVertex) {}

template <int D>
partition::PartitionMetrics ScenarioReplay<D>::Metrics() const {
  return partition::ComputeMetrics(partitioner_.CurrentAdjacency(),
                                   partitioner_.partition(),
                                   partitioner_.options().repartition.PoseWork());
}

template <int D>
void ScenarioReplay<D>::Step() {
  BDPGO_ASSERT(!Done(), "the stream has ended");
  const sim::KeyframeEvent& event = scenario_.stream[next_];
  arrival_[event.vertex] = static_cast<VertexIndex>(next_);
  std::vector<VertexIndex> neighbours;
  neighbours.reserve(event.edges.size());
  for (EdgeIndex e : event.edges) {
    const Edge<D>& edge = scenario_.graph.edge(e);
    neighbours.push_back(arrival_[edge.from == event.vertex ? edge.to : edge.from]);
  }
  partitioner_.AddKeyframe(scenario_.graph.vertex(event.vertex).id.robot(), neighbours);
  ++next_;
}

template <int D>
PoseGraph<D> ScenarioReplay<D>::DeliveredGraph() const {
  PoseGraph<D> graph;
  for (std::size_t k = 0; k < next_; ++k) {
    const Vertex<D>& vertex = scenario_.graph.vertex(scenario_.stream[k].vertex);
    [[maybe_unused]] const auto added = graph.AddVertex(vertex.id, vertex.pose);
    BDPGO_ASSERT(added.ok(), "scenario keyframes are distinct");
    if (vertex.fixed) graph.SetFixed(static_cast<VertexIndex>(k), true);
  }
  for (std::size_t k = 0; k < next_; ++k) {
    for (EdgeIndex e : scenario_.stream[k].edges) {
      Edge<D> edge = scenario_.graph.edge(e);
      edge.from = arrival_[edge.from];
      edge.to = arrival_[edge.to];
      [[maybe_unused]] const auto added = graph.AddEdge(edge);
      BDPGO_ASSERT(added.ok(), "delivered edges join delivered keyframes");
    }
  }
  return graph;
}

template <int D>
std::vector<RobotId> ScenarioReplay<D>::Owners() const {
  const std::span<const partition::PartId> labels = partitioner_.partition().labels();
  return {labels.begin(), labels.end()};
}

template <int D>
std::vector<partition::PartId> ScenarioReplay<D>::LabelsByScenarioVertex() const {
  BDPGO_ASSERT(Done(), "every keyframe has a part only at the end");
  std::vector<partition::PartId> labels(scenario_.graph.num_vertices());
  for (VertexIndex v = 0; v < labels.size(); ++v)
    labels[v] = partitioner_.partition().part(arrival_[v]);
  return labels;
}

template <int D>
ReplayedGraph<D> ReplayAll(const sim::Scenario<D>& scenario,
                           partition::IncrementalOptions options,
                           partition::PartitionMethod method) {
  options.method = method;
  ScenarioReplay<D> replay(scenario, options);
  while (!replay.Done()) replay.Step();
  std::vector<VertexIndex> scenario_vertex;
  scenario_vertex.reserve(scenario.stream.size());
  for (const auto& keyframe : scenario.stream) scenario_vertex.push_back(keyframe.vertex);
  return {replay.DeliveredGraph(), replay.Owners(), std::move(scenario_vertex)};
}

template class ScenarioReplay<2>;
template class ScenarioReplay<3>;
template ReplayedGraph<2> ReplayAll(const sim::Scenario<2>&,
                                    partition::IncrementalOptions,
                                    partition::PartitionMethod);
template ReplayedGraph<3> ReplayAll(const sim::Scenario<3>&,
                                    partition::IncrementalOptions,
                                    partition::PartitionMethod);

}  // namespace bdpgo::cli

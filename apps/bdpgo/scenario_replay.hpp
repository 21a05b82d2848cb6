// Replaying a scenario's keyframe stream through the incremental partitioner, the way a swarm
// receives it: `bdpgo partition`, `bdpgo solve` (the partition at the end) and the solver
// benchmarks (the graph and partition every few keyframes) all step through it.
#pragma once

#include <span>
#include <vector>

#include <bdpgo/core/assert.hpp>
#include <bdpgo/partition/incremental_partitioner.hpp>
#include <bdpgo/partition/metrics.hpp>
#include <bdpgo/sim/scenario.hpp>

namespace bdpgo::cli {

template <int D>
class ScenarioReplay {
 public:
  ScenarioReplay(const sim::Scenario<D>& scenario, const partition::IncrementalOptions& options);

  [[nodiscard]] bool Done() const { return next_ == scenario_.stream.size(); }
  // Delivers the next keyframe and its edges to the partitioner.
  void Step();
  [[nodiscard]] std::size_t keyframes() const { return next_; }
  [[nodiscard]] const partition::IncrementalPartitioner& partitioner() const {
    return partitioner_;
  }
  // The robots' times at a DGS solve of the current partition, for its time feedback
  // (IncrementalPartitioner::ObserveDgsTimes).
  Status ObserveDgsTimes(std::span<const double> seconds_by_part) {
    return partitioner_.ObserveDgsTimes(seconds_by_part);
  }
  // The partition quality of the keyframes delivered so far, a pose's work at this dimension's.
  [[nodiscard]] partition::PartitionMetrics Metrics() const;

  // The graph of the keyframes delivered so far, in arrival order, with the edges delivered with
  // them and the scenario's initial values.
  [[nodiscard]] PoseGraph<D> DeliveredGraph() const;
  // The robot (part) of each delivered keyframe, in arrival order.
  [[nodiscard]] std::vector<RobotId> Owners() const;
  // The part of each scenario vertex (all delivered: call when Done()).
  [[nodiscard]] std::vector<partition::PartId> LabelsByScenarioVertex() const;

 private:
  const sim::Scenario<D>& scenario_;
  partition::IncrementalPartitioner partitioner_;
  std::vector<VertexIndex> arrival_;  // by scenario vertex; kInvalidVertex until delivered
  std::size_t next_ = 0;
};

// The whole stream replayed with `method`: the graph of every keyframe and their owners, the
// input of a distributed solve on the swarm's final partition. The graph is in arrival order, as
// the swarm holds it: the partitioner predicts DGS's work from that order (its first keyframe
// anchors the gauge), so a solve of the scenario's file order would anchor and order the blocks
// elsewhere than the balance assumed.
template <int D>
struct ReplayedGraph {
  PoseGraph<D> graph;
  std::vector<RobotId> owners;
  std::vector<VertexIndex> scenario_vertex;  // by arrival: the vertex in the scenario's graph

  // `by_arrival` (one per vertex of `graph`) in the scenario graph's vertex order.
  template <typename T>
  [[nodiscard]] std::vector<T> InScenarioOrder(std::span<const T> by_arrival) const {
    BDPGO_ASSERT(by_arrival.size() == scenario_vertex.size(), "one value per delivered vertex");
    std::vector<T> ordered(by_arrival.size());
    for (std::size_t k = 0; k < by_arrival.size(); ++k) ordered[scenario_vertex[k]] = by_arrival[k];
    return ordered;
  }
};
template <int D>
ReplayedGraph<D> ReplayAll(const sim::Scenario<D>& scenario,
                           partition::IncrementalOptions options,
                           partition::PartitionMethod method);

}  // namespace bdpgo::cli

// The pose-graph sub-problem of one robot (the paper's Eq. 2): the poses it owns, the poses of
// other robots that its separators reach (borrowed: read, never written), and its edges. Internal
// edges have both ends owned (odometry, loop closures and the connectivity fix's additional
// edges); separators have one end owned and one borrowed, and appear in both robots' problems.
#pragma once

#include <span>
#include <vector>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/core/status.hpp>

namespace bdpgo::solver {

struct RobotProblem {
  RobotId robot = 0;
  std::vector<VertexIndex> own;       // ascending
  std::vector<VertexIndex> borrowed;  // ascending
  std::vector<EdgeIndex> internal;    // ascending
  std::vector<EdgeIndex> separators;  // ascending
  std::vector<RobotId> neighbours;    // robots owning a borrowed pose, ascending
  std::size_t additional_edges = 0;   // internal edges of kind kAdditional
};

// The edge ends at the problem's own poses: two per internal edge, one per separator.
[[nodiscard]] inline std::size_t OwnEdgeEnds(const RobotProblem& problem) {
  return 2 * problem.internal.size() + problem.separators.size();
}

// One problem per robot 0..num_robots−1 (robots owning nothing get an empty one). `owner` holds
// the robot of every vertex. Fails, naming the vertex, if `owner` does not match the graph or
// names a robot ≥ num_robots.
template <int D>
Result<std::vector<RobotProblem>> SplitIntoRobots(const PoseGraph<D>& graph,
                                                  std::span<const RobotId> owner,
                                                  std::size_t num_robots);

// The connected components of one robot's part (by its internal edges), each as a problem of the
// same robot with the separators and borrowed poses of its own poses; ordered by first pose.
// `owner` is the partition `problem` came from.
template <int D>
std::vector<RobotProblem> SplitIntoComponents(const PoseGraph<D>& graph,
                                              const RobotProblem& problem,
                                              std::span<const RobotId> owner);

}  // namespace bdpgo::solver

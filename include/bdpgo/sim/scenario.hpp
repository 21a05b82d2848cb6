// Swarm scenarios: one dataset turned into N robots that explore it, each making keyframes along
// its own path, so the graph arrives as a stream of keyframes as it would in a real swarm.
//
// Paths. The dataset's vertices are ordered by a depth-first traversal from its first vertex,
// with each vertex's neighbours visited in a seeded random order; consecutive vertices of that
// order share an edge except where the traversal backtracks. The order is cut into N consecutive
// paths whose lengths are as uneven as the multiple-TSP paths of the paper (Baseline imbalance
// 6–83 there): weights log-uniform in [1, length_ratio], with one robot at each end of the range,
// so the longest path is about length_ratio times the shortest. Together the paths cover every
// vertex exactly once.
//
// Edges. Every dataset edge is kept. A path step between two vertices that share no edge gets a
// new odometry edge, measured from the initial values (or the ground truth when one is given),
// with the mean information of the dataset's odometry edges.
//
// Time. Timestamps are uniform along each path over a common span: the longest path makes `rate`
// keyframes per second, and every path ends at the same time. The keyframe stream is merged by
// time (ties by robot). Each edge is delivered with the later of its two keyframes.
#pragma once

#include <cstdint>
#include <string_view>
#include <variant>
#include <vector>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/core/status.hpp>

namespace bdpgo::sim {

// Where the odometry edges of path steps without a measurement come from (without ground truth;
// with it, always the truth).
enum class OdometrySource {
  kChordal,  // the dataset's chordal initialization: close to its optimum, like the optimized
             // poses the paper's scripts use
  kInitial,  // the dataset's initial values: their drift makes the new edges contradict the loop
             // closures (Intel's optimum F* grows from 394 to 1.3e5)
};
const char* ToString(OdometrySource source);
bool FromString(std::string_view name, OdometrySource* source);

// How the robots' paths cover the dataset: one walk over every vertex, cut into the paths. The
// paper's scripts solve a multiple-TSP with LKH-3 that charges 10^6 for a step between vertices
// without an edge and -10..10 for one along an edge, so its paths jump only where they must.
enum class PathCover {
  kDepthFirst,  // steps to a random neighbour: a jump at every backtrack (Cubicle: 725 of the
                // 5750 steps, seed 1)
  kWalk,        // steps to the neighbour with the fewest unvisited neighbours (Warnsdorff's
                // rule), ties at random: few jumps, like the paper's (Cubicle 97)
};
const char* ToString(PathCover cover);
bool FromString(std::string_view name, PathCover* cover);

struct ScenarioOptions {
  int robots = 10;  // ≥ 1, ≤ 256
  std::uint64_t seed = 1;
  double rate = 1.0;           // keyframes per second of the longest path, > 0
  double length_ratio = 40.0;  // longest over shortest path, ≥ 1
  int min_path_length = 3;     // keyframes, ≥ 1 (the paper's scripts use 3)
  OdometrySource odometry_source = OdometrySource::kChordal;
  PathCover paths = PathCover::kDepthFirst;
  [[nodiscard]] Status Validate() const;
};

struct KeyframeEvent {
  double time = 0.0;                    // seconds
  VertexIndex vertex = kInvalidVertex;  // in Scenario::graph
  std::vector<EdgeIndex> edges;         // delivered with this keyframe
};

template <int D>
struct Scenario {
  // The dataset with vertices renamed KeyframeId(robot, sequence) and the added odometry edges.
  PoseGraph<D> graph;
  std::vector<KeyframeEvent> stream;       // merged by time
  std::vector<VertexIndex> source_vertex;  // dataset index of each scenario vertex
  std::vector<std::size_t> path_lengths;   // keyframes per robot
  std::size_t added_odometry_edges = 0;
  ScenarioOptions options;
};

// `ground_truth`, if given, has the dataset's vertices in the same order.
template <int D>
Result<Scenario<D>> MakeScenario(const PoseGraph<D>& dataset,
                                 const ScenarioOptions& options,
                                 const PoseGraph<D>* ground_truth = nullptr);

using AnyScenario = std::variant<Scenario<2>, Scenario<3>>;

// MakeScenario for a graph whose dimension is known at run time.
Result<AnyScenario> MakeAnyScenario(const AnyPoseGraph& dataset, const ScenarioOptions& options);

}  // namespace bdpgo::sim

// The numbers `bdpgo info` prints about a graph.
#pragma once

#include <cstddef>
#include <map>

#include <nlohmann/json.hpp>

#include <bdpgo/core/pose_graph.hpp>

namespace bdpgo::cli {

struct GraphStatistics {
  int dimension = 0;
  std::size_t vertices = 0;
  std::size_t edges = 0;
  std::size_t components = 0;
  std::size_t odometry_edges = 0;
  std::size_t loop_closure_edges = 0;
  std::size_t additional_edges = 0;
  std::size_t fixed_vertices = 0;
  std::map<RobotId, std::size_t> vertices_per_robot;
};

GraphStatistics ComputeStatistics(const AnyPoseGraph& graph);
nlohmann::json ToJson(const GraphStatistics& statistics);
// A few aligned lines for people.
void PrintStatistics(const GraphStatistics& statistics);

}  // namespace bdpgo::cli

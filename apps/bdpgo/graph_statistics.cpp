#include "graph_statistics.hpp"

#include <fmt/format.h>

namespace bdpgo::cli {
namespace {

template <int D>
GraphStatistics Compute(const PoseGraph<D>& graph) {
  GraphStatistics s;
  s.dimension = D;
  s.vertices = graph.num_vertices();
  s.edges = graph.num_edges();
  s.components = ConnectedComponents(BuildAdjacency(graph)).count;
  for (const Vertex<D>& v : graph.vertices()) {
    ++s.vertices_per_robot[v.id.robot()];
    if (v.fixed) ++s.fixed_vertices;
  }
  for (const Edge<D>& e : graph.edges()) {
    switch (e.kind) {
      case EdgeKind::kOdometry:
        ++s.odometry_edges;
        break;
      case EdgeKind::kLoopClosure:
        ++s.loop_closure_edges;
        break;
      case EdgeKind::kAdditional:
        ++s.additional_edges;
        break;
    }
  }
  return s;
}

}  // namespace

GraphStatistics ComputeStatistics(const AnyPoseGraph& graph) {
  return std::visit([](const auto& g) { return Compute(g); }, graph);
}

nlohmann::json ToJson(const GraphStatistics& s) {
  nlohmann::json robots = nlohmann::json::object();
  for (const auto& [robot, count] : s.vertices_per_robot) robots[std::to_string(robot)] = count;
  return {{"dimension", s.dimension},
          {"vertices", s.vertices},
          {"edges", s.edges},
          {"components", s.components},
          {"robots", s.vertices_per_robot.size()},
          {"vertices_per_robot", robots},
          {"odometry_edges", s.odometry_edges},
          {"loop_closure_edges", s.loop_closure_edges},
          {"additional_edges", s.additional_edges},
          {"fixed_vertices", s.fixed_vertices}};
}

void PrintStatistics(const GraphStatistics& s) {
  fmt::print("  dimension    {}D\n", s.dimension);
  fmt::print("  vertices     {}\n", s.vertices);
  fmt::print("  edges        {} ({} odometry, {} loop closures",
             s.edges,
             s.odometry_edges,
             s.loop_closure_edges);
  if (s.additional_edges > 0) fmt::print(", {} additional", s.additional_edges);
  fmt::print(")\n");
  fmt::print("  robots       {}", s.vertices_per_robot.size());
  if (s.vertices_per_robot.size() > 1) {
    std::string counts;
    for (const auto& [robot, count] : s.vertices_per_robot) {
      counts += fmt::format("{}{}: {}", counts.empty() ? "" : ", ", robot, count);
    }
    fmt::print(" (vertices per robot: {})", counts);
  }
  fmt::print("\n  components   {}\n", s.components);
  if (s.fixed_vertices > 0) fmt::print("  fixed        {}\n", s.fixed_vertices);
}

}  // namespace bdpgo::cli

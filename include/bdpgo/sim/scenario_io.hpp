// Scenario files: a g2o file of the scenario graph (vertex ids KeyframeId(robot, sequence)) with
// the keyframe stream in SCENARIO_* records, so that every command that reads a dataset reads a
// scenario as its graph, and the partitioner replays exactly the same stream.
//
//   # bdpgo scenario 1
//   SCENARIO_INFO robots 10 seed 1 rate 1 length_ratio 40 min_path_length 3 added_odometry_edges
//   583 SCENARIO_KEYFRAME <time s> <vertex id> <dataset vertex index>      (one per keyframe, by
//   time) VERTEX_… / EDGE_… / FIX records of the scenario graph
//
// Edges are delivered with the later of their keyframes, as when the scenario was made.
#pragma once

#include <filesystem>
#include <variant>

#include <bdpgo/sim/scenario.hpp>

namespace bdpgo::sim {

// True when the file starts with the scenario header line.
bool IsScenarioFile(const std::filesystem::path& path);

template <int D>
Status WriteScenarioFile(const Scenario<D>& scenario, const std::filesystem::path& path);

// Errors name file:line: a keyframe naming an unknown vertex, a vertex without a keyframe or with
// two, times out of order, a malformed record.
Result<AnyScenario> ReadScenarioFile(const std::filesystem::path& path);

}  // namespace bdpgo::sim

// What `bdpgo agent` leaves in its --out folder: report.json (written every status period and at
// exit), and at exit the robot's graph at its optimized poses (graph.g2o) and the partition
// (partition.csv: keyframe id, robot, sequence, part).
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include <bdpgo/net_lcm/lcm_transport.hpp>
#include <bdpgo/swarm/agent.hpp>

namespace bdpgo::cli {

// A partition this robot took, with when (wall clock).
struct PartitionChange {
  swarm::PartitionStamp stamp;
  std::vector<RobotId> members;
  double unix_s = 0.0;
};

// How the process is doing, beside the agent's own state.
struct AgentRun {
  double started = 0.0;            // steady seconds
  double unix_minus_steady = 0.0;  // wall clock − steady clock, to report wall times
  std::size_t front_end_keyframes = 0;
  std::size_t front_end_rejected = 0;  // keyframes the agent refused (named in the log)
  bool authenticated = false;
  std::string exit_reason = "running";      // "idle" or "signal" at exit
  std::vector<PartitionChange> partitions;  // every change, oldest first
};

// A hash of the sorted keyframe ids, as 16 hex digits: equal on agents holding the same set.
std::string KeyframesDigest(const std::vector<KeyframeId>& sorted_ids);

template <int D>
nlohmann::json AgentReportJson(const swarm::Agent<D>& agent,
                               const net_lcm::LcmTransport<D>& transport,
                               const AgentRun& run,
                               double now);

// Writes report.json by a rename, so a reader never sees half of it.
Status WriteReport(const nlohmann::json& report, const std::filesystem::path& folder);

// graph.g2o and partition.csv.
template <int D>
Status WriteAgentState(const swarm::Agent<D>& agent, const std::filesystem::path& folder);

}  // namespace bdpgo::cli

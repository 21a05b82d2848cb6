// A swarm of N agents (swarm/agent.hpp) over a SimNetwork, fed by a scenario: each robot's
// keyframes reach its agent at their scenario times, robots tick every `tick_s` (staggered), fail
// and lose links on schedule. After the last keyframe the run goes on until every sub-swarm has
// optimized all it holds (see SimulationOptions::settle_s), then the report describes each
// sub-swarm the network has at the end: its members, the keyframes its graph holds out of all that
// were made, whether that graph is connected, and its cost against the centralized optimum on the
// same keyframes. Everything is simulated time and one seeded generator, so the same inputs give
// the same report (wall times aside).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <bdpgo/sim/scenario.hpp>
#include <bdpgo/sim/sim_network.hpp>
#include <bdpgo/swarm/agent.hpp>

namespace bdpgo::sim {

struct RobotFailure {
  RobotId robot = 0;
  double time_s = 0.0;
};

struct LinkCut {
  RobotId robot = 0;
  double from_s = 0.0;
  double to_s = 0.0;  // restored then
};

struct SimulationOptions {
  swarm::AgentOptions agent;  // id and swarm_size are set per robot
  NetworkOptions network;
  std::vector<RobotFailure> failures;
  std::vector<LinkCut> cuts;
  double tick_s = 0.05;
  // After the last keyframe the run goes on for at least settle_s, then until every sub-swarm's
  // main robot has completed a DPGO session started after that keyframe, or settle_limit_s.
  double settle_s = 10.0;
  double settle_limit_s = 300.0;
  bool central_reference = true;  // solve each sub-swarm's graph centrally for its optimum
  [[nodiscard]] Status Validate(std::size_t robots) const;
};

struct SubswarmReport {
  std::vector<RobotId> members;
  std::size_t keyframes = 0;             // in its main robot's graph
  std::vector<KeyframeId> keyframe_ids;  // those keyframes, ascending
  std::size_t edges = 0;
  bool connected = false;
  bool members_agree = false;  // same keyframes and the same parts on every member
  // The heaviest part's predicted DGS work over the mean (partition/factor_work.hpp), of the
  // main robot's graph and parts: what the factor balance evens (AgentOptions::factor_balance).
  double predicted_work_balance = 0.0;
  double final_cost = 0.0;    // chordal, SE-Sync weights, of the main robot's estimates
  double optimum_cost = 0.0;  // the central solver's on the same graph (0 if not solved)
  double relative_gap = 0.0;  // (final − optimum) / optimum
};

struct AgentReport {
  RobotId robot = 0;
  bool alive = true;
  std::size_t keyframes = 0;  // in its sub-swarm graph
  std::uint64_t keyframes_digest = 0;
  std::uint64_t partition_digest = 0;
  swarm::PartitionStamp partition;
  swarm::AgentStatistics statistics;
};

struct SimulationReport {
  std::size_t robots = 0;
  std::string method;
  std::string solver;
  std::string network;
  std::vector<SubswarmReport> subswarms;
  std::vector<AgentReport> agents;
  std::size_t total_keyframes = 0;  // made by the robots
  double coverage_min = 0.0;        // smallest keyframes/total over live agents
  std::size_t dropped_invalid_messages = 0;
  std::size_t dpgo_sessions = 0;  // started by main robots
  std::size_t repartitions = 0;
  std::map<std::string, TrafficCount> traffic;
  double simulated_s = 0.0;
  double wall_s = 0.0;
};

// `progress` (may be empty) is told the fraction of simulated time done, now and then.
template <int D>
Result<SimulationReport> SimulateSwarm(const Scenario<D>& scenario,
                                       const SimulationOptions& options,
                                       const std::function<void(double)>& progress = {});

// The edges a keyframe event delivers, as the robot's front end hands them to its agent (the
// simulator, and bdpgo replay for a real agent).
template <int D>
std::vector<swarm::EdgeRecord<D>> EventEdges(const Scenario<D>& scenario,
                                             const KeyframeEvent& event);

}  // namespace bdpgo::sim

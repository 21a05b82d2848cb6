// The options of the BDPGO agent that `bdpgo simulate` (every simulated robot) and `bdpgo agent`
// (one real robot) share, so the two cannot drift apart.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include <bdpgo/swarm/agent.hpp>

namespace bdpgo::cli {

struct AgentCliOptions {
  swarm::AgentOptions agent;
  std::string method = "proposed";
  std::string solver = "dgs";
  std::string weights = "information";
  double dgs_threshold = swarm::SessionOptions{}.rotation_threshold;
};

// --method, --solver, --weights, --solve-period, --interval, --round-timeout, --dgs-threshold,
// --relaxation, --asapp-duration.
void AddAgentOptions(CLI::App* command, AgentCliOptions* options);

// Puts the parsed names into options->agent (the parser checked them).
void FinishAgentOptions(AgentCliOptions* options);

}  // namespace bdpgo::cli

// A swarm simulation's report for people (tables) and for programs (JSON), shared by
// `bdpgo simulate` and `bdpgo bench split`.
#pragma once

#include <nlohmann/json.hpp>

#include <bdpgo/sim/swarm_simulation.hpp>

namespace bdpgo::cli {

nlohmann::json SimulationJson(const sim::SimulationReport& report);
void PrintSimulation(const sim::SimulationReport& report);

}  // namespace bdpgo::cli

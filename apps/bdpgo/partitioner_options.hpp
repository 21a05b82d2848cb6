// The options of the incremental partitioner, shared by `bdpgo partition` and
// `bdpgo bench partition` so the two cannot drift apart.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include <bdpgo/partition/incremental_partitioner.hpp>
#include <bdpgo/sim/scenario.hpp>

namespace bdpgo::cli {

struct PartitionerOptions {
  sim::ScenarioOptions scenario;
  partition::IncrementalOptions incremental;
  std::string backend = "scotch";
};

// --robots, --seed, --backend, --interval, --growth-trigger, --fennel-nu, --current-capacity,
// --migration-cost, --tolerance.
void AddPartitionerOptions(CLI::App* command, PartitionerOptions* options);

// Completes the incremental options from the parsed ones (parts = robots, the backend, the seed)
// and validates both sets.
Status FinishPartitionerOptions(PartitionerOptions* options);

}  // namespace bdpgo::cli

// The options of the incremental partitioner, shared by `bdpgo partition` and
// `bdpgo bench partition` so the two cannot drift apart.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include <bdpgo/io/g2o.hpp>
#include <bdpgo/partition/incremental_partitioner.hpp>
#include <bdpgo/sim/scenario.hpp>

namespace bdpgo::cli {

struct PartitionerOptions {
  sim::ScenarioOptions scenario;
  partition::IncrementalOptions incremental;
  bool paper_rule = false;      // start from IncrementalOptions::PaperRule
  std::string backend;          // empty: the default of the rule
  std::string fennel_capacity;  // "current", "expected" or empty: the default of the rule
  std::string balance;          // "poses", "work" or empty: the default below
  // What sizes a part when --balance is not given, on bdpgo's rule and when neither
  // --work-tolerance nor --factor-tolerance asks for another balance: the commands that run
  // ASAPP or DGS set kWork (their robots' times follow their work, docs/partition.md).
  partition::PartSize default_part_size = partition::PartSize::kPoses;
  // Whose work a part's work is, wherever the work is balanced: the solver's that runs.
  partition::WorkModel work_model = partition::WorkModel::kAsapp;
};

// --robots, --seed, --paper-rule, --backend, --interval, --growth-trigger, --fennel-nu,
// --fennel-max-imbalance, --fennel-capacity, --balance, the work and factor balances,
// --migration-cost, --tolerance. --paper-rule excludes the options that tune bdpgo's rule.
void AddPartitionerOptions(CLI::App* command, PartitionerOptions* options);

// What sizes the parts of `solver`'s swarm when nothing else says: the distributed solvers'
// robots take as long as their work, so parts of even work even their times; the central solver
// keeps the paper's poses.
partition::PartSize DefaultPartSize(const std::string& solver);

// Whose work the partitioner balances for `solver`: DGS's, or else ASAPP's.
partition::WorkModel WorkModelFor(const std::string& solver);

// ", parts sized by their DGS work" (or ASAPP work) for work-sized parts, else nothing: for a
// table's title.
std::string DescribePartSize(const partition::RepartitionOptions& options);

// --odometry chordal|initial, the source of the scenario's added odometry edges.
void AddOdometryOption(CLI::App* command, sim::ScenarioOptions* options);

// Completes the incremental options from the parsed ones (the rule, parts = robots, the backend,
// the seed) and validates both sets. The method must be set before.
Status FinishPartitionerOptions(PartitionerOptions* options);

// The options of scenario `offset` of a benchmark over several seeds: the scenario's seed and the
// repartitioner's both advanced by `offset` (FinishPartitionerOptions must have run).
PartitionerOptions WithSeedOffset(const PartitionerOptions& options, int offset);

// The scenario a command runs on: a scenario file replays its own stream (the partitioner must
// have one part per robot of it, and takes the seed it was made with, so a replay matches the
// original run); a dataset gets a fresh scenario from `options`. Errors name the file.
Result<sim::AnyScenario> LoadScenario(const std::string& path,
                                      const io::ReadOptions& read,
                                      PartitionerOptions* options);

// The backend that runs, by name ("metis" for the metis method).
std::string BackendName(const partition::IncrementalOptions& options);

}  // namespace bdpgo::cli

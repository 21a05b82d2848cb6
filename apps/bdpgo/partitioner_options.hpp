// The options of the incremental partitioner, shared by `bdpgo partition` and
// `bdpgo bench partition` so the two cannot drift apart.
#pragma once

#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <bdpgo/io/g2o.hpp>
#include <bdpgo/partition/incremental_partitioner.hpp>
#include <bdpgo/sim/scenario.hpp>
#include <bdpgo/solver/dgs.hpp>

namespace bdpgo::cli {

// How a command balances its parts unless its options say otherwise: what sizes a part, and the
// factor balance's tolerance (0: off).
struct PartBalance {
  partition::PartSize part_size = partition::PartSize::kPoses;
  double factor_tolerance = 0.0;
};
inline constexpr double kDgsFactorTolerance = 0.03;
// With the robots' measured times (IncrementalOptions::time_feedback) the corrected prediction is
// close enough to the times that a tighter balance pays (docs/partition.md, "A tighter tolerance
// with the feedback"); without them the prediction's residual holds utilization and 0.015 gains
// nothing over kDgsFactorTolerance.
inline constexpr double kDgsFeedbackFactorTolerance = 0.015;

struct PartitionerOptions {
  sim::ScenarioOptions scenario;
  partition::IncrementalOptions incremental;
  bool paper_rule = false;      // start from IncrementalOptions::PaperRule
  std::string backend;          // empty: the default of the rule
  std::string fennel_capacity;  // "current", "expected" or empty: the default of the rule
  std::string balance;          // "poses", "work" or empty: the default below
  // The balance when --balance is not given, on bdpgo's rule and when neither --work-tolerance
  // nor --factor-tolerance asks for another: the commands that run a solver set the solver's
  // (DefaultBalance).
  PartBalance default_balance;
  // Whose work a part's work is, wherever the work is balanced: the solver's that runs.
  partition::WorkModel work_model = partition::WorkModel::kAsapp;
};

// --robots, --seed, --paper-rule, --backend, --interval, --growth-trigger, --fennel-nu,
// --fennel-max-imbalance, --fennel-capacity, --balance, the work and factor balances,
// --migration-cost, --tolerance. --paper-rule excludes the options that tune bdpgo's rule.
void AddPartitionerOptions(CLI::App* command, PartitionerOptions* options);

// How `solver`'s swarm balances its parts when nothing else says, so that its robots take about
// as long (docs/partition.md): ASAPP's robots take as long as their work, so its parts are sized
// by it; a DGS robot's time follows its factor's fill, so the parts keep the paper's pose counts
// and the factor balance then evens their predicted DGS work to kDgsFactorTolerance; the central
// solver keeps the paper's pose counts.
PartBalance DefaultBalance(const std::string& solver);

// Sets `solver`'s default balance and work model on `options`, before FinishPartitionerOptions.
void UseSolverDefaults(const std::string& solver, PartitionerOptions* options);

// The factor balance predicts how DGS factors (FactorBalanceOptions::flagged_pose_stage): with
// its translation stage or without flagged initialization every block factors its pose stage
// once.
void MatchDgsFactorizations(const solver::DgsOptions& dgs, PartitionerOptions* options);

// ", parts sized by their DGS work" (or ASAPP work) for work-sized parts, ", parts balanced by
// their predicted DGS work (--factor-tolerance T)" for factor-balanced ones, else nothing: for a
// table's title.
std::string DescribeBalance(const partition::IncrementalOptions& options);

// The balance `options` partition with, for a command's JSON: "part_size", "work_model" and
// "factor_tolerance".
nlohmann::json BalanceJson(const partition::IncrementalOptions& options);

// "walk paths up to 40x apart": the scenario's path cover and length ratio, for a table's title.
std::string DescribePaths(const sim::ScenarioOptions& options);

// --odometry chordal|initial, the source of the scenario's added odometry edges.
void AddOdometryOption(CLI::App* command, sim::ScenarioOptions* options);

// --paths, how the scenario's robot paths cover the dataset, and --length-ratio, how far apart
// the longest and shortest are.
void AddPathOptions(CLI::App* command, sim::ScenarioOptions* options);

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

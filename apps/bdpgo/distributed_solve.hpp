// A distributed solve as the CLI and the benchmarks run it: the connectivity fix of the
// partition when asked for, DGS or ASAPP, and optionally the central solver on the same graph for
// the optimum F* the result is measured against.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/solver/asapp.hpp>
#include <bdpgo/solver/dgs.hpp>

namespace bdpgo::cli {

// How many runs the CLI times a DGS solve by (DgsOptions::timing_repeats): three runs' median
// time a robot's round where one run's does not. On Intel's protocol, the robots' totals of two
// runs of one solve differed by 9 % rms, and one run's utilization was 0.79 where the median of
// three runs' was 0.87 (docs/solvers.md).
inline constexpr int kCliDgsTimingRepeats = 3;
// And a short solve by as many runs as fit in 40 ms (DgsOptions::timing_budget_s): Intel's
// solves, whose runs take about a millisecond, by 15; Manhattan's by about 9; the long solves of
// the 3D datasets by 3 still.
inline constexpr double kCliDgsTimingBudgetSeconds = 0.04;

// The library's DGS options, timed as the CLI times them.
inline solver::DgsOptions CliDgsOptions() {
  solver::DgsOptions dgs;
  dgs.timing_repeats = kCliDgsTimingRepeats;
  dgs.timing_budget_s = kCliDgsTimingBudgetSeconds;
  return dgs;
}

struct DistributedOptions {
  std::string solver = "dgs";                // "dgs" or "asapp"
  solver::DgsOptions dgs = CliDgsOptions();  // also ASAPP's initialization
  solver::AsappOptions asapp;
  // Solve the graph with the connectivity fix's composed edges (ConnectParts), as the paper's
  // DGS does. bdpgo's DGS needs them only with whole parts as blocks (DgsOptions::robot_blocks,
  // which turns them on): its component blocks solve an unconnected part as it is, and the
  // composed edges, which repeat what the graph's own edges say, only pull the solution off the
  // graph's optimum (solvers.md).
  bool connect_parts = false;
};

// The central chordal optimum of a graph (SE-Sync weights), the yardstick of the gap.
struct CentralReference {
  double optimum_chordal = 0.0;
  double time_s = 0.0;  // Ceres LM, one thread, from the chordal initialization
  // An F* at or below this is zero but for round-off: the graph's edges agree (a noise-free
  // graph), and a gap relative to it would be one round-off error over another.
  double round_off_floor = 0.0;

  // (F − F*)/F*, the relative gap of a chordal cost F to the optimum; none where F* is zero but
  // for round-off.
  [[nodiscard]] std::optional<double> Gap(double cost) const;
};

template <int D>
struct DistributedRun {
  solver::Summary summary;  // costs on the graph as given (without the additional edges)
  std::vector<Pose<D>> poses;
  // ASAPP's costs at its checkpoints (AsappOptions::checkpoints_s), on the graph as given.
  std::vector<std::pair<double, solver::Costs>> checkpoints;
};

// `owner` has one robot per vertex of `graph`. With `connect_parts` (or whole parts as DGS's
// blocks) the additional edges of ConnectParts join the graph the solver sees; the costs are
// always those of `graph`.
template <int D>
Result<DistributedRun<D>> SolveDistributed(const PoseGraph<D>& graph,
                                           std::span<const RobotId> owner,
                                           std::size_t robots,
                                           const DistributedOptions& options);

// --connect-parts, DistributedOptions::connect_parts.
void AddConnectPartsFlag(CLI::App* command, DistributedOptions* options);
// --timing-repeats and --timing-budget: DgsOptions::timing_repeats and timing_budget_s.
void AddTimingRunsOptions(CLI::App* command, DistributedOptions* options);
// --no-flagged-init, --coarse-correction and --translation-stage: DgsOptions::
// flagged_initialization, coarse_correction and translation_stage, the variants of DGS beyond the
// paper's.
void AddDgsVariantFlags(CLI::App* command, DistributedOptions* options);

template <int D>
Result<CentralReference> SolveCentralReference(const PoseGraph<D>& graph);

// The JSON of a distributed solve (keys in README.md); `reference` adds the gap to F*.
nlohmann::json DistributedJson(const solver::Summary& summary,
                               const std::optional<CentralReference>& reference);

// Writes robot, step, ms for every step of every robot (DistributedStatistics::step_time_s).
Status WriteStepTimes(const solver::DistributedStatistics& statistics, const std::string& path);

// The human summary of DistributedJson's document.
void PrintDistributedSummary(const nlohmann::json& j);

}  // namespace bdpgo::cli

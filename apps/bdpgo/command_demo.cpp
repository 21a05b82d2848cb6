#include <memory>

#include <fmt/format.h>

#include <bdpgo/io/generators.hpp>
#include <bdpgo/partition/metrics.hpp>
#include <bdpgo/sim/scenario.hpp>
#include <bdpgo/solver/central.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "distributed_solve.hpp"
#include "graph_statistics.hpp"
#include "partitioner_options.hpp"
#include "scenario_replay.hpp"
#include "solve_report.hpp"

namespace bdpgo::cli {
namespace {

// The embedded default: the paper's Grid at 12³ poses, which solves in seconds; --side 20 gives
// the paper's full 8000-pose Grid.
io::Grid3dOptions DemoDataset() {
  io::Grid3dOptions options;
  options.side = 12;
  return options;
}

struct DemoOptions {
  io::Grid3dOptions dataset = DemoDataset();
  int num_threads = 1;
  CommonOptions common;
};

// The swarm part of the demo: 10 robots make the dataset's keyframes, the stream is partitioned
// by the Baseline rule and by BDPGO, and DGS solves the whole graph on each partition.
Result<nlohmann::json> RunSwarm(const io::GeneratedDataset<3>& data, std::uint64_t seed) {
  sim::ScenarioOptions scenario_options;
  scenario_options.seed = seed;
  Result<sim::Scenario<3>> scenario =
      sim::MakeScenario(data.noisy, scenario_options, &data.ground_truth);
  if (!scenario.ok()) return scenario.status();
  Result<CentralReference> central = SolveCentralReference(scenario->graph);
  if (!central.ok()) return central.status();
  // Information weights, so that DGS minimizes the cost F* is the optimum of.
  DistributedOptions distributed;
  distributed.dgs.weighting = ChordalWeighting::kSeSync;
  nlohmann::json rows = nlohmann::json::array();
  for (partition::PartitionMethod method :
       {partition::PartitionMethod::kBaseline, partition::PartitionMethod::kProposed}) {
    partition::IncrementalOptions incremental;
    incremental.method = method;
    incremental.repartition.seed = seed;
    // The balance `solve --solver dgs` gives DGS's parts.
    incremental.factor_balance.tolerance = DefaultBalance("dgs").factor_tolerance;
    ScenarioReplay<3> replay(*scenario, incremental);
    while (!replay.Done()) replay.Step();
    const partition::PartitionMetrics metrics = replay.Metrics();
    Result<DistributedRun<3>> run = SolveDistributed(
        replay.DeliveredGraph(), replay.Owners(), incremental.num_parts, distributed);
    if (!run.ok()) return run.status();
    nlohmann::json row = DistributedJson(run->summary, *central);
    row["partition"] = partition::ToString(method);
    row["imbalance"] = metrics.imbalance;
    row["cut"] = metrics.cut;
    rows.push_back(row);
  }
  return rows;
}

void PrintSwarm(const nlohmann::json& rows) {
  fmt::print(
      "\nA swarm of 10 robots makes the same keyframes (paths of uneven length); DGS "
      "(information weights) on the partition of the stream (DGS's default balance):\n");
  fmt::print("  {:<10} {:>9} {:>7} {:>12} {:>8} {:>10} {:>12}\n",
             "partition",
             "imbalance",
             "cut",
             "DGS time ms",
             "util. %",
             "sweeps",
             "gap to F* %");
  for (const nlohmann::json& r : rows) {
    const nlohmann::json& gap = r["chordal_gap"];  // null where F* is zero but for round-off
    fmt::print("  {:<10} {:>9.2f} {:>7.3f} {:>12.2f} {:>8.1f} {:>10} {:>12}\n",
               r["partition"].get<std::string>(),
               r["imbalance"].get<double>(),
               r["cut"].get<double>(),
               r["time_ms"].get<double>(),
               100.0 * r["utilization"].get<double>(),
               r["iterations"].get<int>(),
               gap.is_null() ? std::string("-") : fmt::format("{:.3f}", 100.0 * gap.get<double>()));
  }
}

int RunDemo(const DemoOptions& options) {
  Result<io::GeneratedDataset<3>> data = io::GenerateGrid3d(options.dataset);
  if (!data.ok()) return ReportError(data.status());
  Result<nlohmann::json> swarm = RunSwarm(*data, options.dataset.seed);
  if (!swarm.ok()) return ReportError(swarm.status());
  PoseGraph<3>& graph = data->noisy;
  const std::vector<Pose<3>> truth = data->ground_truth.Poses();
  const std::vector<Pose<3>> input = graph.Poses();

  solver::CentralOptions central;
  central.num_threads = options.num_threads;
  Result<solver::Summary> summary = solver::SolveCentral(&graph, central);
  if (!summary.ok()) return ReportError(summary.status());
  const GroundTruthErrors errors{*solver::ComputeTrajectoryError<3>(input, truth),
                                 *solver::ComputeTrajectoryError<3>(graph.Poses(), truth)};
  const GraphStatistics statistics = ComputeStatistics(AnyPoseGraph(graph));
  if (options.common.json) {
    nlohmann::json document = ToJson(*summary, errors);
    document["dataset"] = ToJson(statistics);
    document["dataset"]["type"] = "grid3d";
    document["dataset"]["seed"] = options.dataset.seed;
    document["swarm"] = *swarm;
    PrintJson(document);
  } else {
    fmt::print("bdpgo demo: a {}^3 Grid like the paper's, generated (seed {})\n",
               options.dataset.side,
               options.dataset.seed);
    PrintStatistics(statistics);
    fmt::print("\nCentralized reference solve (Ceres Levenberg-Marquardt):\n");
    PrintSummary(*summary, errors);
    fmt::print(
        "\nDead reckoning left the trajectory {:.2f} m (RMS) from the truth; the optimized "
        "graph is {:.3f} m from it.\n",
        errors.input.translation_rmse,
        errors.final.translation_rmse);
    PrintSwarm(*swarm);
  }
  return summary->IsSolutionUsable() ? kExitOk : kExitFailure;
}

}  // namespace

void AddDemoCommand(CLI::App* app, int* exit_code) {
  auto options = std::make_shared<DemoOptions>();
  CLI::App* command = app->add_subcommand("demo",
                                          "Generate the default dataset and solve it\n"
                                          "  e.g. bdpgo demo --side 20   (the paper's full Grid)");
  AddSeedOption(command, &options->dataset.seed, "Seed of the generated dataset");
  command->add_option("--side", options->dataset.side, "Lattice points per axis of the Grid")
      ->capture_default_str();
  command->add_option("--threads", options->num_threads, "Threads for Ceres")
      ->capture_default_str();
  AddCommonOptions(command, &options->common);
  command->callback([options, exit_code] { *exit_code = RunDemo(*options); });
}

}  // namespace bdpgo::cli

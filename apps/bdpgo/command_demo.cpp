#include <memory>

#include <fmt/format.h>

#include <bdpgo/io/generators.hpp>
#include <bdpgo/solver/central.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "graph_statistics.hpp"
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

int RunDemo(const DemoOptions& options) {
  Result<io::GeneratedDataset<3>> data = io::GenerateGrid3d(options.dataset);
  if (!data.ok()) return ReportError(data.status());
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
  }
  return summary->IsSolutionUsable() ? kExitOk : kExitFailure;
}

}  // namespace

void AddDemoCommand(CLI::App* app, int* exit_code) {
  auto options = std::make_shared<DemoOptions>();
  CLI::App* command = app->add_subcommand("demo", "Generate the default dataset and solve it");
  command->add_option("--seed", options->dataset.seed, "Seed of the generated dataset")
      ->capture_default_str();
  command->add_option("--side", options->dataset.side, "Lattice points per axis of the Grid")
      ->capture_default_str();
  command->add_option("--threads", options->num_threads, "Threads for Ceres")
      ->capture_default_str();
  AddCommonOptions(command, &options->common);
  command->callback([options, exit_code] { *exit_code = RunDemo(*options); });
}

}  // namespace bdpgo::cli

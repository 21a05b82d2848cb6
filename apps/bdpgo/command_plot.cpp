// `bdpgo plot`: the command line of the plots (plots.hpp).
#include <memory>
#include <variant>

#include <fmt/format.h>

#include "cli_common.hpp"
#include "commands.hpp"
#include "plots.hpp"
#include "scenario_replay.hpp"

namespace bdpgo::cli {
namespace {

int RunPlot(PlotOptions options) {
  if (options.method != "both") {
    partition::PartitionMethod method{};
    if (!partition::FromString(options.method, &method)) {
      return ReportError(Status::InvalidArgument(fmt::format("--method {}", options.method)));
    }
    options.partitioner.incremental.method = method;
  }
  if (const Status s = FinishPartitionerOptions(&options.partitioner); !s.ok())
    return ReportError(s);
  Result<sim::AnyScenario> scenario =
      LoadScenario(options.path, options.read, &options.partitioner);
  if (!scenario.ok()) return ReportError(scenario.status());
  const Status s = std::visit(
      [&](const auto& sc) {
        if (options.kind == "metrics") return PlotMetrics(sc, options);
        if (options.kind == "subswarms") return PlotSubswarms(sc, options);
        if (options.kind == "convergence") return PlotConvergence(sc, options);
        return PlotPartition(sc, options);
      },
      *scenario);
  if (!s.ok()) return ReportError(s);
  fmt::print("wrote {}\n", options.output);
  return kExitOk;
}

}  // namespace

void AddPlotCommand(CLI::App* app, int* exit_code) {
  auto options = std::make_shared<PlotOptions>();
  CLI::App* command = app->add_subcommand(
      "plot",
      "Draw the final partition of a swarm scenario, coloured by robot (the paper's Fig. 3)\n"
      "  e.g. bdpgo plot ../shared/datasets/torus3D.g2o --robots 10 -o torus.svg\n"
      "       bdpgo plot intel.g2o --method proposed -o intel.png\n"
      "       bdpgo plot intel.g2o --kind metrics -o intel_metrics.svg\n"
      "       bdpgo plot intel.g2o --kind subswarms --seed 2 -o intel_split.png");
  command->add_option("path", options->path, "g2o file, multi-robot folder, or scenario file")
      ->required();
  command
      ->add_option("--kind",
                   options->kind,
                   "partition: the final parts on the graph; metrics: imbalance, cut and volume "
                   "after every keyframe, Baseline, NoFennel and Proposed; subswarms: each "
                   "sub-swarm's graph after a simulation over an ad hoc network (Fig. 4); "
                   "convergence: cost against time for DGS and ASAPP")
      ->check(CLI::IsMember({"partition", "metrics", "subswarms", "convergence"}))
      ->capture_default_str();
  std::vector<std::string> methods = partition::PartitionMethodNames();
  methods.push_back("both");
  command
      ->add_option("--method", options->method, "A partition method, or both (Baseline, Proposed)")
      ->check(CLI::IsMember(methods))
      ->capture_default_str();
  command->add_option("--range", options->range_m, "subswarms: the ad hoc radio range, m")
      ->capture_default_str();
  command
      ->add_option("--time-budget", options->time_budget_s, "convergence: ASAPP simulated seconds")
      ->check(Above(0))
      ->capture_default_str();
  command->add_option("-o,--output", options->output, "OUT.svg, or OUT.png (rsvg-convert)")
      ->required();
  AddPartitionerOptions(command, &options->partitioner);
  command->callback([options, exit_code] { *exit_code = RunPlot(*options); });
}

}  // namespace bdpgo::cli

// `bdpgo scenario`: turn a dataset into a swarm scenario file and describe it.
#include <algorithm>
#include <memory>

#include <fmt/format.h>

#include <bdpgo/sim/scenario_io.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "partitioner_options.hpp"

namespace bdpgo::cli {
namespace {

struct ScenarioCommandOptions {
  std::string path;
  std::string output;
  sim::ScenarioOptions scenario;
  io::ReadOptions read;
  CommonOptions common;
};

template <int D>
nlohmann::json Describe(const sim::Scenario<D>& s) {
  const auto [shortest, longest] =
      std::minmax_element(s.path_lengths.begin(), s.path_lengths.end());
  return {{"robots", s.path_lengths.size()},
          {"keyframes", s.stream.size()},
          {"edges", s.graph.num_edges()},
          {"added_odometry_edges", s.added_odometry_edges},
          {"path_lengths", s.path_lengths},
          {"shortest_path", *shortest},
          {"longest_path", *longest},
          // With uniform timestamps over a common span, this is the Baseline imbalance.
          {"baseline_imbalance", static_cast<double>(*longest) / static_cast<double>(*shortest)},
          {"duration_s", s.stream.empty() ? 0.0 : s.stream.back().time}};
}

int RunScenarioCommand(const ScenarioCommandOptions& options) {
  if (const Status s = options.scenario.Validate(); !s.ok()) return ReportError(s);
  Result<AnyPoseGraph> graph = LoadGraph(options.path, options.read);
  if (!graph.ok()) return ReportError(graph.status());
  Result<sim::AnyScenario> scenario = sim::MakeAnyScenario(*graph, options.scenario);
  if (!scenario.ok()) return ReportError(scenario.status());
  return std::visit(
      [&](const auto& sc) {
        if (const Status s = sim::WriteScenarioFile(sc, options.output); !s.ok())
          return ReportError(s);
        nlohmann::json d = Describe(sc);
        d["path"] = options.path;
        d["output"] = options.output;
        d["seed"] = options.scenario.seed;
        if (options.common.json) {
          PrintJson(d);
          return kExitOk;
        }
        fmt::print("{}: {} robots, {} keyframes over {:.0f} s, {} edges\n",
                   options.path,
                   d["robots"].get<std::size_t>(),
                   d["keyframes"].get<std::size_t>(),
                   d["duration_s"].get<double>(),
                   d["edges"].get<std::size_t>());
        fmt::print("  path lengths {} (shortest {}, longest {}: Baseline imbalance {:.2f})\n",
                   fmt::join(sc.path_lengths, " "),
                   d["shortest_path"].get<std::size_t>(),
                   d["longest_path"].get<std::size_t>(),
                   d["baseline_imbalance"].get<double>());
        fmt::print("  {} odometry edges added for path steps without one\n  wrote {}\n",
                   sc.added_odometry_edges,
                   options.output);
        return kExitOk;
      },
      *scenario);
}

}  // namespace

void AddScenarioCommand(CLI::App* app, int* exit_code) {
  auto options = std::make_shared<ScenarioCommandOptions>();
  CLI::App* command =
      app->add_subcommand("scenario",
                          "Split a dataset into robot paths with a keyframe stream\n"
                          "  e.g. bdpgo scenario intel.g2o --robots 10 --seed 2 -o intel.scenario");
  command->add_option("path", options->path, "g2o file or multi-robot folder")->required();
  command->add_option("-o,--output", options->output, "The scenario file to write")->required();
  command->add_option("--robots", options->scenario.robots, "Robots of the swarm")
      ->capture_default_str();
  AddSeedOption(command, &options->scenario.seed, "Seed of the paths");
  command->add_option("--rate", options->scenario.rate, "Keyframes per second of the longest path")
      ->capture_default_str();
  AddPathOptions(command, &options->scenario);
  AddOdometryOption(command, &options->scenario);
  AddCommonOptions(command, &options->common);
  command->callback([options, exit_code] { *exit_code = RunScenarioCommand(*options); });
}

}  // namespace bdpgo::cli

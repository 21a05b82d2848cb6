// `bdpgo simulate`: a swarm of agents over a simulated network, fed by a scenario of a dataset,
// with failures and link cuts on schedule; reports the sub-swarms at the end.
#include <charconv>
#include <memory>

#include <fmt/format.h>

#include <bdpgo/sim/swarm_simulation.hpp>

#include "agent_options.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "partitioner_options.hpp"
#include "progress.hpp"
#include "simulation_report.hpp"

namespace bdpgo::cli {
namespace {

struct SimulateCommandOptions {
  std::string path;
  int robots = 10;
  std::uint64_t seed = 1;
  std::string network = "router";
  AgentCliOptions agent;
  std::vector<std::string> failures;  // ROBOT@SECONDS
  std::vector<std::string> cuts;      // ROBOT@FROM:TO
  sim::SimulationOptions simulation;
  sim::ScenarioOptions scenario;
  bool no_reference = false;
  io::ReadOptions read;
  CommonOptions common;
};

bool ParseNumber(std::string_view text, double* value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return error == std::errc{} && end == text.data() + text.size();
}

bool ParseRobot(std::string_view text, RobotId* robot) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *robot);
  return error == std::errc{} && end == text.data() + text.size();
}

Result<sim::RobotFailure> ParseFailure(const std::string& text) {
  const std::size_t at = text.find('@');
  sim::RobotFailure failure;
  if (at == std::string::npos ||
      !ParseRobot(std::string_view(text).substr(0, at), &failure.robot) ||
      !ParseNumber(std::string_view(text).substr(at + 1), &failure.time_s)) {
    return Status::InvalidArgument(
        fmt::format("--fail {}: expected ROBOT@SECONDS, e.g. 2@120", text));
  }
  return failure;
}

Result<sim::LinkCut> ParseCut(const std::string& text) {
  const std::size_t at = text.find('@');
  const std::size_t colon = text.find(':', at == std::string::npos ? 0 : at);
  sim::LinkCut cut;
  const std::string_view view(text);
  if (at == std::string::npos || colon == std::string::npos ||
      !ParseRobot(view.substr(0, at), &cut.robot) ||
      !ParseNumber(view.substr(at + 1, colon - at - 1), &cut.from_s) ||
      !ParseNumber(view.substr(colon + 1), &cut.to_s)) {
    return Status::InvalidArgument(
        fmt::format("--cut {}: expected ROBOT@FROM:TO in seconds, e.g. 3@60:90", text));
  }
  return cut;
}

Status FinishOptions(SimulateCommandOptions* options) {
  sim::SimulationOptions& s = options->simulation;
  for (const std::string& text : options->failures) {
    Result<sim::RobotFailure> failure = ParseFailure(text);
    if (!failure.ok()) return failure.status();
    s.failures.push_back(*failure);
  }
  for (const std::string& text : options->cuts) {
    Result<sim::LinkCut> cut = ParseCut(text);
    if (!cut.ok()) return cut.status();
    s.cuts.push_back(*cut);
  }
  const bool known = sim::FromString(options->network, &s.network.mode);
  BDPGO_ASSERT(known, "the parser checks the choices");
  FinishAgentOptions(&options->agent);
  s.agent = options->agent.agent;
  s.network.seed = options->seed;
  s.agent.repartition.seed = options->seed;
  s.central_reference = !options->no_reference;
  options->scenario.robots = options->robots;
  options->scenario.seed = options->seed;
  return options->scenario.Validate();
}

int RunSimulate(SimulateCommandOptions options) {
  if (const Status s = FinishOptions(&options); !s.ok()) return ReportError(s);
  PartitionerOptions loading;
  loading.scenario = options.scenario;
  loading.incremental.num_parts = static_cast<std::size_t>(options.robots);
  Result<sim::AnyScenario> scenario = LoadScenario(options.path, options.read, &loading);
  if (!scenario.ok()) return ReportError(scenario.status());
  const auto run = [&](const auto& sc) {
    constexpr std::size_t kSteps = 10;
    Progress bar(kSteps);
    std::size_t shown = 0;
    const auto progress = [&](double fraction) {
      while (shown < kSteps && fraction * kSteps >= static_cast<double>(shown)) {
        ++shown;
        bar.Step(
            fmt::format("simulated {:.0f} %", 100.0 * static_cast<double>(shown - 1) / kSteps));
      }
    };
    Result<sim::SimulationReport> report = sim::SimulateSwarm(sc, options.simulation, progress);
    if (!report.ok()) return ReportError(report.status());
    if (options.common.json) {
      PrintJson(SimulationJson(*report));
    } else {
      PrintSimulation(*report);
    }
    return kExitOk;
  };
  return std::visit(run, *scenario);
}

}  // namespace

void AddSimulateCommand(CLI::App* app, int* exit_code) {
  auto options = std::make_shared<SimulateCommandOptions>();
  sim::SimulationOptions& s = options->simulation;
  CLI::App* command = app->add_subcommand(
      "simulate",
      "Simulate a swarm of agents over a network, with failures and link cuts\n"
      "  e.g. bdpgo simulate intel.g2o --network adhoc --range 10 --method baseline\n"
      "       bdpgo simulate torus3D.g2o --loss 0.1 --fail 2@100 --json");
  command->add_option("path", options->path, "g2o file, multi-robot folder, or scenario file")
      ->required();
  command->add_option("--robots", options->robots, "Robots of the swarm")->capture_default_str();
  AddSeedOption(command, &options->seed, "Seed of the scenario, the network and partitions");
  command->add_option("--network", options->network, "router (all reach all) or adhoc (range)")
      ->check(CLI::IsMember({"router", "adhoc"}))
      ->capture_default_str();
  command->add_option("--range", s.network.range_m, "Ad hoc radio range, m")->capture_default_str();
  command->add_option("--loss", s.network.loss, "Random loss of each delivery, in [0, 1)")
      ->capture_default_str();
  command->add_option("--latency", s.network.latency_s, "Latency per hop, s")
      ->capture_default_str();
  command->add_option("--bandwidth", s.network.bandwidth, "Bytes per second per robot; 0: no limit")
      ->capture_default_str();
  command->add_option("--fail", options->failures, "Robot failure, ROBOT@SECONDS (repeatable)");
  command->add_option("--cut", options->cuts, "Cut a robot's links, ROBOT@FROM:TO (repeatable)");
  AddAgentOptions(command, &options->agent);
  command
      ->add_option(
          "--settle",
          s.settle_s,
          "Simulated seconds at least after the last keyframe (then until every sub-swarm has "
          "optimized all it holds)")
      ->capture_default_str();
  command->add_flag(
      "--no-reference", options->no_reference, "Skip the central solve of each sub-swarm's graph");
  AddOdometryOption(command, &options->scenario);
  AddCommonOptions(command, &options->common);
  command->callback([options, exit_code] { *exit_code = RunSimulate(*options); });
}

}  // namespace bdpgo::cli

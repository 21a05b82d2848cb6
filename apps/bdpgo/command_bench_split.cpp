// `bdpgo bench split`: the paper's network-split experiment (Intel, ad hoc network, 10 m range)
// and the robot-failure case, Baseline beside Proposed, over several scenario seeds.
#include <algorithm>
#include <memory>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <bdpgo/io/dataset.hpp>
#include <bdpgo/sim/swarm_simulation.hpp>

#include "benchmark_datasets.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "simulation_report.hpp"
#include "table.hpp"

namespace bdpgo::cli {
namespace {

struct BenchSplitOptions {
  std::string data_dir = io::DefaultDataDir().string();
  int seeds = 3;
  int robots = 10;
  double range_m = 10.0;
  RobotId failed_robot = 2;
  std::string csv;
  CommonOptions common;
};

struct Case {
  std::string name;  // "split" or "failure"
  swarm::AgentMethod method;
};

sim::SimulationOptions CaseOptions(const Case& c,
                                   const BenchSplitOptions& options,
                                   std::uint64_t seed,
                                   double last_keyframe_s) {
  sim::SimulationOptions s;
  s.agent.method = c.method;
  s.agent.repartition.seed = seed;
  s.network.seed = seed;
  if (c.name == "split") {
    s.network.mode = sim::NetworkMode::kAdhoc;
    s.network.range_m = options.range_m;
  } else {
    s.failures.push_back({options.failed_robot, last_keyframe_s / 2.0});
  }
  return s;
}

void AddRow(Table* table, std::uint64_t seed, const Case& c, const sim::SimulationReport& r) {
  std::vector<std::string> groups;
  std::vector<std::size_t> held;
  bool all_connected = true;
  double worst_gap = 0.0;
  for (const sim::SubswarmReport& s : r.subswarms) {
    groups.push_back(fmt::format("{{{}}}", fmt::join(s.members, ",")));
    held.push_back(s.keyframes);
    all_connected = all_connected && s.connected;
    worst_gap = std::max(worst_gap, s.relative_gap);
  }
  const double total = static_cast<double>(std::max<std::size_t>(r.total_keyframes, 1));
  table->AddRow({seed,
                 c.name,
                 swarm::ToString(c.method),
                 fmt::format("{}", fmt::join(groups, " ")),
                 fmt::format("{}", fmt::join(held, " / ")),
                 r.total_keyframes,
                 static_cast<double>(*std::min_element(held.begin(), held.end())) / total,
                 r.coverage_min,
                 all_connected ? "yes" : "no",
                 worst_gap,
                 r.dpgo_sessions,
                 r.wall_s});
}

int RunBenchSplit(const BenchSplitOptions& options) {
  const std::filesystem::path intel =
      std::filesystem::path(options.data_dir) / "input_INTEL_g2o.g2o";
  Result<AnyPoseGraph> graph = LoadGraph(intel, io::ReadOptions{});
  if (!graph.ok()) return ReportError(graph.status());
  if (options.seeds < 1) return ReportError(Status::InvalidArgument("--seeds must be >= 1"));
  const std::vector<Case> cases = {{"split", swarm::AgentMethod::kBaseline},
                                   {"split", swarm::AgentMethod::kProposed},
                                   {"failure", swarm::AgentMethod::kBaseline},
                                   {"failure", swarm::AgentMethod::kProposed}};
  Table table({{"seed", "seed"},
               {"case", "case"},
               {"method", "method"},
               {"sub-swarms", "subswarms"},
               {"keyframes held", "keyframes"},
               {"made", "total_keyframes"},
               {"smallest share", "smallest_share", 3},
               {"coverage min", "coverage_min", 3},
               {"graphs connected", "connected"},
               {"worst gap to F*", "worst_gap", 4},
               {"DPGO sessions", "dpgo_sessions"},
               {"wall s", "wall_s", 1}});
  Progress bar(cases.size() * static_cast<std::size_t>(options.seeds));
  for (int k = 1; k <= options.seeds; ++k) {
    const auto seed = static_cast<std::uint64_t>(k);
    sim::ScenarioOptions scenario_options;
    scenario_options.robots = options.robots;
    scenario_options.seed = seed;
    Result<sim::AnyScenario> scenario = sim::MakeAnyScenario(*graph, scenario_options);
    if (!scenario.ok()) return ReportError(scenario.status());
    for (const Case& c : cases) {
      bar.Step(fmt::format("seed {} {} {}", seed, c.name, swarm::ToString(c.method)));
      const auto run = [&](const auto& sc) {
        const double last = sc.stream.empty() ? 0.0 : sc.stream.back().time;
        return sim::SimulateSwarm(sc, CaseOptions(c, options, seed, last));
      };
      Result<sim::SimulationReport> report = std::visit(run, *scenario);
      if (!report.ok()) return ReportError(report.status());
      AddRow(&table, seed, c, *report);
    }
  }
  if (!options.csv.empty()) {
    if (const Status s = table.WriteCsv(options.csv); !s.ok()) return ReportError(s);
  }
  if (options.common.json) {
    PrintJson(
        {{"dataset", intel.string()}, {"machine", DescribeMachine()}, {"rows", table.ToJson()}});
  } else {
    fmt::print(
        "The network-split experiment: Intel, {} robots; split = ad hoc network with {:g} m "
        "range;\n"
        "failure = router network, robot {} fails halfway. Gap: chordal cost (SE-Sync weights) of\n"
        "each sub-swarm's estimate over the central optimum on the same keyframes.\nMachine: "
        "{}\n\n{}",
        options.robots,
        options.range_m,
        options.failed_robot,
        DescribeMachine(),
        table.ToMarkdown());
  }
  return kExitOk;
}

}  // namespace

void AddBenchSplitCommand(CLI::App* bench, int* exit_code) {
  auto options = std::make_shared<BenchSplitOptions>();
  CLI::App* command = bench->add_subcommand(
      "split",
      "The paper's network-split experiment and a robot failure, Baseline vs Proposed\n"
      "  e.g. bdpgo bench split --data-dir ../shared/datasets --seeds 3");
  command->add_option("--data-dir", options->data_dir, "Folder with input_INTEL_g2o.g2o")
      ->capture_default_str();
  command->add_option("--seeds", options->seeds, "Scenarios (seeds 1..N)")->capture_default_str();
  command->add_option("--range", options->range_m, "Ad hoc radio range, m")->capture_default_str();
  command->add_option("--fail", options->failed_robot, "The robot that fails halfway")
      ->capture_default_str();
  command->add_option("--csv", options->csv, "Also write the table as CSV to this file");
  AddCommonOptions(command, &options->common);
  command->callback([options, exit_code] { *exit_code = RunBenchSplit(*options); });
}

}  // namespace bdpgo::cli

// `bdpgo partition`: run the incremental partitioner over a swarm scenario of a dataset and report
// the paper's Table I metrics, averaged over every keyframe of the run.
#include <memory>

#include <fmt/format.h>

#include <bdpgo/partition/incremental_partitioner.hpp>
#include <bdpgo/sim/scenario.hpp>
#include <bdpgo/sim/scenario_io.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "partition_run.hpp"
#include "partitioner_options.hpp"

namespace bdpgo::cli {
namespace {

struct PartitionCommandOptions {
  std::string path;
  std::string method = "proposed";
  std::string trace_path;  // empty: no trace
  PartitionerOptions partitioner;
  io::ReadOptions read;
  CommonOptions common;
};

nlohmann::json ToJson(const RunSummary& run, const PartitionCommandOptions& options) {
  const auto& s = run.statistics;
  return {{"path", options.path},
          {"method", options.method},
          {"backend", BackendName(options.partitioner.incremental)},
          {"paper_rule", options.partitioner.paper_rule},
          {"robots", options.partitioner.incremental.num_parts},
          {"seed", options.partitioner.scenario.seed},
          {"keyframes", s.keyframes},
          {"imbalance", run.imbalance},
          {"cut", run.cut},
          {"volume", run.volume},
          {"final_imbalance", run.final_metrics.imbalance},
          {"final_cut", run.final_metrics.cut},
          {"final_volume", run.final_metrics.volume},
          {"final_work_imbalance", run.final_metrics.work_imbalance},
          {"overhead_ms_per_keyframe", run.OverheadMsPerKeyframe()},
          {"fennel_ms_per_keyframe", run.PlacementMsPerKeyframe()},
          {"repartition_ms_per_keyframe", run.RepartitionMsPerKeyframe()},
          {"refinement_ms_per_keyframe", run.RefinementMsPerKeyframe()},
          {"repartitions", s.repartitions},
          {"migrations_per_repartition", run.MigrationsPerRepartition()},
          {"factor_refinements", s.factor_refinements},
          {"refinement_migrations", s.refinement_migrations},
          {"metis_full_ms", run.metis_full_ms},
          {"additional_edges", run.additional_edges},
          {"added_odometry_edges", run.added_odometry_edges}};
}

void PrintHuman(const nlohmann::json& j) {
  fmt::print("{}: {} robots, {} keyframes, method {} ({})\n",
             j["path"].get<std::string>(),
             j["robots"].get<std::size_t>(),
             j["keyframes"].get<std::size_t>(),
             j["method"].get<std::string>(),
             j["backend"].get<std::string>());
  fmt::print("  averaged over the run: imbalance {:.3f}, cut {:.4f}, volume {:.4f}\n",
             j["imbalance"].get<double>(),
             j["cut"].get<double>(),
             j["volume"].get<double>());
  fmt::print(
      "  at the end:            imbalance {:.3f}, cut {:.4f}, volume {:.4f}, work imbalance "
      "{:.3f}\n",
      j["final_imbalance"].get<double>(),
      j["final_cut"].get<double>(),
      j["final_volume"].get<double>(),
      j["final_work_imbalance"].get<double>());
  fmt::print(
      "  overhead {:.4f} ms/keyframe (placement {:.4f}, repartition {:.4f}, refinement {:.4f}); "
      "one METIS from scratch {:.2f} ms\n",
      j["overhead_ms_per_keyframe"].get<double>(),
      j["fennel_ms_per_keyframe"].get<double>(),
      j["repartition_ms_per_keyframe"].get<double>(),
      j["refinement_ms_per_keyframe"].get<double>(),
      j["metis_full_ms"].get<double>());
  fmt::print(
      "  {} repartitions, {:.1f} migrations each; {} additional edges for connectivity; {} "
      "odometry edges added "
      "by the scenario\n",
      j["repartitions"].get<std::size_t>(),
      j["migrations_per_repartition"].get<double>(),
      j["additional_edges"].get<std::size_t>(),
      j["added_odometry_edges"].get<std::size_t>());
  if (j["factor_refinements"].get<std::size_t>() > 0) {
    fmt::print("  {} factor refinements between them, {} migrations in all\n",
               j["factor_refinements"].get<std::size_t>(),
               j["refinement_migrations"].get<std::size_t>());
  }
}

int RunPartition(PartitionCommandOptions options) {
  const bool known = partition::FromString(options.method, &options.partitioner.incremental.method);
  BDPGO_ASSERT(known, "the parser checks the choices");
  if (const Status s = FinishPartitionerOptions(&options.partitioner); !s.ok())
    return ReportError(s);
  const auto report = [&](const auto& scenario) {
    const RunSummary run = RunPartitionScenario(scenario, options.partitioner.incremental);
    if (!options.trace_path.empty()) {
      if (const Status s = WriteTraceCsv(run, options.trace_path); !s.ok()) return ReportError(s);
    }
    const nlohmann::json result = ToJson(run, options);
    if (options.common.json) {
      PrintJson(result);
    } else {
      PrintHuman(result);
    }
    return kExitOk;
  };
  Result<sim::AnyScenario> scenario =
      LoadScenario(options.path, options.read, &options.partitioner);
  if (!scenario.ok()) return ReportError(scenario.status());
  return std::visit(report, *scenario);
}

}  // namespace

void AddPartitionCommand(CLI::App* app, int* exit_code) {
  auto options = std::make_shared<PartitionCommandOptions>();
  CLI::App* command = app->add_subcommand(
      "partition",
      "Run the incremental partitioner on a swarm scenario of a dataset\n"
      "  e.g. bdpgo partition torus3D.g2o --robots 10 --method proposed --trace trace.csv");
  command->add_option("path", options->path, "g2o file, multi-robot folder, or scenario file")
      ->required();
  command->add_option("--method", options->method, "baseline, nofennel, proposed or metis")
      ->check(CLI::IsMember(partition::PartitionMethodNames()))
      ->capture_default_str();
  AddPartitionerOptions(command, &options->partitioner);
  command->add_option(
      "--trace", options->trace_path, "Write the metrics after every keyframe to this CSV file");
  AddCommonOptions(command, &options->common);
  command->callback([options, exit_code] { *exit_code = RunPartition(*options); });
}

}  // namespace bdpgo::cli

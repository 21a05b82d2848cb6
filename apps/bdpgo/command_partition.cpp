// `bdpgo partition`: run the incremental partitioner over a swarm scenario of a dataset and report
// the paper's Table I metrics, averaged over every keyframe of the run.
#include <memory>

#include <fmt/format.h>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/partition/connectivity_fixer.hpp>
#include <bdpgo/partition/incremental_partitioner.hpp>
#include <bdpgo/partition/metrics.hpp>
#include <bdpgo/sim/scenario.hpp>

#include "cli_common.hpp"
#include "commands.hpp"

namespace bdpgo::cli {
namespace {

struct PartitionCommandOptions {
  std::string path;
  std::string method = "proposed";
  std::string backend = "scotch";
  sim::ScenarioOptions scenario;
  partition::IncrementalOptions incremental;
  io::ReadOptions read;
  CommonOptions common;
};

struct RunSummary {
  double imbalance = 0.0;  // means over every keyframe
  double cut = 0.0;
  double volume = 0.0;
  partition::IncrementalStatistics statistics;
  partition::PartitionMetrics final_metrics;
  std::size_t additional_edges = 0;
  std::size_t added_odometry_edges = 0;
  double metis_full_ms = 0.0;
};

template <int D>
RunSummary RunScenario(const sim::Scenario<D>& scenario,
                       const partition::IncrementalOptions& options) {
  partition::IncrementalPartitioner partitioner(options);
  std::vector<VertexIndex> arrival(scenario.graph.num_vertices(), kInvalidVertex);
  RunSummary run;
  std::vector<VertexIndex> neighbours;
  for (std::size_t k = 0; k < scenario.stream.size(); ++k) {
    const sim::KeyframeEvent& event = scenario.stream[k];
    arrival[event.vertex] = static_cast<VertexIndex>(k);
    neighbours.clear();
    for (EdgeIndex e : event.edges) {
      const Edge<D>& edge = scenario.graph.edge(e);
      neighbours.push_back(arrival[edge.from == event.vertex ? edge.to : edge.from]);
    }
    partitioner.AddKeyframe(scenario.graph.vertex(event.vertex).id.robot(), neighbours);
    const partition::PartitionMetrics m =
        partition::ComputeMetrics(partitioner.CurrentAdjacency(), partitioner.partition());
    run.imbalance += m.imbalance;
    run.cut += m.cut;
    run.volume += m.volume;
  }
  const auto steps = static_cast<double>(scenario.stream.size());
  run.imbalance /= steps;
  run.cut /= steps;
  run.volume /= steps;
  run.statistics = partitioner.statistics();
  const Adjacency final_graph = partitioner.CurrentAdjacency();
  run.final_metrics = partition::ComputeMetrics(final_graph, partitioner.partition());
  // The connectivity fix works on the scenario graph's own vertex order.
  std::vector<partition::PartId> labels(scenario.graph.num_vertices());
  for (VertexIndex v = 0; v < labels.size(); ++v)
    labels[v] = partitioner.partition().part(arrival[v]);
  run.additional_edges =
      partition::ConnectParts(scenario.graph, partition::Partition(options.num_parts, labels))
          .size();
  run.added_odometry_edges = scenario.added_odometry_edges;
  // The yardstick: one METIS partition of the final graph from scratch.
  partition::RepartitionOptions metis;
  metis.backend = partition::RepartitionBackend::kMetis;
  const Stopwatch watch;
  [[maybe_unused]] const auto scratch = partition::CreateRepartitioner(metis)->Repartition(
      final_graph,
      std::vector<partition::PartId>(labels.size(), partition::kNoPart),
      options.num_parts);
  run.metis_full_ms = 1e3 * watch.ElapsedSeconds();
  return run;
}

nlohmann::json ToJson(const RunSummary& run, const PartitionCommandOptions& options) {
  const auto& s = run.statistics;
  const double per_keyframe = 1e3 / static_cast<double>(s.keyframes);
  return {{"path", options.path},
          {"method", options.method},
          {"backend",
           options.incremental.method == partition::PartitionMethod::kMetis ? "metis"
                                                                            : options.backend},
          {"robots", options.incremental.num_parts},
          {"seed", options.scenario.seed},
          {"keyframes", s.keyframes},
          {"imbalance", run.imbalance},
          {"cut", run.cut},
          {"volume", run.volume},
          {"final_imbalance", run.final_metrics.imbalance},
          {"final_cut", run.final_metrics.cut},
          {"final_volume", run.final_metrics.volume},
          {"overhead_ms_per_keyframe", (s.placement_time_s + s.repartition_time_s) * per_keyframe},
          {"fennel_ms_per_keyframe", s.placement_time_s * per_keyframe},
          {"repartition_ms_per_keyframe", s.repartition_time_s * per_keyframe},
          {"repartitions", s.repartitions},
          {"migrations_per_repartition",
           s.repartitions == 0
               ? 0.0
               : static_cast<double>(s.migrations) / static_cast<double>(s.repartitions)},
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
  fmt::print("  at the end:            imbalance {:.3f}, cut {:.4f}, volume {:.4f}\n",
             j["final_imbalance"].get<double>(),
             j["final_cut"].get<double>(),
             j["final_volume"].get<double>());
  fmt::print(
      "  overhead {:.4f} ms/keyframe (placement {:.4f}, repartition {:.4f}); one METIS from "
      "scratch {:.2f} ms\n",
      j["overhead_ms_per_keyframe"].get<double>(),
      j["fennel_ms_per_keyframe"].get<double>(),
      j["repartition_ms_per_keyframe"].get<double>(),
      j["metis_full_ms"].get<double>());
  fmt::print(
      "  {} repartitions, {:.1f} migrations each; {} additional edges for connectivity; {} "
      "odometry edges added "
      "by the scenario\n",
      j["repartitions"].get<std::size_t>(),
      j["migrations_per_repartition"].get<double>(),
      j["additional_edges"].get<std::size_t>(),
      j["added_odometry_edges"].get<std::size_t>());
}

int RunPartition(PartitionCommandOptions options) {
  const bool known =
      partition::FromString(options.method, &options.incremental.method) &&
      partition::FromString(options.backend, &options.incremental.repartition.backend);
  BDPGO_ASSERT(known, "the parser checks the choices");
  options.incremental.num_parts = static_cast<std::size_t>(options.scenario.robots);
  options.incremental.repartition.seed = options.scenario.seed;
  if (const Status s = options.incremental.Validate(); !s.ok()) return ReportError(s);
  if (const Status s = options.scenario.Validate(); !s.ok()) return ReportError(s);
  Result<AnyPoseGraph> graph = LoadGraph(options.path, options.read);
  if (!graph.ok()) return ReportError(graph.status());
  return std::visit(
      [&](const auto& g) {
        auto scenario = sim::MakeScenario(g, options.scenario);
        if (!scenario.ok()) return ReportError(scenario.status());
        const nlohmann::json result = ToJson(RunScenario(*scenario, options.incremental), options);
        if (options.common.json) {
          PrintJson(result);
        } else {
          PrintHuman(result);
        }
        return kExitOk;
      },
      *graph);
}

}  // namespace

void AddPartitionCommand(CLI::App* app, int* exit_code) {
  auto options = std::make_shared<PartitionCommandOptions>();
  CLI::App* command = app->add_subcommand(
      "partition", "Run the incremental partitioner on a swarm scenario of a dataset");
  command->add_option("path", options->path, "g2o file or multi-robot folder")->required();
  command->add_option("--robots", options->scenario.robots, "Robots of the swarm")
      ->capture_default_str();
  command->add_option("--method", options->method, "baseline, nofennel, proposed or metis")
      ->check(CLI::IsMember(partition::PartitionMethodNames()))
      ->capture_default_str();
  command->add_option("--backend", options->backend, "Repartitioning backend")
      ->check(CLI::IsMember(partition::RepartitionBackendNames()))
      ->capture_default_str();
  command->add_option("--seed", options->scenario.seed, "Seed of the scenario and the partitioners")
      ->capture_default_str();
  command
      ->add_option("--interval",
                   options->incremental.repartition_interval,
                   "Keyframes between repartitions (dn)")
      ->capture_default_str();
  command
      ->add_option("--fennel-nu",
                   options->incremental.fennel.nu,
                   "FENNEL load limit: parts fill up at nu*n/k")
      ->capture_default_str();
  command->add_flag("--current-capacity",
                    options->incremental.fennel.capacity_from_current_size,
                    "FENNEL load limit from the vertices placed so far, not the expected count");
  command
      ->add_option("--growth-trigger",
                   options->incremental.growth_trigger,
                   "Also repartition when the graph grew by this fraction (0: off)")
      ->capture_default_str();
  command
      ->add_option("--migration-cost",
                   options->incremental.repartition.migration_cost,
                   "em, in cut edges per move")
      ->capture_default_str();
  command
      ->add_option("--tolerance",
                   options->incremental.repartition.imbalance_tolerance,
                   "Repartition imbalance tolerance")
      ->capture_default_str();
  command
      ->add_option(
          "--length-ratio", options->scenario.length_ratio, "Longest over shortest robot path")
      ->capture_default_str();
  AddCommonOptions(command, &options->common);
  command->callback([options, exit_code] { *exit_code = RunPartition(*options); });
}

}  // namespace bdpgo::cli

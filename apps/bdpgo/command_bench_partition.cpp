// `bdpgo bench partition`: the paper's Table I on the six datasets, our numbers beside the paper's.
#include <memory>

#include <fmt/format.h>

#include <bdpgo/io/dataset.hpp>

#include "benchmark_datasets.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "paper_tables.hpp"
#include "partition_run.hpp"
#include "partitioner_options.hpp"
#include "progress.hpp"
#include "table.hpp"

namespace bdpgo::cli {
namespace {

struct BenchPartitionOptions {
  std::string data_dir = io::DefaultDataDir().string();
  int grid_side = 20;
  PartitionerOptions partitioner;  // the method is set per row
  std::string csv;
  CommonOptions common;
};

constexpr partition::PartitionMethod kMethods[] = {
    partition::PartitionMethod::kBaseline,
    partition::PartitionMethod::kNoFennel,
    partition::PartitionMethod::kProposed,
    partition::PartitionMethod::kMetis,
};

Table TableI() {
  return Table({{"dataset", "dataset"},
                {"method", "method"},
                {"λ_imb", "imbalance", 3},
                {"λ_cut", "cut", 4},
                {"λ_vol", "volume", 4},
                {"ms/kf", "overhead_ms_per_keyframe", 4},
                {"FENNEL ms/kf", "fennel_ms_per_keyframe", 4},
                {"repart. ms/kf", "repartition_ms_per_keyframe", 4},
                {"METIS full ms", "metis_full_ms", 2},
                {"migr./repart.", "migrations_per_repartition", 1},
                {"add. edges", "additional_edges"},
                {"paper λ_imb", "paper_imbalance", 2},
                {"paper λ_cut", "paper_cut", 2},
                {"paper λ_vol", "paper_volume", 2},
                {"paper PC ms/kf", "paper_pc_ms_per_keyframe", 1}});
}

void AddRow(const std::string& dataset,
            partition::PartitionMethod method,
            const RunSummary& run,
            Table* table) {
  const std::string name = partition::ToString(method);
  const auto paper = PaperTableI(dataset, name);
  const nlohmann::json none = "-";
  table->AddRow(
      {dataset,
       name,
       run.imbalance,
       run.cut,
       run.volume,
       run.OverheadMsPerKeyframe(),
       run.PlacementMsPerKeyframe(),
       run.RepartitionMsPerKeyframe(),
       run.metis_full_ms,
       run.MigrationsPerRepartition(),
       run.additional_edges,
       paper ? nlohmann::json(paper->imbalance) : none,
       paper ? nlohmann::json(paper->cut) : none,
       paper ? nlohmann::json(paper->volume) : none,
       paper && paper->pc_ms_per_keyframe ? nlohmann::json(*paper->pc_ms_per_keyframe) : none});
}

int RunBenchPartition(BenchPartitionOptions options) {
  const bool known = partition::FromString(options.partitioner.backend,
                                           &options.partitioner.incremental.repartition.backend);
  BDPGO_ASSERT(known, "the parser checks the choices");
  options.partitioner.incremental.num_parts =
      static_cast<std::size_t>(options.partitioner.scenario.robots);
  options.partitioner.incremental.repartition.seed = options.partitioner.scenario.seed;
  if (const Status s = options.partitioner.incremental.Validate(); !s.ok()) return ReportError(s);
  if (const Status s = options.partitioner.scenario.Validate(); !s.ok()) return ReportError(s);
  Result<std::vector<BenchmarkDataset>> datasets =
      LoadBenchmarkDatasets(options.data_dir, options.grid_side);
  if (!datasets.ok()) return ReportError(datasets.status());
  Table table = TableI();
  Progress progress(datasets->size() * std::size(kMethods));
  for (const BenchmarkDataset& dataset : *datasets) {
    Result<sim::AnyScenario> scenario =
        sim::MakeAnyScenario(dataset.graph, options.partitioner.scenario);
    if (!scenario.ok()) return ReportError(scenario.status());
    std::visit(
        [&](const auto& sc) {
          for (partition::PartitionMethod method : kMethods) {
            progress.Step(fmt::format("{} {}", dataset.name, partition::ToString(method)));
            partition::IncrementalOptions incremental = options.partitioner.incremental;
            incremental.method = method;
            AddRow(dataset.name, method, RunPartitionScenario(sc, incremental), &table);
          }
        },
        *scenario);
  }
  if (!options.csv.empty()) {
    if (const Status s = table.WriteCsv(options.csv); !s.ok()) return ReportError(s);
  }
  if (options.common.json) {
    PrintJson({{"machine", DescribeMachine()},
               {"robots", options.partitioner.scenario.robots},
               {"seed", options.partitioner.scenario.seed},
               {"rows", table.ToJson()}});
  } else {
    fmt::print(
        "Table I: incremental partitioning, {} robots, seed {}, dn = {}, backend {}, growth "
        "trigger {:g}\n"
        "Machine: {}\n\n{}",
        options.partitioner.scenario.robots,
        options.partitioner.scenario.seed,
        options.partitioner.incremental.repartition_interval,
        options.partitioner.backend,
        options.partitioner.incremental.growth_trigger,
        DescribeMachine(),
        table.ToMarkdown());
  }
  return kExitOk;
}

}  // namespace

void AddBenchPartitionCommand(CLI::App* bench, int* exit_code) {
  auto options = std::make_shared<BenchPartitionOptions>();
  CLI::App* command =
      bench->add_subcommand("partition", "The paper's Table I: partition quality and overhead");
  command->add_option("--data-dir", options->data_dir, "Folder with the g2o datasets")
      ->capture_default_str();
  command->add_option("--grid-side", options->grid_side, "Lattice side of the generated Grid")
      ->capture_default_str();
  AddPartitionerOptions(command, &options->partitioner);
  command->add_option("--csv", options->csv, "Also write the table as CSV to this file");
  AddCommonOptions(command, &options->common);
  command->callback([options, exit_code] { *exit_code = RunBenchPartition(*options); });
}

}  // namespace bdpgo::cli

// `bdpgo bench partition`: the paper's Table I on the six datasets, our numbers beside the paper's.
#include <algorithm>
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
  int seeds = 5;                   // scenarios seed, seed + 1, …; the rows are their means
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

// One row of the table: the means of a dataset's runs over the seeds. The scenario decides much of
// the cut (Sphere, seed 1 to 3: 0.236, 0.183, 0.192), so one seed is no measurement.
struct SeedMeans {
  std::size_t runs = 0;
  double imbalance = 0.0;
  double worst_imbalance = 0.0;  // the largest over the seeds
  double cut = 0.0;
  double volume = 0.0;
  double overhead_ms = 0.0;  // per keyframe
  double placement_ms = 0.0;
  double repartition_ms = 0.0;
  double metis_full_ms = 0.0;
  double migrations_per_repartition = 0.0;
  double additional_edges = 0.0;

  void Add(const RunSummary& run) {
    ++runs;
    imbalance += run.imbalance;
    worst_imbalance = std::max(worst_imbalance, run.imbalance);
    cut += run.cut;
    volume += run.volume;
    overhead_ms += run.OverheadMsPerKeyframe();
    placement_ms += run.PlacementMsPerKeyframe();
    repartition_ms += run.RepartitionMsPerKeyframe();
    metis_full_ms += run.metis_full_ms;
    migrations_per_repartition += run.MigrationsPerRepartition();
    additional_edges += static_cast<double>(run.additional_edges);
  }
  [[nodiscard]] double Mean(double sum) const { return sum / static_cast<double>(runs); }
};

Table TableI() {
  return Table({{"dataset", "dataset"},
                {"method", "method"},
                {"λ_imb", "imbalance", 3},
                {"worst λ_imb", "worst_imbalance", 3},
                {"λ_cut", "cut", 4},
                {"λ_vol", "volume", 4},
                {"ms/kf", "overhead_ms_per_keyframe", 4},
                {"FENNEL ms/kf", "fennel_ms_per_keyframe", 4},
                {"repart. ms/kf", "repartition_ms_per_keyframe", 4},
                {"METIS full ms", "metis_full_ms", 2},
                {"migr./repart.", "migrations_per_repartition", 1},
                {"add. edges", "additional_edges", 1},
                {"paper λ_imb", "paper_imbalance", 2},
                {"paper λ_cut", "paper_cut", 2},
                {"paper λ_vol", "paper_volume", 2},
                {"paper PC ms/kf", "paper_pc_ms_per_keyframe", 1}});
}

void AddRow(const std::string& dataset,
            partition::PartitionMethod method,
            const SeedMeans& m,
            Table* table) {
  const std::string name = partition::ToString(method);
  const auto paper = PaperTableI(dataset, name);
  const nlohmann::json none = "-";
  table->AddRow(
      {dataset,
       name,
       m.Mean(m.imbalance),
       m.worst_imbalance,
       m.Mean(m.cut),
       m.Mean(m.volume),
       m.Mean(m.overhead_ms),
       m.Mean(m.placement_ms),
       m.Mean(m.repartition_ms),
       m.Mean(m.metis_full_ms),
       m.Mean(m.migrations_per_repartition),
       m.Mean(m.additional_edges),
       paper ? nlohmann::json(paper->imbalance) : none,
       paper ? nlohmann::json(paper->cut) : none,
       paper ? nlohmann::json(paper->volume) : none,
       paper && paper->pc_ms_per_keyframe ? nlohmann::json(*paper->pc_ms_per_keyframe) : none});
}

// Every method on every seed's scenario of one dataset; one mean per method.
std::vector<SeedMeans> RunDataset(const BenchmarkDataset& dataset,
                                  const BenchPartitionOptions& options,
                                  Progress* progress,
                                  Status* status) {
  std::vector<SeedMeans> means(std::size(kMethods));
  for (int i = 0; i < options.seeds; ++i) {
    const PartitionerOptions partitioner = WithSeedOffset(options.partitioner, i);
    Result<sim::AnyScenario> scenario = sim::MakeAnyScenario(dataset.graph, partitioner.scenario);
    if (!scenario.ok()) {
      *status = scenario.status();
      return {};
    }
    std::visit(
        [&](const auto& sc) {
          for (std::size_t m = 0; m < std::size(kMethods); ++m) {
            progress->Step(fmt::format("{} {} seed {}",
                                       dataset.name,
                                       partition::ToString(kMethods[m]),
                                       partitioner.scenario.seed));
            partition::IncrementalOptions incremental = partitioner.incremental;
            incremental.method = kMethods[m];
            means[m].Add(RunPartitionScenario(sc, incremental));
          }
        },
        *scenario);
  }
  return means;
}

std::string DescribeRule(const BenchPartitionOptions& options) {
  const partition::IncrementalOptions& o = options.partitioner.incremental;
  const bool balances_work =
      o.fennel.max_work_imbalance > 0.0 || o.repartition.work_tolerance > 0.0;
  const std::string work = balances_work ? fmt::format(", work: FENNEL max {:g}, tolerance {:g}",
                                                       o.fennel.max_work_imbalance,
                                                       o.repartition.work_tolerance)
                                         : "";
  return fmt::format(
      "{}: dn = {}, growth trigger {:g}, FENNEL nu {:g} ({} count), max imbalance {:g}, backend "
      "{}, tolerance {:g}, em {:g}{}{}",
      options.partitioner.paper_rule ? "the paper's rule" : "bdpgo's rule",
      o.repartition_interval,
      o.growth_trigger,
      o.fennel.nu,
      o.fennel.capacity_from_current_size ? "current" : "expected",
      o.fennel.max_imbalance,
      BackendName(o),
      o.repartition.imbalance_tolerance,
      o.repartition.migration_cost,
      DescribeBalance(o),
      work);
}

int RunBenchPartition(BenchPartitionOptions options) {
  if (options.seeds < 1) {
    return ReportError(
        Status::InvalidArgument(fmt::format("--seeds = {} must be at least 1", options.seeds)));
  }
  if (const Status s = FinishPartitionerOptions(&options.partitioner); !s.ok())
    return ReportError(s);
  Result<std::vector<BenchmarkDataset>> datasets =
      LoadBenchmarkDatasets(options.data_dir, options.grid_side);
  if (!datasets.ok()) return ReportError(datasets.status());
  Table table = TableI();
  Progress progress(datasets->size() * std::size(kMethods) *
                    static_cast<std::size_t>(options.seeds));
  for (const BenchmarkDataset& dataset : *datasets) {
    Status status = Status::Ok();
    const std::vector<SeedMeans> means = RunDataset(dataset, options, &progress, &status);
    if (!status.ok()) return ReportError(status);
    for (std::size_t m = 0; m < means.size(); ++m)
      AddRow(dataset.name, kMethods[m], means[m], &table);
  }
  if (!options.csv.empty()) {
    if (const Status s = table.WriteCsv(options.csv); !s.ok()) return ReportError(s);
  }
  const std::uint64_t first_seed = options.partitioner.scenario.seed;
  const std::uint64_t last_seed = first_seed + static_cast<std::uint64_t>(options.seeds) - 1;
  if (options.common.json) {
    PrintJson({{"machine", DescribeMachine()},
               {"robots", options.partitioner.scenario.robots},
               {"paths", sim::ToString(options.partitioner.scenario.paths)},
               {"length_ratio", options.partitioner.scenario.length_ratio},
               {"seeds", {first_seed, last_seed}},
               {"rule", DescribeRule(options)},
               {"rows", table.ToJson()}});
  } else {
    fmt::print(
        "Table I: incremental partitioning, {} robots, means over seeds {}..{}, {}\n{}\nMachine: "
        "{}\n\n{}",
        options.partitioner.scenario.robots,
        first_seed,
        last_seed,
        DescribePaths(options.partitioner.scenario),
        DescribeRule(options),
        DescribeMachine(),
        table.ToMarkdown());
  }
  return kExitOk;
}

}  // namespace

void AddBenchPartitionCommand(CLI::App* bench, int* exit_code) {
  auto options = std::make_shared<BenchPartitionOptions>();
  CLI::App* command =
      bench->add_subcommand("partition",
                            "The paper's Table I: partition quality and overhead\n"
                            "  e.g. bdpgo bench partition --data-dir ../shared/datasets");
  command->add_option("--data-dir", options->data_dir, "Folder with the g2o datasets")
      ->capture_default_str();
  command->add_option("--grid-side", options->grid_side, "Lattice side of the generated Grid")
      ->capture_default_str();
  AddPartitionerOptions(command, &options->partitioner);
  command
      ->add_option("--seeds",
                   options->seeds,
                   "Scenarios per dataset (seeds --seed, --seed + 1, ...); rows are their means")
      ->capture_default_str();
  command->add_option("--csv", options->csv, "Also write the table as CSV to this file");
  AddCommonOptions(command, &options->common);
  command->callback([options, exit_code] { *exit_code = RunBenchPartition(*options); });
}

}  // namespace bdpgo::cli

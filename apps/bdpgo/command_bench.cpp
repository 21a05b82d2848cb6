// `bdpgo bench central`: the centralized reference solver on the paper's datasets, timed.
#include <algorithm>
#include <memory>

#include <fmt/format.h>

#include <bdpgo/io/dataset.hpp>
#include <bdpgo/solver/central.hpp>

#include "benchmark_datasets.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "table.hpp"

namespace bdpgo::cli {
namespace {

struct BenchOptions {
  std::string data_dir = io::DefaultDataDir().string();
  int repeat = 3;
  int grid_side = 20;  // the paper's Grid
  int num_threads = 1;
  std::string csv;
  CommonOptions common;
};

Table CentralTable() {
  return Table({{"dataset", "dataset"},
                {"poses", "poses"},
                {"edges", "edges"},
                {"cost", "cost"},
                {"LM time s", "lm_time_s", 3},
                {"init s", "init_time_s", 3},
                {"iterations", "iterations"},
                {"termination", "termination"},
                {"final chi2", "final_chi2", 6},
                {"final chordal", "final_chordal", 6}});
}

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Solves a fresh copy of the graph `repeat` times and adds a row with the median time; the costs
// are those of the last run (every run computes the same thing).
Status TimeCentral(const BenchmarkDataset& dataset,
                   solver::CostType cost,
                   const BenchOptions& options,
                   Table* table) {
  std::vector<double> times;
  solver::Summary last;
  for (int run = 0; run < options.repeat; ++run) {
    AnyPoseGraph graph = dataset.graph;
    solver::CentralOptions central;
    central.cost = cost;
    central.num_threads = options.num_threads;
    Result<solver::Summary> summary =
        std::visit([&](auto& g) { return solver::SolveCentral(&g, central); }, graph);
    if (!summary.ok()) return summary.status();
    times.push_back(summary->time_s);
    last = *summary;
  }
  const auto [vertices, edges] = std::visit(
      [](const auto& g) { return std::pair(g.num_vertices(), g.num_edges()); }, dataset.graph);
  table->AddRow({dataset.name,
                 vertices,
                 edges,
                 solver::ToString(cost),
                 Median(times),
                 last.initialization_time_s,
                 last.iterations,
                 solver::ToString(last.termination),
                 last.final.chi2,
                 last.final.chordal});
  return Status::Ok();
}

int RunBenchCentral(const BenchOptions& options) {
  if (options.repeat < 1) return ReportError(Status::InvalidArgument("--repeat must be >= 1"));
  Result<std::vector<BenchmarkDataset>> datasets =
      LoadBenchmarkDatasets(options.data_dir, options.grid_side);
  if (!datasets.ok()) return ReportError(datasets.status());
  Table table = CentralTable();
  Progress progress(2 * datasets->size());
  for (const BenchmarkDataset& dataset : *datasets) {
    for (solver::CostType cost : {solver::CostType::kChi2, solver::CostType::kChordal}) {
      progress.Step(fmt::format("{} {}", dataset.name, solver::ToString(cost)));
      if (const Status s = TimeCentral(dataset, cost, options, &table); !s.ok())
        return ReportError(s);
    }
  }
  if (!options.csv.empty()) {
    if (const Status s = table.WriteCsv(options.csv); !s.ok()) return ReportError(s);
  }
  if (options.common.json) {
    PrintJson({{"machine", DescribeMachine()},
               {"repeat", options.repeat},
               {"threads", options.num_threads},
               {"rows", table.ToJson()}});
  } else {
    fmt::print(
        "Central solver (Ceres LM, sparse normal Cholesky, chordal initialization), {} thread(s), "
        "median of {} runs\nMachine: {}\n\n{}",
        options.num_threads,
        options.repeat,
        DescribeMachine(),
        table.ToMarkdown());
  }
  return kExitOk;
}

}  // namespace

void AddBenchCommand(CLI::App* app, int* exit_code) {
  CLI::App* bench =
      app->add_subcommand("bench", "Reproduce the paper's measurements on the standard datasets");
  bench->require_subcommand(1);
  auto options = std::make_shared<BenchOptions>();
  CLI::App* central = bench->add_subcommand(
      "central",
      "Time the centralized reference solver\n"
      "  e.g. bdpgo bench central --data-dir ../shared/datasets --csv central.csv");
  central->add_option("--data-dir", options->data_dir, "Folder with the g2o datasets")
      ->capture_default_str();
  central->add_option("--repeat", options->repeat, "Runs per measurement; the median is reported")
      ->capture_default_str();
  central->add_option("--grid-side", options->grid_side, "Lattice side of the generated Grid")
      ->capture_default_str();
  central->add_option("--threads", options->num_threads, "Threads for Ceres")
      ->capture_default_str();
  central->add_option("--csv", options->csv, "Also write the table as CSV to this file");
  AddCommonOptions(central, &options->common);
  central->callback([options, exit_code] { *exit_code = RunBenchCentral(*options); });
  AddBenchPartitionCommand(bench, exit_code);
  AddBenchSolverCommands(bench, exit_code);
  AddBenchSplitCommand(bench, exit_code);
  AddBenchLcmCommand(bench, exit_code);
  AddBenchPaperCommand(bench, exit_code);
}

}  // namespace bdpgo::cli

// `bdpgo bench central`: the centralized reference solver on the paper's datasets, timed.
#include <algorithm>
#include <fstream>
#include <memory>

#include <fmt/format.h>

#include <bdpgo/io/dataset.hpp>
#include <bdpgo/solver/central.hpp>

#include "benchmark_datasets.hpp"
#include "cli_common.hpp"
#include "commands.hpp"

namespace bdpgo::cli {
namespace {

struct BenchOptions {
  std::string data_dir = io::DefaultDataDir().string();
  int repeat = 3;
  int num_threads = 1;
  std::string csv;
  CommonOptions common;
};

struct CentralRow {
  std::string dataset;
  std::string cost;
  std::size_t vertices = 0;
  std::size_t edges = 0;
  double median_time_s = 0.0;
  double initialization_time_s = 0.0;
  int iterations = 0;
  std::string termination;
  double final_chi2 = 0.0;
  double final_chordal = 0.0;
};

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Solves a fresh copy of the graph `repeat` times; the costs are those of the last run (every run
// computes the same thing).
Result<CentralRow> TimeCentral(const BenchmarkDataset& dataset,
                               solver::CostType cost,
                               const BenchOptions& options) {
  CentralRow row;
  row.dataset = dataset.name;
  row.cost = solver::ToString(cost);
  std::vector<double> times;
  for (int run = 0; run < options.repeat; ++run) {
    AnyPoseGraph graph = dataset.graph;
    solver::CentralOptions central;
    central.cost = cost;
    central.num_threads = options.num_threads;
    Result<solver::Summary> summary =
        std::visit([&](auto& g) { return solver::SolveCentral(&g, central); }, graph);
    if (!summary.ok()) return summary.status();
    times.push_back(summary->time_s);
    row.initialization_time_s = summary->initialization_time_s;
    row.iterations = summary->iterations;
    row.termination = solver::ToString(summary->termination);
    row.final_chi2 = summary->final.chi2;
    row.final_chordal = summary->final.chordal;
    std::visit(
        [&](const auto& g) {
          row.vertices = g.num_vertices();
          row.edges = g.num_edges();
        },
        graph);
  }
  row.median_time_s = Median(times);
  return row;
}

void PrintTable(const std::vector<CentralRow>& rows, const BenchOptions& options) {
  fmt::print(
      "Central solver (Ceres LM, sparse normal Cholesky, chordal initialization), {} thread(s), "
      "median of {} runs\n",
      options.num_threads,
      options.repeat);
  fmt::print("Machine: {}\n\n", DescribeMachine());
  fmt::print(
      "| dataset | poses | edges | cost | LM time s | init s | iterations | termination | final "
      "chi2 | final chordal |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const CentralRow& r : rows) {
    fmt::print("| {} | {} | {} | {} | {:.3f} | {:.3f} | {} | {} | {:.6f} | {:.6f} |\n",
               r.dataset,
               r.vertices,
               r.edges,
               r.cost,
               r.median_time_s,
               r.initialization_time_s,
               r.iterations,
               r.termination,
               r.final_chi2,
               r.final_chordal);
  }
}

Status WriteCsv(const std::vector<CentralRow>& rows, const std::string& path) {
  std::ofstream out(path);
  if (!out) return Status::IoError(fmt::format("{}: cannot open for writing", path));
  out << "dataset,poses,edges,cost,lm_time_s,init_time_s,iterations,termination,final_chi2,final_"
         "chordal\n";
  for (const CentralRow& r : rows) {
    out << fmt::format("{},{},{},{},{:.6f},{:.6f},{},{},{:.9g},{:.9g}\n",
                       r.dataset,
                       r.vertices,
                       r.edges,
                       r.cost,
                       r.median_time_s,
                       r.initialization_time_s,
                       r.iterations,
                       r.termination,
                       r.final_chi2,
                       r.final_chordal);
  }
  return out ? Status::Ok() : Status::IoError(fmt::format("{}: write failed", path));
}

int RunBenchCentral(const BenchOptions& options) {
  if (options.repeat < 1) return ReportError(Status::InvalidArgument("--repeat must be >= 1"));
  Result<std::vector<BenchmarkDataset>> datasets = LoadBenchmarkDatasets(options.data_dir);
  if (!datasets.ok()) return ReportError(datasets.status());
  std::vector<CentralRow> rows;
  const std::size_t total = 2 * datasets->size();
  for (const BenchmarkDataset& dataset : *datasets) {
    for (solver::CostType cost : {solver::CostType::kChi2, solver::CostType::kChordal}) {
      fmt::print(
          stderr, "[{}/{}] {} {}\n", rows.size() + 1, total, dataset.name, solver::ToString(cost));
      Result<CentralRow> row = TimeCentral(dataset, cost, options);
      if (!row.ok()) return ReportError(row.status());
      rows.push_back(*row);
    }
  }
  if (!options.csv.empty()) {
    if (const Status s = WriteCsv(rows, options.csv); !s.ok()) return ReportError(s);
  }
  if (options.common.json) {
    nlohmann::json document = {{"machine", DescribeMachine()},
                               {"repeat", options.repeat},
                               {"threads", options.num_threads}};
    for (const CentralRow& r : rows) {
      document["rows"].push_back({{"dataset", r.dataset},
                                  {"poses", r.vertices},
                                  {"edges", r.edges},
                                  {"cost", r.cost},
                                  {"lm_time_s", r.median_time_s},
                                  {"init_time_s", r.initialization_time_s},
                                  {"iterations", r.iterations},
                                  {"termination", r.termination},
                                  {"final_chi2", r.final_chi2},
                                  {"final_chordal", r.final_chordal}});
    }
    PrintJson(document);
  } else {
    PrintTable(rows, options);
  }
  return kExitOk;
}

}  // namespace

void AddBenchCommand(CLI::App* app, int* exit_code) {
  CLI::App* bench =
      app->add_subcommand("bench", "Reproduce the paper's measurements on the standard datasets");
  bench->require_subcommand(1);
  auto options = std::make_shared<BenchOptions>();
  CLI::App* central = bench->add_subcommand("central", "Time the centralized reference solver");
  central->add_option("--data-dir", options->data_dir, "Folder with the g2o datasets")
      ->capture_default_str();
  central->add_option("--repeat", options->repeat, "Runs per measurement; the median is reported")
      ->capture_default_str();
  central->add_option("--threads", options->num_threads, "Threads for Ceres")
      ->capture_default_str();
  central->add_option("--csv", options->csv, "Also write the table as CSV to this file");
  AddCommonOptions(central, &options->common);
  central->callback([options, exit_code] { *exit_code = RunBenchCentral(*options); });
}

}  // namespace bdpgo::cli

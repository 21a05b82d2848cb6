// `bdpgo bench dgs` and `bdpgo bench asapp`: the paper's Tables II and III. The protocol of the
// paper: a swarm scenario of each dataset, and a distributed solve every `--solve-every` new
// keyframes, from the raw initial values, on the partition the swarm has at that moment; the
// rows are the means over the solves of every seed's scenario. `bench dgs` also solves each full
// graph (the first seed's) with 10 robots, 1 robot and the central solver, side by side.
#include <algorithm>
#include <limits>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include <bdpgo/io/dataset.hpp>
#include <bdpgo/partition/factor_work.hpp>

#include "benchmark_datasets.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "distributed_solve.hpp"
#include "paper_tables.hpp"
#include "partitioner_options.hpp"
#include "progress.hpp"
#include "scenario_replay.hpp"
#include "solve_log.hpp"
#include "table.hpp"

namespace bdpgo::cli {
namespace {

struct BenchSolverOptions {
  std::string solver;  // "dgs" or "asapp"
  std::string data_dir = io::DefaultDataDir().string();
  int grid_side = 20;
  PartitionerOptions partitioner;
  DistributedOptions distributed;
  int solve_every = 10;  // keyframes between solves (the paper: 10)
  // Per run; 0: every solve point; else evenly spaced ones. Every point of Grid's 800 would take
  // 40 minutes per method here, and 50 points estimate the mean of all within a few percent.
  int max_solves = 50;
  // Scenarios per dataset (seeds --seed, --seed + 1, ...). The scenario moves the mean final cost
  // more than the partitioner does (Intel's Proposed, seeds 1 to 8: 0.200-0.261), so one seed
  // is no measurement of it.
  int seeds = 3;
  bool full_graph = true;
  // DGS: the partitioners of NoFENNEL and Proposed learn from the robots' measured times
  // (IncrementalOptions::time_feedback), each sampled solve preceded by the swarm's solve before
  // it, whose times they learn from.
  bool time_feedback = false;
  std::string csv;
  std::string solves_log;  // JSON Lines of every sampled solve (SolveLog); empty: none
  CommonOptions common;
};

constexpr partition::PartitionMethod kMethods[] = {
    partition::PartitionMethod::kBaseline,
    partition::PartitionMethod::kNoFennel,
    partition::PartitionMethod::kProposed,
};

// Means over the solves of one run, or of several seeds' runs pooled.
struct ProtocolMeans {
  int solves = 0;
  int failures = 0;
  double time_ms = 0.0;
  double utilization = 0.0;
  double iterations = 0.0;
  double iteration_imbalance = 0.0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  double comm_bytes = 0.0;
  double additional_edges = 0.0;
  // The lowest and highest of the seeds' mean final costs: the scenarios' spread.
  double seed_final_cost_min = std::numeric_limits<double>::infinity();
  double seed_final_cost_max = -std::numeric_limits<double>::infinity();

  void Add(const nlohmann::json& j) {
    ++solves;
    time_ms += j["time_ms"].get<double>();
    utilization += j["utilization"].get<double>();
    iterations += j["iterations"].get<double>();
    iteration_imbalance += j["iteration_imbalance"].get<double>();
    initial_cost += j["initial_cost"].get<double>();
    final_cost += j["final_cost"].get<double>();
    comm_bytes += j["comm_bytes"].get<double>();
    additional_edges += j["additional_edges"].get<double>();
  }
  // Records the mean final cost of the solves added since `before` (one seed's run).
  void CloseSeed(const ProtocolMeans& before) {
    const int added = solves - before.solves;
    if (added == 0) return;
    const double seed_mean = (final_cost - before.final_cost) / added;
    seed_final_cost_min = std::min(seed_final_cost_min, seed_mean);
    seed_final_cost_max = std::max(seed_final_cost_max, seed_mean);
  }
  [[nodiscard]] double Mean(double sum) const { return solves == 0 ? 0.0 : sum / solves; }
  [[nodiscard]] nlohmann::json SeedRange(double bound) const {
    return solves == 0 ? nlohmann::json("-") : nlohmann::json(bound);
  }
};

// The keyframe counts at which the run solves.
std::vector<std::size_t> SolvePoints(std::size_t keyframes, const BenchSolverOptions& options) {
  std::vector<std::size_t> all;
  const auto every = static_cast<std::size_t>(options.solve_every);
  for (std::size_t k = every; k <= keyframes; k += every) all.push_back(k);
  if (options.max_solves <= 0 || all.size() <= static_cast<std::size_t>(options.max_solves))
    return all;
  std::vector<std::size_t> chosen;
  const auto wanted = static_cast<std::size_t>(options.max_solves);
  for (std::size_t i = 1; i <= wanted; ++i) chosen.push_back(all[i * all.size() / wanted - 1]);
  return chosen;
}

// Gives the robots' times of a solve to the partitioner that made its parts.
template <int D>
void FeedTimes(const solver::DistributedStatistics& statistics, ScenarioReplay<D>* replay) {
  std::vector<double> seconds(replay->partitioner().options().num_parts, 0.0);
  for (std::size_t i = 0; i < statistics.robot_ids.size(); ++i)
    seconds[statistics.robot_ids[i]] = statistics.robot_time_s[i];
  if (const Status s = replay->ObserveDgsTimes(seconds); !s.ok()) {
    fmt::print(stderr,
               "bdpgo: the robots' times at {} keyframes were refused: {}\n",
               replay->keyframes(),
               s.message());
  }
}

// A solve of the replay's graph on its current partition; its times go to the partitioner when
// it learns from them.
template <int D>
Result<DistributedRun<D>> SolveReplay(ScenarioReplay<D>* replay,
                                      const BenchSolverOptions& options) {
  Result<DistributedRun<D>> run = SolveDistributed(replay->DeliveredGraph(),
                                                   replay->Owners(),
                                                   options.partitioner.incremental.num_parts,
                                                   options.distributed);
  if (run.ok() && replay->partitioner().options().time_feedback)
    FeedTimes(run->summary.distributed, replay);
  return run;
}

// With the time feedback, the swarm's solve before `point` (a solve every --solve-every
// keyframes), unless the run solved there already: the partitioner learns from its times, the
// means do not count it.
template <int D>
void SolveBefore(std::size_t point, const BenchSolverOptions& options, ScenarioReplay<D>* replay) {
  const auto every = static_cast<std::size_t>(options.solve_every);
  if (!replay->partitioner().options().time_feedback || point <= every ||
      replay->keyframes() >= point - every) {
    return;
  }
  while (replay->keyframes() < point - every) replay->Step();
  // A failure here repeats at the protocol's solve, which reports it.
  (void)SolveReplay(replay, options);
}

// One seed's scenario of a dataset under the protocol.
struct ProtocolRun {
  std::string label;        // for people: "Torus seed 2", or "Torus" when one seed runs
  SolvePoint point;         // the dataset and the seed; each solve adds its method and keyframes
  SolveLog* log = nullptr;  // with --log-solves
};

// Each robot's DGS work as the factor balance predicts it for the partition being solved
// (PartFactorWork, without the time feedback's scales): the log sets it beside the robots'
// measured times, so that a study of the prediction's miss needs no build of its own.
template <int D>
std::vector<double> PredictedDgsWork(const ScenarioReplay<D>& replay) {
  const partition::IncrementalPartitioner& partitioner = replay.partitioner();
  const partition::IncrementalOptions& options = partitioner.options();
  return partition::PartFactorWork(partitioner.CurrentAdjacency(),
                                   partitioner.partition().labels(),
                                   options.num_parts,
                                   options.factor_balance.flagged_pose_stage,
                                   D);
}

// One solve of the protocol at the replay's current keyframe, added to `means` (a failure is
// counted and reported, naming the run and the keyframe) and to the log.
template <int D>
void SolveAt(ScenarioReplay<D>* replay,
             partition::PartitionMethod method,
             const BenchSolverOptions& options,
             const ProtocolRun& protocol_run,
             ProtocolMeans* means) {
  SolvePoint point = protocol_run.point;
  point.method = ToString(method);
  point.keyframes = replay->keyframes();
  Result<DistributedRun<D>> run = SolveReplay(replay, options);
  if (!run.ok()) {
    ++means->failures;
    fmt::print(stderr,
               "bdpgo: {} {} at {} keyframes: {}\n",
               protocol_run.label,
               point.method,
               point.keyframes,
               run.status().message());
    if (protocol_run.log != nullptr) protocol_run.log->WriteFailure(point, run.status().message());
    return;
  }
  const nlohmann::json summary = DistributedJson(run->summary, std::nullopt);
  means->Add(summary);
  if (protocol_run.log == nullptr) return;
  nlohmann::json logged = summary;
  if (options.solver == "dgs") logged["robot_predicted_work"] = PredictedDgsWork(*replay);
  protocol_run.log->Write(point, logged);
}

// Every method's run on one scenario, added to `means` (one per method). The runs are interleaved:
// at each solve point every method's replay catches up and solves before the next point, so a slow
// phase of the machine falls on all methods alike and their ratios, measured side by side, hold.
template <int D>
void RunProtocols(const sim::Scenario<D>& scenario,
                  const BenchSolverOptions& options,
                  const ProtocolRun& run,
                  Progress* progress,
                  std::vector<ProtocolMeans>* means) {
  std::vector<std::unique_ptr<ScenarioReplay<D>>> replays;
  for (partition::PartitionMethod method : kMethods) {
    partition::IncrementalOptions incremental = options.partitioner.incremental;
    incremental.method = method;
    // Baseline's parts are the robots' own: no balance to correct.
    incremental.time_feedback =
        incremental.time_feedback && method != partition::PartitionMethod::kBaseline;
    replays.push_back(std::make_unique<ScenarioReplay<D>>(scenario, incremental));
  }
  for (std::size_t point : SolvePoints(scenario.stream.size(), options)) {
    for (std::size_t m = 0; m < std::size(kMethods); ++m) {
      ScenarioReplay<D>& replay = *replays[m];
      SolveBefore(point, options, &replay);
      while (replay.keyframes() < point) replay.Step();
      progress->Step(fmt::format("{} {} at {} keyframes", run.label, ToString(kMethods[m]), point));
      SolveAt(&replay, kMethods[m], options, run, &(*means)[m]);
    }
  }
}

Table ProtocolTable(const std::string& solver) {
  if (solver == "asapp") {
    return Table({{"dataset", "dataset"},
                  {"method", "method"},
                  {"solves", "solves"},
                  {"iter. imbalance %", "iteration_imbalance_percent", 1},
                  {"iterations", "iterations", 1},
                  {"initial cost", "initial_cost", 4},
                  {"final cost", "final_cost", 4},
                  {"lowest seed", "final_cost_lowest_seed", 4},
                  {"highest seed", "final_cost_highest_seed", 4},
                  {"comm bytes", "comm_bytes", 0},
                  {"paper iter. imb. %", "paper_iteration_imbalance_percent", 1},
                  {"paper initial", "paper_initial_cost", 2},
                  {"paper final", "paper_final_cost", 2},
                  {"paper comm", "paper_comm_bytes", 0}});
  }
  return Table({{"dataset", "dataset"},
                {"method", "method"},
                {"solves", "solves"},
                {"add. edges", "additional_edges", 1},
                {"time ms", "time_ms", 2},
                {"util. %", "utilization_percent", 1},
                {"iterations", "iterations", 1},
                {"initial cost", "initial_cost", 2},
                {"final cost", "final_cost", 4},
                {"lowest seed", "final_cost_lowest_seed", 4},
                {"highest seed", "final_cost_highest_seed", 4},
                {"comm bytes", "comm_bytes", 0},
                {"failures", "failures"},
                {"paper add. edges", "paper_additional_edges", 1},
                {"paper time ms", "paper_time_ms", 1},
                {"paper util. %", "paper_utilization_percent", 1},
                {"paper iterations", "paper_iterations", 1},
                {"paper initial", "paper_initial_cost", 2},
                {"paper final", "paper_final_cost", 2},
                {"paper comm", "paper_comm_bytes", 0}});
}

void AddProtocolRow(const std::string& dataset,
                    partition::PartitionMethod method,
                    const ProtocolMeans& m,
                    const std::string& solver,
                    Table* table) {
  const std::string name = ToString(method);
  const nlohmann::json none = "-";
  const auto value = [&](const auto& paper, auto field) {
    return paper ? nlohmann::json((*paper).*field) : none;
  };
  if (solver == "asapp") {
    const auto paper = PaperTableIII(dataset, name);
    table->AddRow({dataset,
                   name,
                   m.solves,
                   100.0 * m.Mean(m.iteration_imbalance),
                   m.Mean(m.iterations),
                   m.Mean(m.initial_cost),
                   m.Mean(m.final_cost),
                   m.SeedRange(m.seed_final_cost_min),
                   m.SeedRange(m.seed_final_cost_max),
                   m.Mean(m.comm_bytes),
                   value(paper, &PaperAsappRow::iteration_imbalance_percent),
                   value(paper, &PaperAsappRow::initial_cost),
                   value(paper, &PaperAsappRow::final_cost),
                   value(paper, &PaperAsappRow::comm_bytes)});
    return;
  }
  const auto paper = PaperTableII(dataset, name);
  table->AddRow({dataset,
                 name,
                 m.solves,
                 m.Mean(m.additional_edges),
                 m.Mean(m.time_ms),
                 100.0 * m.Mean(m.utilization),
                 m.Mean(m.iterations),
                 m.Mean(m.initial_cost),
                 m.Mean(m.final_cost),
                 m.SeedRange(m.seed_final_cost_min),
                 m.SeedRange(m.seed_final_cost_max),
                 m.Mean(m.comm_bytes),
                 m.failures,
                 paper && paper->additional_edges ? nlohmann::json(*paper->additional_edges) : none,
                 value(paper, &PaperDgsRow::time_ms),
                 value(paper, &PaperDgsRow::utilization_percent),
                 value(paper, &PaperDgsRow::iterations),
                 value(paper, &PaperDgsRow::initial_cost),
                 value(paper, &PaperDgsRow::final_cost),
                 value(paper, &PaperDgsRow::comm_bytes)});
}

Table FullGraphTable() {
  return Table({{"dataset", "dataset"},
                {"weights", "weights"},
                {"DGS 10 robots ms", "dgs10_ms", 2},
                {"DGS 1 robot ms", "dgs1_ms", 2},
                {"central ms", "central_ms", 1},
                {"10 / 1", "ratio_to_one_robot", 3},
                {"10 / central", "ratio_to_central", 4},
                {"util. %", "utilization_percent", 1},
                {"F*", "optimum_chordal", 6},
                {"gap 10 robots %", "gap10_percent", 3},
                {"gap 1 robot %", "gap1_percent", 3}});
}

// The full graph with the Proposed partition of the whole stream: 10 robots against 1, and
// against the central solver, once per weighting.
template <int D>
Status RunFullGraph(const sim::Scenario<D>& scenario,
                    const std::string& dataset,
                    const BenchSolverOptions& options,
                    Progress* progress,
                    Table* table) {
  const partition::IncrementalOptions& incremental = options.partitioner.incremental;
  const ReplayedGraph<D> replayed =
      ReplayAll(scenario, incremental, partition::PartitionMethod::kProposed);
  const PoseGraph<D>& graph = replayed.graph;
  const std::vector<RobotId>& owners = replayed.owners;
  progress->Step(fmt::format("{} full graph, central", dataset));
  Result<CentralReference> central = SolveCentralReference(graph);
  if (!central.ok()) return central.status();
  for (const ChordalWeighting weighting : {ChordalWeighting::kUnit, ChordalWeighting::kSeSync}) {
    progress->Step(fmt::format("{} full graph, DGS", dataset));
    DistributedOptions distributed = options.distributed;
    distributed.solver = "dgs";
    distributed.dgs.weighting = weighting;
    Result<DistributedRun<D>> many =
        SolveDistributed(graph, owners, incremental.num_parts, distributed);
    if (!many.ok()) return many.status();
    Result<DistributedRun<D>> one =
        SolveDistributed(graph, std::vector<RobotId>(graph.num_vertices(), 0), 1, distributed);
    if (!one.ok()) return one.status();
    const auto gap = [&](const DistributedRun<D>& run) {
      const std::optional<double> relative = central->Gap(run.summary.final.chordal);
      return relative ? nlohmann::json(100.0 * *relative) : nlohmann::json("-");
    };
    const double many_ms = 1e3 * many->summary.time_s;
    const double one_ms = 1e3 * one->summary.time_s;
    const double central_ms = 1e3 * central->time_s;
    table->AddRow({dataset,
                   weighting == ChordalWeighting::kUnit ? "unit" : "information",
                   many_ms,
                   one_ms,
                   central_ms,
                   many_ms / one_ms,
                   many_ms / central_ms,
                   100.0 * many->summary.distributed.Utilization(),
                   central->optimum_chordal,
                   gap(*many),
                   gap(*one)});
  }
  return Status::Ok();
}

std::size_t CountSolves(const std::vector<BenchmarkDataset>& datasets,
                        const BenchSolverOptions& options) {
  std::size_t steps = 0;
  for (const BenchmarkDataset& d : datasets) {
    const std::size_t n = std::visit([](const auto& g) { return g.num_vertices(); }, d.graph);
    steps += std::size(kMethods) * SolvePoints(n, options).size() *
             static_cast<std::size_t>(options.seeds);
    if (options.full_graph && options.solver == "dgs") steps += 3;
  }
  return steps;
}

// Every method on every seed's scenario of one dataset, the seeds' solves pooled per method; the
// first seed's full graph besides.
Status RunDataset(const BenchmarkDataset& dataset,
                  const BenchSolverOptions& options,
                  SolveLog* log,
                  Progress* progress,
                  Table* protocol,
                  Table* full) {
  std::vector<ProtocolMeans> means(std::size(kMethods));
  for (int i = 0; i < options.seeds; ++i) {
    BenchSolverOptions seeded = options;
    seeded.partitioner = WithSeedOffset(options.partitioner, i);
    Result<sim::AnyScenario> scenario =
        sim::MakeAnyScenario(dataset.graph, seeded.partitioner.scenario);
    if (!scenario.ok()) return scenario.status();
    ProtocolRun run;
    run.point.dataset = dataset.name;
    run.point.seed = seeded.partitioner.scenario.seed;
    run.label =
        options.seeds == 1 ? dataset.name : fmt::format("{} seed {}", dataset.name, run.point.seed);
    run.log = log;
    Status status = Status::Ok();
    std::visit(
        [&](const auto& sc) {
          const std::vector<ProtocolMeans> before = means;
          RunProtocols(sc, seeded, run, progress, &means);
          for (std::size_t m = 0; m < std::size(kMethods); ++m) means[m].CloseSeed(before[m]);
          if (i == 0 && options.full_graph && options.solver == "dgs")
            status = RunFullGraph(sc, dataset.name, seeded, progress, full);
        },
        *scenario);
    BDPGO_RETURN_IF_ERROR(status);
  }
  for (std::size_t m = 0; m < std::size(kMethods); ++m)
    AddProtocolRow(dataset.name, kMethods[m], means[m], options.solver, protocol);
  return Status::Ok();
}

// The variants of DGS beyond the paper's that the run uses, for the table's title.
std::string DescribeDgsVariants(const solver::DgsOptions& dgs) {
  std::vector<std::string> variants;
  if (!dgs.flagged_initialization) variants.emplace_back("every separator from the first sweep");
  if (dgs.coarse_correction) variants.emplace_back("the coarse correction");
  if (dgs.translation_stage) variants.emplace_back("the translation stage");
  if (variants.empty()) return "";
  return fmt::format(" (DGS with {})", fmt::join(variants, " and "));
}

std::string DescribeSeeds(const BenchSolverOptions& options) {
  const sim::ScenarioOptions& scenario = options.partitioner.scenario;
  const std::string paths = DescribePaths(scenario);
  if (options.seeds == 1) return fmt::format("seed {}, {}", scenario.seed, paths);
  return fmt::format("the pooled solves of seeds {}..{}, {}",
                     scenario.seed,
                     scenario.seed + static_cast<std::uint64_t>(options.seeds) - 1,
                     paths);
}

// Checks the options and completes what they imply (the solver's, the partitioner's defaults).
Status FinishBenchSolverOptions(BenchSolverOptions* options) {
  if (options->solve_every < 1) {
    return Status::InvalidArgument(
        fmt::format("--solve-every = {} must be at least 1", options->solve_every));
  }
  if (options->seeds < 1)
    return Status::InvalidArgument(fmt::format("--seeds = {} must be at least 1", options->seeds));
  options->distributed.solver = options->solver;
  MatchDgsFactorizations(options->distributed.dgs, &options->partitioner);
  if (options->time_feedback)
    options->partitioner.default_balance.factor_tolerance = kDgsFeedbackFactorTolerance;
  BDPGO_RETURN_IF_ERROR(FinishPartitionerOptions(&options->partitioner));
  if (options->time_feedback && options->partitioner.incremental.factor_balance.tolerance == 0.0) {
    return Status::InvalidArgument(
        "--time-feedback corrects the factor balance's predicted DGS work, which --balance, "
        "--work-tolerance or --paper-rule has turned off");
  }
  options->partitioner.incremental.time_feedback = options->time_feedback;
  BDPGO_RETURN_IF_ERROR(options->distributed.dgs.Validate());
  return options->distributed.asapp.Validate();
}

void PrintBenchJson(const BenchSolverOptions& options,
                    const ClockNoise& noise,
                    const Table& protocol,
                    const Table* full) {
  nlohmann::json j = {
      {"machine", DescribeMachine()},
      {"clock_noise",
       {{"slices", noise.slices},
        {"median_us", noise.median_s * 1e6},
        {"p99_us", noise.p99_s * 1e6},
        {"interrupted_fraction", noise.interrupted_fraction},
        {"reading_cost_us", noise.reading_cost_s * 1e6},
        {"wall_reading_cost_us", noise.wall_reading_cost_s * 1e6}}},
      {"solver", options.solver},
      {"coarse_correction", options.distributed.dgs.coarse_correction},
      {"translation_stage", options.distributed.dgs.translation_stage},
      {"flagged_initialization", options.distributed.dgs.flagged_initialization},
      {"timing_repeats", options.distributed.dgs.timing_repeats},
      {"timing_budget_s", options.distributed.dgs.timing_budget_s},
      {"robots", options.partitioner.scenario.robots},
      {"paths", sim::ToString(options.partitioner.scenario.paths)},
      {"length_ratio", options.partitioner.scenario.length_ratio},
      {"seeds",
       {options.partitioner.scenario.seed,
        options.partitioner.scenario.seed + static_cast<std::uint64_t>(options.seeds) - 1}},
      {"solve_every", options.solve_every},
      {"rows", protocol.ToJson()}};
  j.update(BalanceJson(options.partitioner.incremental));
  if (full != nullptr) j["full_graph"] = full->ToJson();
  PrintJson(j);
}

void PrintBenchTables(const BenchSolverOptions& options,
                      const ClockNoise& noise,
                      const Table& protocol,
                      const Table* full) {
  fmt::print(
      "Table {}: {}{} per solve, a solve every {} keyframes{}, {} robots{}, {}\nMachine: {} "
      "(robots' CPU time; time = the critical path)\nClock: {}\n\n{}",
      options.solver == "asapp" ? "III" : "II",
      options.solver,
      DescribeDgsVariants(options.distributed.dgs),
      options.solve_every,
      options.max_solves > 0
          ? fmt::format(" (at most {} per run, evenly spaced)", options.max_solves)
          : "",
      options.partitioner.scenario.robots,
      DescribeBalance(options.partitioner.incremental),
      DescribeSeeds(options),
      DescribeMachine(),
      DescribeClockNoise(noise, options.solver, options.distributed.dgs),
      protocol.ToMarkdown());
  if (full != nullptr) {
    fmt::print("\nThe full graphs (Proposed partition, seed {}):\n\n{}",
               options.partitioner.scenario.seed,
               full->ToMarkdown());
  }
}

int RunBenchSolver(BenchSolverOptions options) {
  if (const Status s = FinishBenchSolverOptions(&options); !s.ok()) return ReportError(s);
  Result<std::vector<BenchmarkDataset>> datasets =
      LoadBenchmarkDatasets(options.data_dir, options.grid_side);
  if (!datasets.ok()) return ReportError(datasets.status());
  std::optional<SolveLog> log;
  if (!options.solves_log.empty()) {
    Result<SolveLog> opened = SolveLog::Open(options.solves_log);
    if (!opened.ok()) return ReportError(opened.status());
    log.emplace(std::move(opened).value());
  }
  SolveLog* log_or_none = log ? &*log : nullptr;
  Table protocol = ProtocolTable(options.solver);
  Table full = FullGraphTable();
  Progress progress(CountSolves(*datasets, options));
  for (const BenchmarkDataset& dataset : *datasets) {
    const Status s = RunDataset(dataset, options, log_or_none, &progress, &protocol, &full);
    if (!s.ok()) return ReportError(s);
  }
  if (log) {
    if (const Status s = log->Close(); !s.ok()) return ReportError(s);
  }
  if (!options.csv.empty()) {
    if (const Status s = protocol.WriteCsv(options.csv); !s.ok()) return ReportError(s);
  }
  const Table* full_graph = options.full_graph && options.solver == "dgs" ? &full : nullptr;
  constexpr int kClockNoiseSlices = 10000;
  const ClockNoise noise = MeasureClockNoise(kClockNoiseSlices);
  if (options.common.json) {
    PrintBenchJson(options, noise, protocol, full_graph);
  } else {
    PrintBenchTables(options, noise, protocol, full_graph);
  }
  return kExitOk;
}

void AddBenchSolver(CLI::App* bench,
                    const std::string& solver,
                    const std::string& what,
                    int* exit_code) {
  auto options = std::make_shared<BenchSolverOptions>();
  options->solver = solver;
  if (solver == "asapp") {
    // 10 robots simulated for 5 s cost 50 s of CPU per solve: fewer, shorter solves by default.
    options->distributed.asapp.time_budget_s = 0.5;
    options->max_solves = 5;
    options->seeds = 1;
    options->full_graph = false;
  }
  UseSolverDefaults(solver, &options->partitioner);
  CLI::App* command =
      bench->add_subcommand(solver,
                            what + "\n  e.g. bdpgo bench " + solver +
                                " --data-dir ../shared/datasets --csv " + solver + ".csv");
  command->add_option("--data-dir", options->data_dir, "Folder with the g2o datasets")
      ->capture_default_str();
  command->add_option("--grid-side", options->grid_side, "Lattice side of the generated Grid")
      ->capture_default_str();
  AddPartitionerOptions(command, &options->partitioner);
  command->add_option("--solve-every", options->solve_every, "Keyframes between solves")
      ->capture_default_str();
  command
      ->add_option("--max-solves",
                   options->max_solves,
                   "Solves per run, evenly spaced over the solve points (0: all)")
      ->capture_default_str();
  command
      ->add_option("--seeds",
                   options->seeds,
                   "Scenarios per dataset (seeds --seed, --seed + 1, ...); rows pool their solves")
      ->capture_default_str();
  if (solver == "dgs") {
    command->add_flag("!--no-full-graph", options->full_graph, "Skip the full-graph comparison");
    command->add_flag("--time-feedback",
                      options->time_feedback,
                      fmt::format("NoFENNEL's and Proposed's factor balance scales each "
                                  "part's predicted work by the robots' measured times at the "
                                  "swarm's solve before (run too, uncounted, before each sampled "
                                  "solve), and evens it to --factor-tolerance {:g} unless told "
                                  "otherwise; the partitions then follow the clock and differ "
                                  "from run to run",
                                  kDgsFeedbackFactorTolerance));
  } else {
    command
        ->add_option("--time-budget",
                     options->distributed.asapp.time_budget_s,
                     "Simulated seconds per solve (the paper: 5)")
        ->capture_default_str();
  }
  AddConnectPartsFlag(command, &options->distributed);
  AddDgsVariantFlags(command, &options->distributed);
  AddTimingRunsOptions(command, &options->distributed);
  command->add_option("--csv", options->csv, "Also write the protocol table as CSV to this file");
  command->add_option("--log-solves",
                      options->solves_log,
                      "Also write every sampled solve to this file, one JSON object per line: "
                      "dataset, seed, method, keyframes and the solve's summary as `solve "
                      "--json` prints it (each robot's time, poses and factor flops; for DGS "
                      "also robot_predicted_work, the factor balance's prediction), or its "
                      "error");
  AddCommonOptions(command, &options->common);
  command->callback([options, exit_code] { *exit_code = RunBenchSolver(*options); });
}

}  // namespace

void AddBenchSolverCommands(CLI::App* bench, int* exit_code) {
  AddBenchSolver(
      bench, "dgs", "The paper's Table II: DGS under the protocol, and full graphs", exit_code);
  AddBenchSolver(bench, "asapp", "The paper's Table III: ASAPP under the protocol", exit_code);
}

}  // namespace bdpgo::cli

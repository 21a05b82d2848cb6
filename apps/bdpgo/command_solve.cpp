#include <memory>
#include <optional>

#include <fmt/format.h>

#include <bdpgo/io/g2o.hpp>
#include <bdpgo/sim/scenario_io.hpp>
#include <bdpgo/solver/central.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "distributed_solve.hpp"
#include "graph_statistics.hpp"
#include "partitioner_options.hpp"
#include "scenario_replay.hpp"
#include "solve_report.hpp"

namespace bdpgo::cli {
namespace {

struct SolveOptions {
  std::string path;
  std::string solver = "central";
  std::string cost = "chi2";
  std::string initialization = "chordal";
  std::string output;
  std::string ground_truth;
  solver::CentralOptions central;
  io::ReadOptions read;
  CommonOptions common;
  // Distributed solvers.
  std::string partition_method = "proposed";
  PartitionerOptions partitioner;
  DistributedOptions distributed;
  std::string update = "gauss-seidel";
  std::string weights = "unit";
  std::string asapp_weights = "information";
  std::string timing = "measured";
  double latency_ms = 20.0;
  bool no_reference = false;
  std::string trace_path;  // per robot and step times, CSV
};

template <int D>
Result<std::optional<GroundTruthErrors>> CompareWithTruth(const SolveOptions& options,
                                                          const std::vector<Pose<D>>& input,
                                                          const std::vector<Pose<D>>& final) {
  if (options.ground_truth.empty()) return std::optional<GroundTruthErrors>();
  Result<AnyPoseGraph> truth_graph = LoadGraph(options.ground_truth, options.read);
  if (!truth_graph.ok()) return truth_graph.status();
  const auto* truth = std::get_if<PoseGraph<D>>(&*truth_graph);
  if (truth == nullptr) {
    return Status::InvalidArgument(fmt::format("{}: the ground truth is {}D, the graph {}D",
                                               options.ground_truth,
                                               Dimension(*truth_graph),
                                               D));
  }
  const std::vector<Pose<D>> truth_poses = truth->Poses();
  Result<solver::TrajectoryError> input_error =
      solver::ComputeTrajectoryError<D>(input, truth_poses);
  if (!input_error.ok()) return input_error.status();
  Result<solver::TrajectoryError> final_error =
      solver::ComputeTrajectoryError<D>(final, truth_poses);
  if (!final_error.ok()) return final_error.status();
  return std::optional<GroundTruthErrors>(GroundTruthErrors{*input_error, *final_error});
}

template <int D>
int Solve(const SolveOptions& options, PoseGraph<D>* graph) {
  const std::vector<Pose<D>> input = graph->Poses();
  Result<solver::Summary> summary = solver::SolveCentral(graph, options.central);
  if (!summary.ok()) return ReportError(summary.status());
  Result<std::optional<GroundTruthErrors>> errors =
      CompareWithTruth<D>(options, input, graph->Poses());
  if (!errors.ok()) return ReportError(errors.status());
  if (!options.output.empty()) {
    const Status written = io::WriteG2oFile(*graph, options.output);
    if (!written.ok()) return ReportError(written);
  }
  if (options.common.json) {
    nlohmann::json document = ToJson(*summary, *errors);
    document["path"] = options.path;
    document["dimension"] = D;
    document["vertices"] = graph->num_vertices();
    document["edges"] = graph->num_edges();
    PrintJson(document);
  } else {
    fmt::print("{}: {}D, {} vertices, {} edges\n",
               options.path,
               D,
               graph->num_vertices(),
               graph->num_edges());
    PrintSummary(*summary, *errors);
    if (!options.output.empty()) fmt::print("  wrote {}\n", options.output);
  }
  return summary->IsSolutionUsable() ? kExitOk : kExitFailure;
}

// A scenario is solved as the swarm holds it at the end of its stream: the graph in arrival
// order on the final partition (ReplayedGraph).
template <int D>
int SolveScenario(const SolveOptions& options, const sim::Scenario<D>& scenario) {
  const std::size_t robots = options.partitioner.incremental.num_parts;
  const ReplayedGraph<D> replayed =
      ReplayAll(scenario, options.partitioner.incremental, options.partitioner.incremental.method);
  Result<DistributedRun<D>> run =
      SolveDistributed(replayed.graph, replayed.owners, robots, options.distributed);
  if (!run.ok()) return ReportError(run.status());
  std::optional<CentralReference> reference;
  if (!options.no_reference) {
    Result<CentralReference> central = SolveCentralReference(replayed.graph);
    if (!central.ok()) return ReportError(central.status());
    reference = *central;
  }
  if (!options.trace_path.empty()) {
    if (const Status s = WriteStepTimes(run->summary.distributed, options.trace_path); !s.ok())
      return ReportError(s);
  }
  if (!options.output.empty()) {
    PoseGraph<D> solved = scenario.graph;
    solved.SetPoses(replayed.InScenarioOrder(std::span<const Pose<D>>(run->poses)));
    if (const Status s = io::WriteG2oFile(solved, options.output); !s.ok()) return ReportError(s);
  }
  nlohmann::json j = DistributedJson(run->summary, reference);
  j["path"] = options.path;
  j["partition"] = options.partition_method;
  j.update(BalanceJson(options.partitioner.incremental));
  j["dimension"] = D;
  j["vertices"] = scenario.graph.num_vertices();
  j["edges"] = scenario.graph.num_edges();
  if (options.common.json) {
    PrintJson(j);
  } else {
    PrintDistributedSummary(j);
  }
  return kExitOk;
}

int RunDistributedSolve(SolveOptions options) {
  const bool known =
      partition::FromString(options.partition_method, &options.partitioner.incremental.method) &&
      solver::FromString(options.update, &options.distributed.dgs.update) &&
      solver::FromString(options.timing, &options.distributed.asapp.timing);
  BDPGO_ASSERT(known, "the parser checks the choices");
  options.distributed.solver = options.solver;
  options.distributed.dgs.weighting =
      options.weights == "unit" ? ChordalWeighting::kUnit : ChordalWeighting::kSeSync;
  options.distributed.asapp.weighting =
      options.asapp_weights == "unit" ? ChordalWeighting::kUnit : ChordalWeighting::kSeSync;
  options.distributed.asapp.latency_s = 1e-3 * options.latency_ms;
  UseSolverDefaults(options.solver, &options.partitioner);
  MatchDgsFactorizations(options.distributed.dgs, &options.partitioner);
  if (const Status s = FinishPartitionerOptions(&options.partitioner); !s.ok())
    return ReportError(s);
  if (const Status s = options.distributed.dgs.Validate(); !s.ok()) return ReportError(s);
  if (const Status s = options.distributed.asapp.Validate(); !s.ok()) return ReportError(s);
  const auto solve = [&](const auto& scenario) { return SolveScenario(options, scenario); };
  Result<sim::AnyScenario> scenario =
      LoadScenario(options.path, options.read, &options.partitioner);
  if (!scenario.ok()) return ReportError(scenario.status());
  return std::visit(solve, *scenario);
}

int RunSolve(SolveOptions options) {
  if (options.solver != "central") return RunDistributedSolve(std::move(options));
  const bool known = solver::FromString(options.cost, &options.central.cost) &&
                     solver::FromString(options.initialization, &options.central.initialization);
  BDPGO_ASSERT(known, "the parser checks the choices");
  if (const Status valid = options.central.Validate(); !valid.ok()) return ReportError(valid);
  Result<AnyPoseGraph> graph = LoadGraph(options.path, options.read);
  if (!graph.ok()) return ReportError(graph.status());
  return std::visit([&](auto& g) { return Solve(options, &g); }, *graph);
}

void AddDistributedOptions(CLI::App* command, SolveOptions* options) {
  command
      ->add_option("--partition",
                   options->partition_method,
                   "dgs/asapp: how the swarm's stream was partitioned")
      ->check(CLI::IsMember(partition::PartitionMethodNames()))
      ->capture_default_str();
  AddPartitionerOptions(command, &options->partitioner);
  solver::DgsOptions& dgs = options->distributed.dgs;
  command->add_option("--dgs-iterations", dgs.max_iterations, "DGS sweeps per stage")
      ->capture_default_str();
  command
      ->add_option("--rotation-threshold", dgs.rotation_threshold, "DGS stage 1 change threshold")
      ->capture_default_str();
  command->add_option("--pose-threshold", dgs.pose_threshold, "DGS stage 2 change threshold")
      ->capture_default_str();
  command->add_option("--update", options->update, "DGS update rule")
      ->check(CLI::IsMember({"gauss-seidel", "jacobi"}))
      ->capture_default_str();
  command->add_option("--relaxation", dgs.relaxation, "DGS relaxation gamma (SOR/JOR), in (0, 2)")
      ->capture_default_str();
  AddConnectPartsFlag(command, &options->distributed);
  AddDgsVariantFlags(command, &options->distributed);
  AddTimingRunsOptions(command, &options->distributed);
  command->add_option("--weights", options->weights, "DGS edge weights (the paper's DGS: unit)")
      ->check(CLI::IsMember({"unit", "information"}))
      ->capture_default_str();
  command->add_option("--asapp-weights", options->asapp_weights, "ASAPP edge weights")
      ->check(CLI::IsMember({"unit", "information"}))
      ->capture_default_str();
  solver::AsappOptions& asapp = options->distributed.asapp;
  command->add_option("--step-size", asapp.step_size, "ASAPP step (0: 0.5/L, automatic)")
      ->capture_default_str();
  command->add_option("--time-budget", asapp.time_budget_s, "ASAPP simulated seconds")
      ->capture_default_str();
  command
      ->add_option(
          "--asapp-iterations", asapp.max_iterations, "ASAPP steps per robot (0: no limit)")
      ->capture_default_str();
  command->add_option("--latency-ms", options->latency_ms, "ASAPP message latency")
      ->capture_default_str();
  command->add_option("--timing", options->timing, "ASAPP step times")
      ->check(CLI::IsMember({"measured", "modelled"}))
      ->capture_default_str();
  command->add_option("--trace",
                      options->trace_path,
                      "dgs/asapp: write each robot's time per step (CSV: robot, step, ms; DGS: "
                      "the median of the --timing-repeats runs)");
  command->add_flag("--no-reference",
                    options->no_reference,
                    "dgs/asapp: skip the central solve that gives the optimum F* and the gap");
}

}  // namespace

void AddSolveCommand(CLI::App* app, int* exit_code) {
  auto options = std::make_shared<SolveOptions>();
  CLI::App* command = app->add_subcommand(
      "solve",
      "Optimize a pose graph\n"
      "  e.g. bdpgo solve intel.g2o --solver central -o intel_opt.g2o\n"
      "       bdpgo solve torus3D.g2o --solver dgs --partition proposed --robots 10 --json");
  command->add_option("path", options->path, "g2o file, or folder with 0.g2o, 1.g2o, ...")
      ->required();
  command->add_option("--solver", options->solver, "Solver")
      ->check(CLI::IsMember({"central", "dgs", "asapp"}))
      ->capture_default_str();
  command->add_option("--cost", options->cost, "Cost to minimize: g2o chi2 or the chordal cost")
      ->check(CLI::IsMember({"chi2", "chordal"}))
      ->capture_default_str();
  command
      ->add_option("--init",
                   options->initialization,
                   "Start from the chordal relaxation or the file's values")
      ->check(CLI::IsMember({"chordal", "file"}))
      ->capture_default_str();
  command
      ->add_option(
          "--max-iterations", options->central.max_iterations, "Levenberg-Marquardt iterations")
      ->capture_default_str();
  command->add_option("--threads", options->central.num_threads, "Threads for Ceres")
      ->capture_default_str();
  command->add_option("-o,--output", options->output, "Write the optimized graph to this g2o file");
  command->add_option("--ground-truth",
                      options->ground_truth,
                      "g2o file with the true poses: also report the trajectory error (ATE)");
  command->add_flag(
      "--strict", options->read.strict, "Reject non-positive-definite information matrices");
  command->add_flag("--verbose", options->central.verbose, "Print the solver's per-iteration log");
  AddDistributedOptions(command, options.get());
  AddCommonOptions(command, &options->common);
  command->callback([options, exit_code] { *exit_code = RunSolve(*options); });
}

}  // namespace bdpgo::cli

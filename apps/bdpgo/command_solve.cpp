#include <memory>
#include <optional>

#include <fmt/format.h>

#include <bdpgo/io/g2o.hpp>
#include <bdpgo/solver/central.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "graph_statistics.hpp"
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

int RunSolve(SolveOptions options) {
  const bool known = solver::FromString(options.cost, &options.central.cost) &&
                     solver::FromString(options.initialization, &options.central.initialization);
  BDPGO_ASSERT(known, "the parser checks the choices");
  if (const Status valid = options.central.Validate(); !valid.ok()) return ReportError(valid);
  Result<AnyPoseGraph> graph = LoadGraph(options.path, options.read);
  if (!graph.ok()) return ReportError(graph.status());
  return std::visit([&](auto& g) { return Solve(options, &g); }, *graph);
}

}  // namespace

void AddSolveCommand(CLI::App* app, int* exit_code) {
  auto options = std::make_shared<SolveOptions>();
  CLI::App* command = app->add_subcommand("solve", "Optimize a pose graph");
  command->add_option("path", options->path, "g2o file, or folder with 0.g2o, 1.g2o, ...")
      ->required();
  command->add_option("--solver", options->solver, "Solver")
      ->check(CLI::IsMember({"central"}))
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
  AddCommonOptions(command, &options->common);
  command->callback([options, exit_code] { *exit_code = RunSolve(*options); });
}

}  // namespace bdpgo::cli

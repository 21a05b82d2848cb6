#include <array>
#include <cmath>

#include <ceres/solver.h>
#include <fmt/format.h>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/core/costs.hpp>
#include <bdpgo/core/enum_names.hpp>
#include <bdpgo/solver/central.hpp>
#include <bdpgo/solver/chordal_initialization.hpp>

#include "solver/fill_reducing_ordering.hpp"
#include "solver/pose_problem.hpp"

namespace bdpgo::solver {
namespace {

constexpr EnumNames<CostType, 2> kCostNames = {{
    {CostType::kChi2, "chi2"},
    {CostType::kChordal, "chordal"},
}};
constexpr EnumNames<InitializationType, 2> kInitializationNames = {{
    {InitializationType::kChordal, "chordal"},
    {InitializationType::kFile, "file"},
}};

TerminationType FromCeres(ceres::TerminationType type) {
  switch (type) {
    case ceres::CONVERGENCE:
    case ceres::USER_SUCCESS:
      return TerminationType::kConverged;
    case ceres::NO_CONVERGENCE:
      return TerminationType::kNoConvergence;
    case ceres::FAILURE:
    case ceres::USER_FAILURE:
      return TerminationType::kFailure;
  }
  return TerminationType::kFailure;
}

ceres::Solver::Options CeresOptions(const CentralOptions& options) {
  ceres::Solver::Options ceres_options;
  ceres_options.minimizer_type = ceres::TRUST_REGION;
  ceres_options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  ceres_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  ceres_options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  ceres_options.max_num_iterations = options.max_iterations;
  ceres_options.function_tolerance = options.function_tolerance;
  ceres_options.gradient_tolerance = options.gradient_tolerance;
  ceres_options.parameter_tolerance = options.parameter_tolerance;
  ceres_options.num_threads = options.num_threads;
  ceres_options.minimizer_progress_to_stdout = options.verbose;
  ceres_options.logging_type = options.verbose ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
  return ceres_options;
}

// Runs LM on `problem` and fills the iteration part of the summary.
template <int D>
void RunLevenbergMarquardt(const CentralOptions& options,
                           const Adjacency& adjacency,
                           detail::PoseProblem<D>* problem,
                           Summary* summary) {
  ceres::Solver::Summary ceres_summary;
  const Stopwatch watch;
  ceres::Solver::Options ceres_options = CeresOptions(options);
  if (const auto order = detail::ChooseEliminationOrder(adjacency)) {
    ceres_options.linear_solver_ordering = problem->EliminationOrdering(*order);
  }
  ceres::Solve(ceres_options, &problem->problem(), &ceres_summary);
  summary->time_s = watch.ElapsedSeconds();
  summary->termination = FromCeres(ceres_summary.termination_type);
  summary->message = ceres_summary.message;
  summary->iterations = ceres_summary.num_successful_steps + ceres_summary.num_unsuccessful_steps;
}

}  // namespace

const char* ToString(CostType type) { return NameOf(kCostNames, type); }
bool FromString(std::string_view name, CostType* type) { return ValueOf(kCostNames, name, type); }
const char* ToString(InitializationType type) { return NameOf(kInitializationNames, type); }
bool FromString(std::string_view name, InitializationType* type) {
  return ValueOf(kInitializationNames, name, type);
}

Status CentralOptions::Validate() const {
  if (max_iterations < 1) {
    return Status::InvalidArgument(fmt::format("max_iterations = {} must be >= 1", max_iterations));
  }
  if (!(function_tolerance > 0.0 && function_tolerance < 1.0)) {
    return Status::InvalidArgument(
        fmt::format("function_tolerance = {:g} must be in (0, 1)", function_tolerance));
  }
  if (!(gradient_tolerance >= 0.0) || !std::isfinite(gradient_tolerance)) {
    return Status::InvalidArgument(
        fmt::format("gradient_tolerance = {:g} must be >= 0", gradient_tolerance));
  }
  if (!(parameter_tolerance >= 0.0) || !std::isfinite(parameter_tolerance)) {
    return Status::InvalidArgument(
        fmt::format("parameter_tolerance = {:g} must be >= 0", parameter_tolerance));
  }
  if (num_threads < 1) {
    return Status::InvalidArgument(fmt::format("num_threads = {} must be >= 1", num_threads));
  }
  return Status::Ok();
}

template <int D>
Result<Summary> SolveCentral(PoseGraph<D>* graph, const CentralOptions& options) {
  BDPGO_ASSERT(graph != nullptr, "SolveCentral needs a graph");
  BDPGO_RETURN_IF_ERROR(options.Validate());
  Summary summary;
  summary.solver = "central";
  summary.cost = ToString(options.cost);
  summary.initialization = ToString(options.initialization);
  std::vector<Pose<D>> start = graph->Poses();
  summary.input = EvaluateCosts<D>(*graph, start);

  if (options.initialization == InitializationType::kChordal) {
    const Stopwatch watch;
    Result<std::vector<Pose<D>>> initialized = ChordalInitialization(*graph);
    if (!initialized.ok()) return initialized.status();
    start = std::move(initialized).value();
    summary.initialization_time_s = watch.ElapsedSeconds();
  }
  summary.initial = EvaluateCosts<D>(*graph, start);

  if (graph->num_edges() == 0) {
    summary.termination = TerminationType::kConverged;
    summary.message = "no edges: nothing to optimize";
    summary.final = summary.initial;
    graph->SetPoses(start);
    return summary;
  }
  const std::vector<bool> anchors = GaugeAnchors(*graph);
  detail::PoseProblem<D> problem(*graph, options.cost, start, anchors);
  RunLevenbergMarquardt(options, BuildAdjacency(*graph), &problem, &summary);
  const std::vector<Pose<D>> solution = problem.Poses();
  if (!summary.IsSolutionUsable()) return summary;  // the graph keeps its input values
  summary.final = EvaluateCosts<D>(*graph, solution);
  graph->SetPoses(solution);
  return summary;
}

template Result<Summary> SolveCentral<2>(PoseGraph<2>*, const CentralOptions&);
template Result<Summary> SolveCentral<3>(PoseGraph<3>*, const CentralOptions&);

}  // namespace bdpgo::solver

#include <algorithm>
#include <numeric>

#include <fmt/format.h>

#include <bdpgo/core/assert.hpp>
#include <bdpgo/core/costs.hpp>
#include <bdpgo/solver/summary.hpp>

namespace bdpgo::solver {

const char* ToString(TerminationType type) {
  switch (type) {
    case TerminationType::kConverged:
      return "converged";
    case TerminationType::kNoConvergence:
      return "no_convergence";
    case TerminationType::kFailure:
      return "failure";
  }
  return "unknown";
}

template <int D>
Costs EvaluateCosts(const PoseGraph<D>& graph, std::span<const Pose<D>> poses) {
  return {Chi2Cost<D>(graph, poses),
          ChordalCost<D>(graph, poses, ChordalWeighting::kSeSync),
          0.5 * ChordalCost<D>(graph, poses, ChordalWeighting::kUnit)};
}

template Costs EvaluateCosts<2>(const PoseGraph<2>&, std::span<const Pose<2>>);
template Costs EvaluateCosts<3>(const PoseGraph<3>&, std::span<const Pose<3>>);

namespace {

// The median of `values` (reordered); the mean of the middle two when their count is even.
double MedianOf(std::vector<double>* values) {
  const std::size_t middle = values->size() / 2;
  std::nth_element(values->begin(), values->begin() + middle, values->end());
  const double upper = (*values)[middle];
  if (values->size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(values->begin(), values->begin() + middle));
}

}  // namespace

namespace {

// Each robot's time in each round as the median of the runs' times there.
StepTimes MedianStepTimes(std::span<const StepTimes> runs) {
  const std::size_t robots = runs.front().size();
  const std::size_t rounds = robots == 0 ? 0 : runs.front().front().size();
  for (const StepTimes& run : runs) {
    BDPGO_ASSERT(run.size() == robots, "every run has the same robots");
    for (const std::vector<double>& robot : run)
      BDPGO_ASSERT(robot.size() == rounds, "every run has the same rounds");
  }
  StepTimes median(robots, std::vector<double>(rounds));
  std::vector<double> times(runs.size());
  for (std::size_t r = 0; r < robots; ++r) {
    for (std::size_t k = 0; k < rounds; ++k) {
      for (std::size_t run = 0; run < runs.size(); ++run) times[run] = runs[run][r][k];
      median[r][k] = MedianOf(&times);
    }
  }
  return median;
}

// Σ over rounds of the slowest robot's time in that round.
double CriticalPath(const StepTimes& step_times) {
  const std::size_t rounds = step_times.empty() ? 0 : step_times.front().size();
  double path = 0.0;
  for (std::size_t k = 0; k < rounds; ++k) {
    double slowest = 0.0;
    for (const std::vector<double>& robot : step_times) slowest = std::max(slowest, robot[k]);
    path += slowest;
  }
  return path;
}

}  // namespace

void TakeMedianStepTimes(std::span<const StepTimes> runs, DistributedStatistics* statistics) {
  BDPGO_ASSERT(!runs.empty(), "the median of at least one run");
  StepTimes median = MedianStepTimes(runs);
  statistics->critical_path_s = CriticalPath(median);
  statistics->robot_time_s.clear();
  for (const std::vector<double>& robot : median)
    statistics->robot_time_s.push_back(std::accumulate(robot.begin(), robot.end(), 0.0));
  statistics->step_time_s = std::move(median);
}

double DistributedStatistics::Utilization() const {
  if (robot_time_s.empty()) return 0.0;
  const double busiest = *std::max_element(robot_time_s.begin(), robot_time_s.end());
  if (busiest <= 0.0) return 0.0;
  const double total = std::accumulate(robot_time_s.begin(), robot_time_s.end(), 0.0);
  return total / (static_cast<double>(robot_time_s.size()) * busiest);
}

double DistributedStatistics::IterationImbalance() const {
  if (robot_iterations.empty()) return 0.0;
  const auto [fewest, most] = std::minmax_element(robot_iterations.begin(), robot_iterations.end());
  return *most == 0 ? 0.0 : static_cast<double>(*fewest) / static_cast<double>(*most);
}

std::string Summary::BriefReport() const {
  return fmt::format(
      "{} ({} cost, {} init): {} after {} iterations in {:.3f} s; chi2 {:.6g} -> {:.6g}, "
      "chordal {:.6g} -> {:.6g}",
      solver,
      cost,
      initialization,
      ToString(termination),
      iterations,
      time_s,
      initial.chi2,
      final.chi2,
      initial.chordal,
      final.chordal);
}

}  // namespace bdpgo::solver

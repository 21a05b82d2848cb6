#include <algorithm>
#include <numeric>

#include <fmt/format.h>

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

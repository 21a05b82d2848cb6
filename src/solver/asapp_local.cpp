#include <algorithm>

#include <bdpgo/solver/asapp_local.hpp>
#include <bdpgo/solver/riemannian.hpp>
#include <bdpgo/solver/robot_problem.hpp>

#include "solver/asapp_robot.hpp"

namespace bdpgo::solver {

template <int D>
double AsappStepSize(const PoseGraph<D>& graph, ChordalWeighting weighting, double scale) {
  // A Gershgorin bound on the largest eigenvalue of the Hessian of f: per pose, Σ over its edges
  // of 4·max(κ, τ)·(1 + ‖t̃‖)², the row sum of its blocks.
  std::vector<double> row(graph.num_vertices(), 0.0);
  for (const Edge<D>& e : graph.edges()) {
    const ChordalWeight w = EdgeWeight(e, weighting);
    const double reach = 1.0 + e.measurement.translation().norm();
    const double block = 4.0 * std::max(w.kappa, w.tau) * reach * reach;
    row[e.from] += block;
    row[e.to] += block;
  }
  const double lipschitz = row.empty() ? 0.0 : *std::max_element(row.begin(), row.end());
  return lipschitz > 0.0 ? scale / lipschitz : 0.0;
}

template <int D>
struct AsappLocal<D>::State {
  RobotProblem problem;
  std::vector<RobotId> owner;
  std::unique_ptr<detail::AsappRobot<D>> robot;
};

template <int D>
Result<AsappLocal<D>> AsappLocal<D>::Create(const PoseGraph<D>& graph,
                                            std::span<const RobotId> owner,
                                            std::size_t num_robots,
                                            RobotId robot,
                                            ChordalWeighting weighting,
                                            std::span<const Pose<D>> initial) {
  BDPGO_ASSERT(initial.size() == graph.num_vertices(), "one starting pose per vertex");
  BDPGO_ASSERT(robot < num_robots, "robot id beyond the swarm");
  Result<std::vector<RobotProblem>> problems = SplitIntoRobots(graph, owner, num_robots);
  if (!problems.ok()) return problems.status();
  auto state = std::make_unique<State>();
  state->problem = std::move((*problems)[robot]);
  state->owner.assign(owner.begin(), owner.end());
  state->robot = std::make_unique<detail::AsappRobot<D>>(
      graph, state->problem, state->owner, weighting, initial);
  return AsappLocal(std::move(state));
}

template <int D>
AsappLocal<D>::AsappLocal(std::unique_ptr<State> state) : state_(std::move(state)) {}
template <int D>
AsappLocal<D>::AsappLocal(AsappLocal&&) noexcept = default;
template <int D>
AsappLocal<D>& AsappLocal<D>::operator=(AsappLocal&&) noexcept = default;
template <int D>
AsappLocal<D>::~AsappLocal() = default;

template <int D>
void AsappLocal<D>::Step(double step_size) {
  state_->robot->Step(step_size);
}

template <int D>
std::vector<std::pair<VertexIndex, AsappVariable<D>>> AsappLocal<D>::BoundaryValues() const {
  std::vector<std::pair<VertexIndex, AsappVariable<D>>> values;
  for (auto& [robot, message] : state_->robot->Outbox()) {
    values.insert(values.end(), message.begin(), message.end());
  }
  std::sort(
      values.begin(), values.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  values.erase(std::unique(values.begin(),
                           values.end(),
                           [](const auto& a, const auto& b) { return a.first == b.first; }),
               values.end());
  return values;
}

template <int D>
void AsappLocal<D>::Receive(VertexIndex v, const AsappVariable<D>& value) {
  const std::vector<VertexIndex>& borrowed = state_->problem.borrowed;
  if (!std::binary_search(borrowed.begin(), borrowed.end(), v)) return;
  state_->robot->Receive({{v, value}});
}

template <int D>
std::vector<std::pair<VertexIndex, Pose<D>>> AsappLocal<D>::OwnPoses() const {
  std::vector<AsappVariable<D>> values(state_->owner.size());
  state_->robot->WriteOwn(values);
  std::vector<std::pair<VertexIndex, Pose<D>>> poses;
  poses.reserve(state_->problem.own.size());
  for (VertexIndex v : state_->problem.own) {
    poses.emplace_back(v, Pose<D>(ProjectToRotation<D>(values[v].y), values[v].p));
  }
  return poses;
}

template double AsappStepSize<2>(const PoseGraph<2>&, ChordalWeighting, double);
template double AsappStepSize<3>(const PoseGraph<3>&, ChordalWeighting, double);
template class AsappLocal<2>;
template class AsappLocal<3>;

}  // namespace bdpgo::solver

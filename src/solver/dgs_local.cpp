#include <algorithm>
#include <cmath>

#include <bdpgo/solver/chordal_initialization.hpp>
#include <bdpgo/solver/dgs_local.hpp>
#include <bdpgo/solver/robot_problem.hpp>

#include "solver/dgs_robot.hpp"

namespace bdpgo::solver {

template <int D>
struct DgsLocal<D>::State {
  const PoseGraph<D>* graph = nullptr;
  RobotId robot = 0;
  std::vector<bool> anchors;
  std::vector<RobotProblem> blocks;      // every robot's blocks, so block ids agree everywhere
  std::vector<RobotId> robot_of_block;   // by block
  detail::BlockIndex index;              // every vertex's block and position in it
  std::vector<detail::DgsRobot<D>> own;  // this robot's blocks, in block order
  std::vector<bool> fresh;               // by block: stepped in this stage (as far as known)
  std::vector<RobotId> neighbours;
  std::vector<VertexIndex> boundary;
  std::vector<VertexIndex> borrowed;
  std::vector<Pose<D>> poses;
  std::vector<Pose<D>> linearization;
  std::vector<RotationCopy<D>> rotations;
  std::vector<Tangent<D>> increments;

  template <typename StepFn, typename PublishFn>
  Result<DgsStep> StepOwn(bool flagged, StepFn step, PublishFn publish) {
    DgsStep report;
    double squared = 0.0;
    const std::vector<bool> everything(blocks.size(), true);
    for (auto& block : own) {
      if (!block.HasUnknowns()) continue;
      const std::vector<bool>& flags = flagged ? fresh : everything;
      // A block that has stepped in this stage stays tied down: its flags only grow.
      if (flagged && !fresh[block.block()] && !block.CanStep(flags)) {
        ++report.waiting;
        continue;
      }
      Result<double> change = step(block, flags);
      if (!change.ok()) return change.status();
      squared += *change * *change;
      publish(block);
      fresh[block.block()] = true;
    }
    report.change = std::sqrt(squared);
    return report;
  }

  void BeginStage() {
    fresh.assign(blocks.size(), false);
    // Blocks with nothing to solve (anchors only) are as good as stepped.
    for (const auto& block : own) {
      if (!block.HasUnknowns()) fresh[block.block()] = true;
    }
  }
};

template <int D>
Result<DgsLocal<D>> DgsLocal<D>::Create(const PoseGraph<D>& graph,
                                        std::span<const RobotId> owner,
                                        std::size_t num_robots,
                                        RobotId robot,
                                        ChordalWeighting weighting) {
  Result<std::vector<RobotProblem>> problems = SplitIntoRobots(graph, owner, num_robots);
  if (!problems.ok()) return problems.status();
  BDPGO_ASSERT(robot < num_robots, "robot id beyond the swarm");
  auto state = std::make_unique<State>();
  state->graph = &graph;
  state->robot = robot;
  state->anchors = GaugeAnchors(graph);
  for (const RobotProblem& p : *problems) {
    for (RobotProblem& block : SplitIntoComponents(graph, p, owner)) {
      state->robot_of_block.push_back(p.robot);
      state->blocks.push_back(std::move(block));
    }
  }
  state->index = detail::IndexBlocks(graph.num_vertices(), state->blocks);
  for (std::uint32_t b = 0; b < state->blocks.size(); ++b) {
    if (state->robot_of_block[b] != robot) continue;
    state->own.emplace_back(graph, state->blocks[b], b, state->index, state->anchors, weighting);
  }
  state->fresh.assign(state->blocks.size(), false);
  const RobotProblem& mine = (*problems)[robot];
  state->neighbours = mine.neighbours;
  state->borrowed = mine.borrowed;
  for (const RobotProblem& p : *problems) {
    if (p.robot == robot) continue;
    for (VertexIndex v : p.borrowed) {
      if (owner[v] == robot) state->boundary.push_back(v);
    }
  }
  std::sort(state->boundary.begin(), state->boundary.end());
  state->boundary.erase(std::unique(state->boundary.begin(), state->boundary.end()),
                        state->boundary.end());
  state->poses = graph.Poses();
  state->rotations.resize(graph.num_vertices());
  state->increments.assign(graph.num_vertices(), Tangent<D>::Zero());
  return DgsLocal(std::move(state));
}

template <int D>
DgsLocal<D>::DgsLocal(std::unique_ptr<State> state) : state_(std::move(state)) {}
template <int D>
DgsLocal<D>::DgsLocal(DgsLocal&&) noexcept = default;
template <int D>
DgsLocal<D>& DgsLocal<D>::operator=(DgsLocal&&) noexcept = default;
template <int D>
DgsLocal<D>::~DgsLocal() = default;

template <int D>
RobotId DgsLocal<D>::robot() const {
  return state_->robot;
}
template <int D>
const std::vector<RobotId>& DgsLocal<D>::neighbours() const {
  return state_->neighbours;
}
template <int D>
const std::vector<VertexIndex>& DgsLocal<D>::boundary() const {
  return state_->boundary;
}
template <int D>
const std::vector<VertexIndex>& DgsLocal<D>::borrowed() const {
  return state_->borrowed;
}

template <int D>
void DgsLocal<D>::BeginRotationStage() {
  State& s = *state_;
  for (VertexIndex v = 0; v < s.poses.size(); ++v)
    s.rotations[v] = s.poses[v].rotation().transpose();
  for (auto& block : s.own) block.BeginRotationStage(s.poses);
  s.BeginStage();
}

template <int D>
Result<DgsStep> DgsLocal<D>::RotationStep(bool flagged, double relaxation) {
  State& s = *state_;
  return s.StepOwn(
      flagged,
      [&](detail::DgsRobot<D>& block, const std::vector<bool>& flags) {
        return block.RotationStep(flags, s.rotations, relaxation);
      },
      [&](const detail::DgsRobot<D>& block) { block.PublishRotations(s.rotations); });
}

template <int D>
const RotationCopy<D>& DgsLocal<D>::rotation(VertexIndex v) const {
  return state_->rotations.at(v);
}
template <int D>
void DgsLocal<D>::SetBorrowedRotation(VertexIndex v, const RotationCopy<D>& value) {
  state_->rotations.at(v) = value;
  state_->fresh[state_->index.block_of[v]] = true;
}

template <int D>
std::vector<VertexIndex> DgsLocal<D>::FreshBoundary() const {
  std::vector<VertexIndex> fresh;
  for (VertexIndex v : state_->boundary) {
    if (state_->fresh[state_->index.block_of[v]]) fresh.push_back(v);
  }
  return fresh;
}

template <int D>
void DgsLocal<D>::ProjectRotations() {
  for (const auto& block : state_->own) block.ProjectRotations(state_->poses);
}

template <int D>
const Pose<D>& DgsLocal<D>::pose(VertexIndex v) const {
  return state_->poses.at(v);
}
template <int D>
void DgsLocal<D>::SetBorrowedPose(VertexIndex v, const Pose<D>& value) {
  state_->poses.at(v) = value;
}

template <int D>
void DgsLocal<D>::BeginPoseStage() {
  State& s = *state_;
  s.linearization = s.poses;
  for (auto& block : s.own) block.BeginPoseStage(s.linearization);
  s.BeginStage();
}

template <int D>
Result<DgsStep> DgsLocal<D>::PoseStep(bool flagged, double relaxation) {
  State& s = *state_;
  return s.StepOwn(
      flagged,
      [&](detail::DgsRobot<D>& block, const std::vector<bool>& flags) {
        return block.PoseStep(flags, s.increments, relaxation);
      },
      [&](const detail::DgsRobot<D>& block) { block.PublishIncrements(s.increments); });
}

template <int D>
const Tangent<D>& DgsLocal<D>::increment(VertexIndex v) const {
  return state_->increments.at(v);
}
template <int D>
void DgsLocal<D>::SetBorrowedIncrement(VertexIndex v, const Tangent<D>& value) {
  state_->increments.at(v) = value;
  state_->fresh[state_->index.block_of[v]] = true;
}

template <int D>
void DgsLocal<D>::Retract() {
  for (const auto& block : state_->own) block.Retract(state_->linearization, state_->poses);
}

template class DgsLocal<2>;
template class DgsLocal<3>;

}  // namespace bdpgo::solver

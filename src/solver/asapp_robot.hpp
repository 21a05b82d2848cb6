// Private to solver: one robot of ASAPP (asapp.hpp): its poses, its copies of the neighbours'
// boundary poses, and the local Riemannian gradient step.
#pragma once

#include <span>
#include <utility>
#include <vector>

#include <bdpgo/core/costs.hpp>
#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/solver/asapp_local.hpp>
#include <bdpgo/solver/robot_problem.hpp>

namespace bdpgo::solver::detail {

template <int D>
using Variable = AsappVariable<D>;

template <int D>
using PoseMessage = std::vector<std::pair<VertexIndex, Variable<D>>>;

template <int D>
class AsappRobot {
 public:
  // Starts from `initial` (own and borrowed poses alike). `problem` must outlive the robot.
  AsappRobot(const PoseGraph<D>& graph,
             const RobotProblem& problem,
             std::span<const RobotId> owner,
             ChordalWeighting weighting,
             std::span<const Pose<D>> initial);

  [[nodiscard]] RobotId robot() const { return problem_.robot; }
  // One gradient step of size γ on every own pose, from the current copies. Returns the edge
  // terms it evaluated (the work of the step).
  std::size_t Step(double step_size);
  // What to send after a step: for each neighbour robot, the own poses it borrows.
  [[nodiscard]] std::vector<std::pair<RobotId, PoseMessage<D>>> Outbox() const;
  // Overwrites the copies of the poses in `message` (they are poses this robot borrows).
  void Receive(const PoseMessage<D>& message);
  // The own poses' current values, written at their vertices.
  void WriteOwn(std::span<Variable<D>> values) const;

 private:
  // One edge seen from an own pose: its measurement and weights, copied so that a step reads the
  // robot's own contiguous memory only (the graph's edges are large and scattered over it), and
  // where the other end's value lives.
  struct Term {
    RotationMatrix<D> rotation;  // of the measurement
    Vector<D> translation;       // of the measurement
    ChordalWeight weight;
    bool own_is_from = true;
    int other_own = -1;       // own position, or
    int other_borrowed = -1;  // position in the copies
  };

  [[nodiscard]] const Variable<D>& ValueOf(const Term& term) const;
  [[nodiscard]] int BorrowedPosition(VertexIndex v) const;

  const RobotProblem& problem_;
  // The terms of own pose k are terms_[term_offsets_[k] .. term_offsets_[k + 1]).
  std::vector<Term> terms_;
  std::vector<std::size_t> term_offsets_;
  std::vector<Variable<D>> own_;
  std::vector<Variable<D>> borrowed_;  // copies, by position in problem_.borrowed
  std::vector<Variable<D>> gradient_;  // a step's scratch, by own position
  // Recipients: for each neighbour robot, the own positions it borrows.
  std::vector<std::pair<RobotId, std::vector<int>>> recipients_;
};

}  // namespace bdpgo::solver::detail

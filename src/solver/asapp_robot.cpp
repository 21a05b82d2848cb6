#include "solver/asapp_robot.hpp"

#include <algorithm>
#include <map>

#include <bdpgo/solver/riemannian.hpp>

namespace bdpgo::solver::detail {
namespace {

int PositionIn(const std::vector<VertexIndex>& sorted, VertexIndex v) {
  const auto it = std::lower_bound(sorted.begin(), sorted.end(), v);
  return it != sorted.end() && *it == v ? static_cast<int>(it - sorted.begin()) : -1;
}

template <int D>
Variable<D> FromPose(const Pose<D>& pose) {
  return {pose.rotation(), pose.translation()};
}

}  // namespace

template <int D>
AsappRobot<D>::AsappRobot(const PoseGraph<D>& graph,
                          const RobotProblem& problem,
                          std::span<const RobotId> owner,
                          ChordalWeighting weighting,
                          std::span<const Pose<D>> initial)
    : problem_(problem) {
  for (VertexIndex v : problem.own) own_.push_back(FromPose(initial[v]));
  for (VertexIndex v : problem.borrowed) borrowed_.push_back(FromPose(initial[v]));
  gradient_.resize(own_.size());
  std::vector<std::vector<Term>> terms_of(problem.own.size());
  const auto add_terms = [&](EdgeIndex e) {
    const Edge<D>& edge = graph.edge(e);
    const Term term{
        edge.measurement.rotation(), edge.measurement.translation(), EdgeWeight(edge, weighting)};
    const int from = PositionIn(problem.own, edge.from);
    const int to = PositionIn(problem.own, edge.to);
    if (from >= 0) {
      Term& t = terms_of[static_cast<std::size_t>(from)].emplace_back(term);
      t.own_is_from = true;
      t.other_own = to;
      t.other_borrowed = to >= 0 ? -1 : BorrowedPosition(edge.to);
    }
    if (to >= 0) {
      Term& t = terms_of[static_cast<std::size_t>(to)].emplace_back(term);
      t.own_is_from = false;
      t.other_own = from;
      t.other_borrowed = from >= 0 ? -1 : BorrowedPosition(edge.from);
    }
  };
  for (EdgeIndex e : problem.internal) add_terms(e);
  std::map<RobotId, std::vector<int>> recipients;
  for (EdgeIndex e : problem.separators) {
    add_terms(e);
    const Edge<D>& edge = graph.edge(e);
    const bool own_from = owner[edge.from] == problem.robot;
    const VertexIndex mine = own_from ? edge.from : edge.to;
    const VertexIndex theirs = own_from ? edge.to : edge.from;
    recipients[owner[theirs]].push_back(PositionIn(problem.own, mine));
  }
  term_offsets_.push_back(0);
  for (const std::vector<Term>& list : terms_of) {
    terms_.insert(terms_.end(), list.begin(), list.end());
    term_offsets_.push_back(terms_.size());
  }
  for (auto& [robot, positions] : recipients) {
    std::sort(positions.begin(), positions.end());
    positions.erase(std::unique(positions.begin(), positions.end()), positions.end());
    recipients_.emplace_back(robot, std::move(positions));
  }
}

template <int D>
int AsappRobot<D>::BorrowedPosition(VertexIndex v) const {
  return PositionIn(problem_.borrowed, v);
}

template <int D>
const Variable<D>& AsappRobot<D>::ValueOf(const Term& term) const {
  return term.other_own >= 0 ? own_[static_cast<std::size_t>(term.other_own)]
                             : borrowed_[static_cast<std::size_t>(term.other_borrowed)];
}

template <int D>
std::size_t AsappRobot<D>::Step(double step_size) {
  // The Euclidean gradient of f at the current values, for every own pose first: the step is
  // simultaneous over the robot's block.
  std::size_t evaluated = 0;
  for (std::size_t k = 0; k < own_.size(); ++k) {
    RotationMatrix<D> gy = RotationMatrix<D>::Zero();
    Vector<D> gp = Vector<D>::Zero();
    const Variable<D>& mine = own_[k];
    for (std::size_t t = term_offsets_[k]; t < term_offsets_[k + 1]; ++t) {
      const Term& term = terms_[t];
      const ChordalWeight& w = term.weight;
      const RotationMatrix<D>& rm = term.rotation;
      const Vector<D>& tm = term.translation;
      const Variable<D>& other = ValueOf(term);
      if (term.own_is_from) {  // this pose is i
        const RotationMatrix<D> er = other.y - mine.y * rm;
        const Vector<D> et = other.p - mine.p - mine.y * tm;
        gy -= 2.0 * (w.kappa * er * rm.transpose() + w.tau * et * tm.transpose());
        gp -= 2.0 * w.tau * et;
      } else {  // this pose is j
        const RotationMatrix<D> er = mine.y - other.y * rm;
        const Vector<D> et = mine.p - other.p - other.y * tm;
        gy += 2.0 * w.kappa * er;
        gp += 2.0 * w.tau * et;
      }
      ++evaluated;
    }
    gradient_[k] = {gy, gp};
  }
  for (std::size_t k = 0; k < own_.size(); ++k) {
    const RotationMatrix<D> riemannian = ProjectToTangent<D>(own_[k].y, gradient_[k].y);
    own_[k].y = QfRetraction<D>(own_[k].y, -step_size * riemannian);
    own_[k].p -= step_size * gradient_[k].p;
  }
  return evaluated;
}

template <int D>
std::vector<std::pair<RobotId, PoseMessage<D>>> AsappRobot<D>::Outbox() const {
  std::vector<std::pair<RobotId, PoseMessage<D>>> outbox;
  outbox.reserve(recipients_.size());
  for (const auto& [robot, positions] : recipients_) {
    PoseMessage<D> message;
    message.reserve(positions.size());
    for (int k : positions) {
      message.emplace_back(problem_.own[static_cast<std::size_t>(k)],
                           own_[static_cast<std::size_t>(k)]);
    }
    outbox.emplace_back(robot, std::move(message));
  }
  return outbox;
}

template <int D>
void AsappRobot<D>::Receive(const PoseMessage<D>& message) {
  for (const auto& [vertex, value] : message) {
    const int k = BorrowedPosition(vertex);
    BDPGO_ASSERT(k >= 0, "robots receive only the poses they borrow");
    borrowed_[static_cast<std::size_t>(k)] = value;
  }
}

template <int D>
void AsappRobot<D>::WriteOwn(std::span<Variable<D>> values) const {
  for (std::size_t k = 0; k < own_.size(); ++k) values[problem_.own[k]] = own_[k];
}

template class AsappRobot<2>;
template class AsappRobot<3>;

}  // namespace bdpgo::solver::detail

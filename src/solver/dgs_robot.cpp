#include "solver/dgs_robot.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "solver/disjoint_sets.hpp"
#include "solver/fill_reducing_ordering.hpp"

namespace bdpgo::solver::detail {

BlockIndex IndexBlocks(std::size_t num_vertices, std::span<const RobotProblem> blocks) {
  BlockIndex index;
  index.block_of.resize(num_vertices);
  index.position.resize(num_vertices);
  for (std::uint32_t b = 0; b < blocks.size(); ++b) {
    for (std::uint32_t k = 0; k < blocks[b].own.size(); ++k) {
      index.block_of[blocks[b].own[k]] = b;
      index.position[blocks[b].own[k]] = k;
    }
  }
  return index;
}

template <int D>
DgsRobot<D>::DgsRobot(const PoseGraph<D>& graph,
                      const RobotProblem& problem,
                      std::uint32_t block,
                      const BlockIndex& index,
                      const std::vector<bool>& anchors,
                      ChordalWeighting weighting)
    : graph_(graph),
      problem_(problem),
      block_(block),
      index_(index),
      anchors_(anchors),
      weighting_(weighting) {
  FindInternalComponents();
  NumberUnknownsInEliminationOrder();
}

template <int D>
void DgsRobot<D>::FindInternalComponents() {
  const std::size_t m = problem_.own.size();
  DisjointSets sets(m);
  for (EdgeIndex e : problem_.internal) {
    internal_ends_.emplace_back(Position(graph_.edge(e).from), Position(graph_.edge(e).to));
    sets.Join(internal_ends_.back().first, internal_ends_.back().second);
  }
  component_of_.resize(m);
  component_anchored_.assign(m, false);
  for (std::size_t k = 0; k < m; ++k) {
    component_of_[k] = sets.Find(k);
    if (anchors_[problem_.own[k]]) component_anchored_[component_of_[k]] = true;
  }
}

template <int D>
void DgsRobot<D>::NumberUnknownsInEliminationOrder() {
  // The free own poses, and the graph the internal edges make between them.
  const std::size_t m = problem_.own.size();
  std::vector<int> local(m, -1);
  std::vector<std::size_t> position_of_local;
  for (std::size_t k = 0; k < m; ++k) {
    if (anchors_[problem_.own[k]]) continue;
    local[k] = static_cast<int>(position_of_local.size());
    position_of_local.push_back(k);
  }
  std::vector<std::pair<VertexIndex, VertexIndex>> coupled;
  for (const auto& [from, to] : internal_ends_) {
    const int a = local[from];
    const int b = local[to];
    if (a < 0 || b < 0 || a == b) continue;
    coupled.emplace_back(static_cast<VertexIndex>(a), static_cast<VertexIndex>(b));
  }
  const Adjacency adjacency = AdjacencyFromEdges(position_of_local.size(), coupled);
  // A fill-reducing order of the pose blocks (6–9 times smaller than the scalar matrix, so cheap
  // to compute); the unknowns are numbered in it and factored without reordering.
  const ScoredOrder scored = ScoreEliminationOrders(adjacency);
  block_factor_flops_ = scored.flops;
  const EliminationOrder& order = scored.order;
  slot_.assign(m, -1);
  for (std::size_t k = 0; k < order.size(); ++k)
    slot_[position_of_local[order[k]]] = static_cast<int>(k);
  num_unknowns_ = static_cast<int>(order.size());
  std::vector<std::pair<int, int>> coupled_slots;  // the internal edges between unknowns
  for (const auto& [from, to] : internal_ends_) {
    const int a = slot_[from];
    const int b = slot_[to];
    if (a >= 0 && b >= 0 && a != b) coupled_slots.emplace_back(a, b);
  }
  pattern_ = std::make_shared<const BlockPattern>(num_unknowns_, coupled_slots);
}

template <int D>
void DgsRobot<D>::ResetMatrices(int block) {
  internal_matrix_.emplace(block, pattern_);
  local_matrix_.emplace(block, pattern_);
  factorization_.reset();
}

template <int D>
void DgsRobot<D>::FillActiveMask(const std::vector<bool>& updated,
                                 std::vector<bool>* active) const {
  active->resize(couplings_.size());
  for (std::size_t s = 0; s < couplings_.size(); ++s)
    (*active)[s] = updated[couplings_[s].neighbour];
}

template <int D>
std::size_t DgsRobot<D>::ActiveBorrowed(const std::vector<bool>& updated) const {
  std::size_t count = 0;
  for (VertexIndex v : problem_.borrowed) count += updated[index_.block_of[v]] ? 1 : 0;
  return count;
}

template <int D>
Status DgsRobot<D>::CheckAnchored(const std::vector<bool>& active) const {
  const std::size_t m = problem_.own.size();
  std::vector<bool> tied = component_anchored_;
  for (std::size_t s = 0; s < couplings_.size(); ++s) {
    if (active[s] && couplings_[s].slot >= 0) tied[component_of_[couplings_[s].position]] = true;
  }
  std::size_t loose = 0;
  VertexIndex example = kInvalidVertex;
  for (std::size_t k = 0; k < m; ++k) {
    if (tied[component_of_[k]]) continue;
    ++loose;
    if (example == kInvalidVertex) example = problem_.own[k];
  }
  if (loose == 0) return Status::Ok();
  return Status::FailedPrecondition(fmt::format(
      "robot {}: {} of its poses (e.g. {}) are tied to no anchor and no active separator, so its "
      "local system is singular; its part is not internally connected (run the connectivity fix) "
      "or the neighbours it hangs on have not updated yet",
      problem_.robot,
      loose,
      graph_.vertex(example).id.ToString()));
}

template <int D>
Status DgsRobot<D>::Factor(const std::vector<bool>& active) {
  if (factorization_ && active == factored_mask_) return Status::Ok();
  BDPGO_RETURN_IF_ERROR(CheckAnchored(active));
  local_matrix_->CopyValuesFrom(*internal_matrix_);
  for (std::size_t s = 0; s < couplings_.size(); ++s) {
    const Coupling& c = couplings_[s];
    if (active[s] && c.slot >= 0) local_matrix_->Add(c.slot, c.slot, c.diagonal);
  }
  // Every active set has the same pattern: the ordering and symbolic analysis are done once per
  // stage.
  if (!factorization_) {
    const double block = local_matrix_->block();
    factorization_ = std::make_unique<LocalCholesky>(
        CholeskyMethodFor(block_factor_flops_ * block * block * block));
    factorization_->Analyze(*local_matrix_);
  }
  if (!factorization_->Factorize(*local_matrix_)) {
    factorization_.reset();
    return Status::FailedPrecondition(
        fmt::format("robot {}: the local system could not be factored", problem_.robot));
  }
  factored_mask_ = active;
  ++factorizations_;
  return Status::Ok();
}

template <int D>
template <int Rows, typename Contribution>
Result<double> DgsRobot<D>::Step(const std::vector<bool>& updated,
                                 double relaxation,
                                 Contribution contribution) {
  if (num_unknowns_ == 0) return 0.0;
  FillActiveMask(updated, &active_);
  BDPGO_RETURN_IF_ERROR(Factor(active_));
  rhs_ = internal_rhs_;  // same size every sweep of a stage: no allocation
  for (std::size_t s = 0; s < couplings_.size(); ++s) {
    const Coupling& c = couplings_[s];
    if (active_[s] && c.slot >= 0) rhs_.middleRows<Rows>(Rows * c.slot) += contribution(c);
  }
  return SolveAndRelax(rhs_, relaxation);
}

template <int D>
double DgsRobot<D>::SolveAndRelax(const Eigen::MatrixXd& rhs, double relaxation) {
  // x ← (1 − γ)·x + γ·x_new moves x by γ·(x_new − x).
  factorization_->Solve(rhs, &step_);
  step_ -= x_;
  x_.noalias() += relaxation * step_;
  return relaxation * step_.norm();
}

template <int D>
template <int Rows, typename Block>
void DgsRobot<D>::Publish(std::span<Block> shared) const {
  for (std::size_t k = 0; k < problem_.own.size(); ++k) {
    if (slot_[k] >= 0) shared[problem_.own[k]] = x_.middleRows<Rows>(Rows * slot_[k]);
  }
}

template <int D>
template <int Rows, typename Block>
void DgsRobot<D>::Read(std::span<const Block> shared) {
  for (std::size_t k = 0; k < problem_.own.size(); ++k) {
    if (slot_[k] >= 0) x_.middleRows<Rows>(Rows * slot_[k]) = shared[problem_.own[k]];
  }
}

// --- Stage 1 -------------------------------------------------------------------------------------

template <int D>
void DgsRobot<D>::BeginRotationStage(std::span<const Pose<D>> poses) {
  const RotationBlock<D> identity = RotationBlock<D>::Identity();
  ResetMatrices(D);
  internal_rhs_ = Eigen::MatrixXd::Zero(D * num_unknowns_, D);
  for (std::size_t k = 0; k < problem_.internal.size(); ++k) {
    const Edge<D>& edge = graph_.edge(problem_.internal[k]);
    const double kappa = EdgeWeight(edge, weighting_).kappa;
    const RotationBlock<D>& rm = edge.measurement.rotation();
    const int si = slot_[internal_ends_[k].first];
    const int sj = slot_[internal_ends_[k].second];
    // Residual X_j − R̃ᵀ X_i.
    if (si >= 0) internal_matrix_->Add(si, si, kappa * identity);
    if (sj >= 0) internal_matrix_->Add(sj, sj, kappa * identity);
    if (si >= 0 && sj >= 0) {
      if (si != sj) internal_matrix_->Add(si, sj, -kappa * rm);
    } else if (si >= 0) {
      internal_rhs_.middleRows<D>(D * si) += kappa * rm * poses[edge.to].rotation().transpose();
    } else if (sj >= 0) {
      internal_rhs_.middleRows<D>(D * sj) +=
          kappa * rm.transpose() * poses[edge.from].rotation().transpose();
    }
  }
  couplings_.clear();
  couplings_.reserve(problem_.separators.size());
  for (EdgeIndex e : problem_.separators) {
    const Edge<D>& edge = graph_.edge(e);
    const double kappa = EdgeWeight(edge, weighting_).kappa;
    const bool own_from = index_.block_of[edge.from] == block_;
    Coupling c;
    c.edge = e;
    c.own = own_from ? edge.from : edge.to;
    c.borrowed = own_from ? edge.to : edge.from;
    c.position = Position(c.own);
    c.slot = slot_[c.position];
    c.neighbour = index_.block_of[c.borrowed];
    c.diagonal = kappa * identity;
    const RotationBlock<D>& rm = edge.measurement.rotation();
    c.coupling = own_from ? RotationBlock<D>(kappa * rm) : RotationBlock<D>(kappa * rm.transpose());
    couplings_.push_back(std::move(c));
  }
  x_.resize(D * num_unknowns_, D);
  for (std::size_t k = 0; k < problem_.own.size(); ++k) {
    if (slot_[k] >= 0)
      x_.middleRows<D>(D * slot_[k]) = poses[problem_.own[k]].rotation().transpose();
  }
  factorization_.reset();
}

template <int D>
Result<double> DgsRobot<D>::RotationStep(const std::vector<bool>& updated,
                                         std::span<const RotationBlock<D>> shared,
                                         double relaxation) {
  return Step<D>(updated, relaxation, [&](const Coupling& c) -> RotationBlock<D> {
    return c.coupling * shared[c.borrowed];
  });
}

template <int D>
void DgsRobot<D>::PublishRotations(std::span<RotationBlock<D>> shared) const {
  Publish<D>(shared);
}

template <int D>
void DgsRobot<D>::ReadRotations(std::span<const RotationBlock<D>> shared) {
  Read<D>(shared);
}

template <int D>
void DgsRobot<D>::ProjectRotations(std::span<Pose<D>> poses) const {
  for (std::size_t k = 0; k < problem_.own.size(); ++k) {
    if (slot_[k] < 0) continue;
    const VertexIndex v = problem_.own[k];
    const RotationBlock<D> relaxed = x_.middleRows<D>(D * slot_[k]).transpose();
    poses[v] = Pose<D>(ProjectToRotation<D>(relaxed), poses[v].translation());
  }
}

// --- The translation stage ----------------------------------------------------------------------
// Every weight τ is a scalar, so the stage's matrix is a scalar τ-weighted Laplacian times I_D:
// one unknown per pose, and the D coordinates are D right-hand sides (x_ row v is t_vᵀ). That
// factor has D³ times fewer flops than one on D×D blocks.
template <int D>
void DgsRobot<D>::BeginTranslationStage(std::span<const Pose<D>> poses) {
  using Weight = Eigen::Matrix<double, 1, 1>;
  ResetMatrices(1);
  internal_rhs_ = Eigen::MatrixXd::Zero(num_unknowns_, D);
  for (std::size_t k = 0; k < problem_.internal.size(); ++k) {
    const Edge<D>& edge = graph_.edge(problem_.internal[k]);
    const double tau = EdgeWeight(edge, weighting_).tau;
    const Eigen::Matrix<double, 1, D> a =
        (poses[edge.from].rotation() * edge.measurement.translation()).transpose();
    const int si = slot_[internal_ends_[k].first];
    const int sj = slot_[internal_ends_[k].second];
    if (si >= 0) internal_matrix_->Add(si, si, Weight(tau));
    if (sj >= 0) internal_matrix_->Add(sj, sj, Weight(tau));
    if (si >= 0 && sj >= 0) {
      if (si != sj) internal_matrix_->Add(si, sj, Weight(-tau));
      internal_rhs_.row(si) -= tau * a;
      internal_rhs_.row(sj) += tau * a;
    } else if (si >= 0) {
      internal_rhs_.row(si) += tau * (poses[edge.to].translation().transpose() - a);
    } else if (sj >= 0) {
      internal_rhs_.row(sj) += tau * (poses[edge.from].translation().transpose() + a);
    }
  }
  for (Coupling& c : couplings_) {
    const Edge<D>& edge = graph_.edge(c.edge);
    const double tau = EdgeWeight(edge, weighting_).tau;
    const Vector<D> a = poses[edge.from].rotation() * edge.measurement.translation();
    c.diagonal.setConstant(1, 1, tau);
    c.coupling.setConstant(1, 1, tau);
    c.constant = edge.from == c.own ? Vector<D>(-tau * a) : Vector<D>(tau * a);
  }
  x_.resize(num_unknowns_, D);
  for (std::size_t k = 0; k < problem_.own.size(); ++k) {
    if (slot_[k] >= 0) x_.row(slot_[k]) = poses[problem_.own[k]].translation().transpose();
  }
  factorization_.reset();
}

template <int D>
Result<double> DgsRobot<D>::TranslationStep(const std::vector<bool>& updated,
                                            std::span<const Vector<D>> shared,
                                            double relaxation) {
  return Step<1>(updated, relaxation, [&](const Coupling& c) -> Eigen::Matrix<double, 1, D> {
    return (c.constant + c.coupling(0, 0) * shared[c.borrowed]).transpose();
  });
}

template <int D>
void DgsRobot<D>::PublishTranslations(std::span<Vector<D>> shared) const {
  for (std::size_t k = 0; k < problem_.own.size(); ++k) {
    if (slot_[k] >= 0) shared[problem_.own[k]] = x_.row(slot_[k]).transpose();
  }
}

template <int D>
void DgsRobot<D>::ReadTranslations(std::span<const Vector<D>> shared) {
  for (std::size_t k = 0; k < problem_.own.size(); ++k) {
    if (slot_[k] >= 0) x_.row(slot_[k]) = shared[problem_.own[k]].transpose();
  }
}

template <int D>
void DgsRobot<D>::WriteTranslations(std::span<Pose<D>> poses) const {
  for (std::size_t k = 0; k < problem_.own.size(); ++k) {
    if (slot_[k] < 0) continue;
    const VertexIndex v = problem_.own[k];
    poses[v] = Pose<D>(poses[v].rotation(), x_.row(slot_[k]).transpose());
  }
}

// --- Stage 2 -------------------------------------------------------------------------------------

template <int D>
ChordalNormalTerms<D> DgsRobot<D>::Linearize(const Edge<D>& edge,
                                             std::span<const Pose<D>> linearization) const {
  return ChordalNormalEquations<D>(linearization[edge.from],
                                   linearization[edge.to],
                                   edge.measurement,
                                   EdgeWeight(edge, weighting_));
}

template <int D>
void DgsRobot<D>::BeginPoseStage(std::span<const Pose<D>> linearization) {
  constexpr int kT = kTangentDim<D>;
  ResetMatrices(kT);
  internal_rhs_ = Eigen::MatrixXd::Zero(kT * num_unknowns_, 1);
  for (std::size_t k = 0; k < problem_.internal.size(); ++k) {
    const ChordalNormalTerms<D> terms = Linearize(graph_.edge(problem_.internal[k]), linearization);
    const int si = slot_[internal_ends_[k].first];
    const int sj = slot_[internal_ends_[k].second];
    if (si >= 0) {
      internal_matrix_->Add(si, si, terms.hessian_ii);
      internal_rhs_.middleRows<kT>(kT * si) -= terms.gradient_i;
    }
    if (sj >= 0) {
      internal_matrix_->Add(sj, sj, terms.hessian_jj);
      internal_rhs_.middleRows<kT>(kT * sj) -= terms.gradient_j;
    }
    if (si >= 0 && sj >= 0 && si != sj) internal_matrix_->Add(si, sj, terms.hessian_ij);
  }
  for (Coupling& c : couplings_) {
    const Edge<D>& edge = graph_.edge(c.edge);
    const ChordalNormalTerms<D> terms = Linearize(edge, linearization);
    if (edge.from == c.own) {
      c.diagonal = terms.hessian_ii;
      c.coupling = terms.hessian_ij;
      c.constant = terms.gradient_i;
    } else {
      c.diagonal = terms.hessian_jj;
      c.coupling = terms.hessian_ij.transpose();
      c.constant = terms.gradient_j;
    }
  }
  x_ = Eigen::MatrixXd::Zero(kT * num_unknowns_, 1);
  factorization_.reset();
}

template <int D>
Result<double> DgsRobot<D>::PoseStep(const std::vector<bool>& updated,
                                     std::span<const Tangent<D>> shared,
                                     double relaxation) {
  return Step<kTangentDim<D>>(updated, relaxation, [&](const Coupling& c) -> Tangent<D> {
    return -(c.constant + c.coupling * shared[c.borrowed]);
  });
}

template <int D>
void DgsRobot<D>::PublishIncrements(std::span<Tangent<D>> shared) const {
  Publish<kTangentDim<D>>(shared);
}

template <int D>
void DgsRobot<D>::ReadIncrements(std::span<const Tangent<D>> shared) {
  Read<kTangentDim<D>>(shared);
}

template <int D>
void DgsRobot<D>::Retract(std::span<const Pose<D>> linearization, std::span<Pose<D>> poses) const {
  constexpr int kT = kTangentDim<D>;
  for (std::size_t k = 0; k < problem_.own.size(); ++k) {
    const VertexIndex v = problem_.own[k];
    if (slot_[k] < 0) {
      poses[v] = linearization[v];
      continue;
    }
    const Tangent<D> delta = x_.middleRows<kT>(kT * slot_[k]);
    poses[v] = ApplyChordalIncrement<D>(linearization[v], delta);
  }
}

template class DgsRobot<2>;
template class DgsRobot<3>;

}  // namespace bdpgo::solver::detail

#include "solver/coarse_rotation.hpp"

#include <bdpgo/core/assert.hpp>

namespace bdpgo::solver::detail {
namespace {

// Adds `entry` to the row's entry for `block`.
template <int D>
void AddToRow(std::uint32_t block, const CoarseBlock<D>& entry, CoarseRow<D>* row) {
  for (auto& [b, value] : *row) {
    if (b == block) {
      value += entry;
      return;
    }
  }
  row->emplace_back(block, entry);
}

}  // namespace

template <int D>
CoarseRotationTerms<D>::CoarseRotationTerms(const PoseGraph<D>& graph,
                                            const RobotProblem& problem,
                                            std::uint32_t block,
                                            std::span<const std::uint32_t> block_of,
                                            const std::vector<bool>& anchors,
                                            ChordalWeighting weighting)
    : graph_(graph),
      problem_(problem),
      block_(block),
      block_of_(block_of),
      anchors_(anchors),
      weighting_(weighting) {}

template <int D>
CoarseRow<D> CoarseRotationTerms<D>::BeginStage(std::span<const CoarseBlock<D>> shared) {
  const auto basis = [&](VertexIndex v) {
    return anchors_[v] ? CoarseBlock<D>::Zero().eval() : shared[v];
  };
  own_basis_.clear();
  for (VertexIndex v : problem_.own) own_basis_.push_back(basis(v));
  // Residual X_j − R̃ᵀX_i: its Jacobians in the factors are −R̃ᵀP_i (E_b(i)) and P_j (E_b(j)).
  edges_.clear();
  CoarseRow<D> row;
  for (const auto* list : {&problem_.internal, &problem_.separators}) {
    for (EdgeIndex e : *list) {
      const Edge<D>& edge = graph_.edge(e);
      const double kappa = EdgeWeight(edge, weighting_).kappa;
      EdgeTerms terms{edge.from, edge.to, edge.measurement.rotation().transpose(), {}};
      terms.to_rhs.setZero();
      const CoarseBlock<D> jacobian_i = -terms.rotation_t * basis(edge.from);
      const CoarseBlock<D> jacobian_j = basis(edge.to);
      const std::uint32_t bi = block_of_[edge.from];
      const std::uint32_t bj = block_of_[edge.to];
      if (bi == block_ && !anchors_[edge.from]) {
        AddToRow<D>(block_, kappa * jacobian_i.transpose() * jacobian_i, &row);
        if (!anchors_[edge.to]) AddToRow<D>(bj, kappa * jacobian_i.transpose() * jacobian_j, &row);
        terms.to_rhs -= kappa * jacobian_i.transpose();
      }
      if (bj == block_ && !anchors_[edge.to]) {
        AddToRow<D>(block_, kappa * jacobian_j.transpose() * jacobian_j, &row);
        if (!anchors_[edge.from])
          AddToRow<D>(bi, kappa * jacobian_j.transpose() * jacobian_i, &row);
        terms.to_rhs -= kappa * jacobian_j.transpose();
      }
      edges_.push_back(terms);
    }
  }
  return row;
}

template <int D>
CoarseBlock<D> CoarseRotationTerms<D>::RightHandSide(std::span<const CoarseBlock<D>> shared) const {
  CoarseBlock<D> rhs = CoarseBlock<D>::Zero();
  for (const EdgeTerms& edge : edges_) {
    const CoarseBlock<D> residual = shared[edge.to] - edge.rotation_t * shared[edge.from];
    rhs.noalias() += edge.to_rhs * residual;
  }
  return rhs;
}

template <int D>
void CoarseRotationTerms<D>::Apply(const CoarseBlock<D>& factor,
                                   std::span<CoarseBlock<D>> shared) const {
  for (std::size_t k = 0; k < problem_.own.size(); ++k) {
    const VertexIndex v = problem_.own[k];
    if (!anchors_[v]) shared[v] += own_basis_[k] * factor;
  }
}

template <int D>
CoarseRotationSystem<D>::CoarseRotationSystem(std::size_t num_blocks)
    : matrix_(Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(D * num_blocks),
                                    static_cast<Eigen::Index>(D * num_blocks))) {}

template <int D>
void CoarseRotationSystem<D>::AddRow(std::uint32_t block, const CoarseRow<D>& row) {
  BDPGO_ASSERT(D * static_cast<Eigen::Index>(block) < matrix_.rows(), "a block of the system");
  for (const auto& [column, entry] : row)
    matrix_.template block<D, D>(D * block, D * static_cast<Eigen::Index>(column)) += entry;
}

template <int D>
void CoarseRotationSystem<D>::Factor() {
  // A block without free poses has an empty row: a unit diagonal gives it a zero factor. The
  // relative shift keeps a nearly free block's factor finite without moving the others'.
  for (Eigen::Index i = 0; i < matrix_.rows(); ++i)
    matrix_(i, i) = matrix_(i, i) > 0.0 ? matrix_(i, i) * (1.0 + 1e-12) : 1.0;
  factor_.compute(matrix_);
}

template <int D>
std::vector<CoarseBlock<D>> CoarseRotationSystem<D>::Solve(
    std::span<const CoarseBlock<D>> rhs) const {
  const Eigen::Index n = matrix_.rows();
  BDPGO_ASSERT(static_cast<Eigen::Index>(D * rhs.size()) == n, "one right-hand side per block");
  Eigen::MatrixXd stacked(n, D);
  for (std::size_t b = 0; b < rhs.size(); ++b) stacked.template middleRows<D>(D * b) = rhs[b];
  const Eigen::MatrixXd solution = factor_.solve(stacked);
  std::vector<CoarseBlock<D>> factors(rhs.size());
  for (std::size_t b = 0; b < rhs.size(); ++b) factors[b] = solution.template middleRows<D>(D * b);
  return factors;
}

template class CoarseRotationTerms<2>;
template class CoarseRotationTerms<3>;
template class CoarseRotationSystem<2>;
template class CoarseRotationSystem<3>;

}  // namespace bdpgo::solver::detail

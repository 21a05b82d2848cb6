#include "solver/coarse_system.hpp"

#include <bdpgo/core/assert.hpp>

namespace bdpgo::solver::detail {
namespace {

// Adds `entry` to the row's entry for `block`.
template <int D>
void AddToRow(std::uint32_t block, const CoarseEntry<D>& entry, CoarseRow<D>* row) {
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
CoarseEntry<D> AddEdgeToRow(std::uint32_t block, const CoarseEdge<D>& edge, CoarseRow<D>* row) {
  const double w = edge.weight;
  CoarseEntry<D> to_rhs = CoarseEntry<D>::Zero();
  if (edge.bi == block && edge.free_i) {
    AddToRow<D>(block, w * edge.jacobian_i.transpose() * edge.jacobian_i, row);
    if (edge.free_j) AddToRow<D>(edge.bj, w * edge.jacobian_i.transpose() * edge.jacobian_j, row);
    to_rhs -= w * edge.jacobian_i.transpose();
  }
  if (edge.bj == block && edge.free_j) {
    AddToRow<D>(block, w * edge.jacobian_j.transpose() * edge.jacobian_j, row);
    if (edge.free_i) AddToRow<D>(edge.bi, w * edge.jacobian_j.transpose() * edge.jacobian_i, row);
    to_rhs -= w * edge.jacobian_j.transpose();
  }
  return to_rhs;
}

template <int D>
CoarseSystem<D>::CoarseSystem(std::size_t num_blocks)
    : matrix_(Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(D * num_blocks),
                                    static_cast<Eigen::Index>(D * num_blocks))) {}

template <int D>
void CoarseSystem<D>::AddRow(std::uint32_t block, const CoarseRow<D>& row) {
  BDPGO_ASSERT(D * static_cast<Eigen::Index>(block) < matrix_.rows(), "a block of the system");
  for (const auto& [column, entry] : row)
    matrix_.template block<D, D>(D * block, D * static_cast<Eigen::Index>(column)) += entry;
}

template <int D>
void CoarseSystem<D>::Factor() {
  // A block without free poses has an empty row: a unit diagonal gives it a zero move. The
  // relative shift keeps a nearly free block's move finite without moving the others'.
  for (Eigen::Index i = 0; i < matrix_.rows(); ++i)
    matrix_(i, i) = matrix_(i, i) > 0.0 ? matrix_(i, i) * (1.0 + 1e-12) : 1.0;
  factor_.compute(matrix_);
}

template <int D>
template <int Columns>
std::vector<Eigen::Matrix<double, D, Columns>> CoarseSystem<D>::Solve(
    std::span<const Eigen::Matrix<double, D, Columns>> rhs) const {
  const Eigen::Index n = matrix_.rows();
  BDPGO_ASSERT(static_cast<Eigen::Index>(D * rhs.size()) == n, "one right-hand side per block");
  Eigen::MatrixXd stacked(n, Columns);
  for (std::size_t b = 0; b < rhs.size(); ++b) stacked.template middleRows<D>(D * b) = rhs[b];
  const Eigen::MatrixXd solution = factor_.solve(stacked);
  std::vector<Eigen::Matrix<double, D, Columns>> moves(rhs.size());
  for (std::size_t b = 0; b < rhs.size(); ++b) moves[b] = solution.template middleRows<D>(D * b);
  return moves;
}

template CoarseEntry<2> AddEdgeToRow<2>(std::uint32_t, const CoarseEdge<2>&, CoarseRow<2>*);
template CoarseEntry<3> AddEdgeToRow<3>(std::uint32_t, const CoarseEdge<3>&, CoarseRow<3>*);
template class CoarseSystem<2>;
template class CoarseSystem<3>;
template std::vector<Eigen::Matrix<double, 2, 2>> CoarseSystem<2>::Solve<2>(
    std::span<const Eigen::Matrix<double, 2, 2>>) const;
template std::vector<Eigen::Matrix<double, 3, 3>> CoarseSystem<3>::Solve<3>(
    std::span<const Eigen::Matrix<double, 3, 3>>) const;
template std::vector<Eigen::Matrix<double, 2, 1>> CoarseSystem<2>::Solve<1>(
    std::span<const Eigen::Matrix<double, 2, 1>>) const;
template std::vector<Eigen::Matrix<double, 3, 1>> CoarseSystem<3>::Solve<1>(
    std::span<const Eigen::Matrix<double, 3, 1>>) const;

}  // namespace bdpgo::solver::detail

// Private to solver: the small system of DGS's coarse corrections (solver/coarse_rotation.hpp,
// solver/coarse_translation.hpp).
//
// A two-level correction moves every block by a few unknowns of its own (D per block, a D×D or
// D×1 factor) chosen to minimize the stage's cost over those moves: a Galerkin system whose
// entry (b, c) couples block b's moves to block c's through the edges between them. Each block
// adds its row from its own edges; every robot factors the same matrix once per stage and solves
// it for the blocks' right-hand sides before each correction.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include <bdpgo/core/costs.hpp>
#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/solver/robot_problem.hpp>

namespace bdpgo::solver::detail {

template <int D>
using CoarseEntry = Eigen::Matrix<double, D, D>;

// One block's row of the coarse matrix: (block, D×D entry) pairs, its own block included.
template <int D>
using CoarseRow = std::vector<std::pair<std::uint32_t, CoarseEntry<D>>>;

// What one block's coarse terms read: the graph, the block (`problem`, id `block` in
// `block_of`), the gauge and the edge weights. Everything referenced must outlive the terms.
template <int D>
struct CoarseBlockContext {
  const PoseGraph<D>& graph;
  const RobotProblem& problem;
  std::uint32_t block;
  std::span<const std::uint32_t> block_of;
  const std::vector<bool>& anchors;
  ChordalWeighting weighting;
};

// One edge as the coarse system sees it: its residual moves by jacobian_i·m_bi + jacobian_j·m_bj
// under the moves of the blocks bi and bj of its ends, where `free_i` and `free_j` say whether an
// end moves at all (anchors do not).
template <int D>
struct CoarseEdge {
  std::uint32_t bi = 0;
  std::uint32_t bj = 0;
  bool free_i = true;
  bool free_j = true;
  CoarseEntry<D> jacobian_i;
  CoarseEntry<D> jacobian_j;
  double weight = 1.0;
};

// `edge` placed among the context's blocks, with its Jacobians in the moves and its weight.
template <int D>
CoarseEdge<D> PlaceEdge(const CoarseBlockContext<D>& context,
                        const Edge<D>& edge,
                        const CoarseEntry<D>& jacobian_i,
                        const CoarseEntry<D>& jacobian_j,
                        double weight) {
  return {context.block_of[edge.from],
          context.block_of[edge.to],
          !context.anchors[edge.from],
          !context.anchors[edge.to],
          jacobian_i,
          jacobian_j,
          weight};
}

// Adds the edge's terms for the ends that `block` owns to its row, and returns −weight·Σ Jᵀ over
// those ends: the map from the edge's residual to its share of the block's right-hand side.
template <int D>
CoarseEntry<D> AddEdgeToRow(std::uint32_t block, const CoarseEdge<D>& edge, CoarseRow<D>* row);

// The coarse system every robot solves: D·blocks unknowns, factored once per stage.
template <int D>
class CoarseSystem {
 public:
  explicit CoarseSystem(std::size_t num_blocks);
  void AddRow(std::uint32_t block, const CoarseRow<D>& row);
  void Factor();
  // Each block's move for the right-hand sides of all blocks (by block id), `Columns` per block.
  template <int Columns>
  [[nodiscard]] std::vector<Eigen::Matrix<double, D, Columns>> Solve(
      std::span<const Eigen::Matrix<double, D, Columns>> rhs) const;

 private:
  Eigen::MatrixXd matrix_;
  Eigen::LDLT<Eigen::MatrixXd> factor_;
};

}  // namespace bdpgo::solver::detail

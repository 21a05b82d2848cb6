// Private to solver: the coarse correction of DGS's rotation stage (DgsOptions::coarse_correction).
//
// Block Gauss–Seidel removes a block's local error at once, but a smooth error that spans the
// swarm (each block's rotations turned a little against its neighbours') crosses one neighbour per
// sweep: on the compact parts of a repartitioned graph the rotation stage then needs 20–40 sweeps
// where the robots' own trajectories need 5–7 (docs/solvers.md). Before every sweep after the
// first, the correction moves each block b by a right factor of its own, X_v ← X_v + P_v·E_b for
// its free poses, with P_v = X_v as it stood after the first sweep, and E_b (D×D per block)
// minimizes the stage's cost over those moves: a Galerkin correction of a two-level method. It
// never raises the stage's cost and leaves its minimizer a fixed point, so DGS converges to the
// same solution.
//
// Each block computes its row of the coarse matrix once per stage and its right-hand side before
// every correction, from its own edges and the copies it holds (its internal and separator
// edges: a separator's two ends are added by the two blocks that own them); every robot solves
// the same small system (D·blocks unknowns) and applies its blocks' factors.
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
using CoarseBlock = Eigen::Matrix<double, D, D>;

// One block's row of the coarse matrix: (block, D×D entry) pairs, its own block included.
template <int D>
using CoarseRow = std::vector<std::pair<std::uint32_t, CoarseBlock<D>>>;

// The coarse terms of one block, over the stage's shared values X (every vertex's current relaxed
// rotation, transposed: own, anchors and the copies of the neighbours').
template <int D>
class CoarseRotationTerms {
 public:
  // `block` is `problem`'s id in `block_of`. The arguments must outlive the terms.
  CoarseRotationTerms(const PoseGraph<D>& graph,
                      const RobotProblem& problem,
                      std::uint32_t block,
                      std::span<const std::uint32_t> block_of,
                      const std::vector<bool>& anchors,
                      ChordalWeighting weighting);

  // Takes the basis P_v = X_v from `shared` and returns this block's row of the coarse matrix.
  CoarseRow<D> BeginStage(std::span<const CoarseBlock<D>> shared);
  // −Σ_v P_vᵀ·∇_v of the stage's cost at `shared`, over this block's poses and edge ends.
  [[nodiscard]] CoarseBlock<D> RightHandSide(std::span<const CoarseBlock<D>> shared) const;
  // X_v += P_v·factor for the block's free poses, written into `shared`.
  void Apply(const CoarseBlock<D>& factor, std::span<CoarseBlock<D>> shared) const;
  // Values sent for one right-hand side, and for the row (D² each entry).
  [[nodiscard]] static constexpr std::size_t ValuesPerEntry() { return D * D; }

 private:
  // One edge's terms: its residual X_j − R̃ᵀX_i, and the factor −Σ κ·Jᵀ over the block's free
  // ends of it that maps the residual to the edge's share of the right-hand side.
  struct EdgeTerms {
    VertexIndex from = 0;
    VertexIndex to = 0;
    CoarseBlock<D> rotation_t;  // R̃ᵀ
    CoarseBlock<D> to_rhs;
  };

  const PoseGraph<D>& graph_;
  const RobotProblem& problem_;
  std::uint32_t block_;
  std::span<const std::uint32_t> block_of_;
  const std::vector<bool>& anchors_;
  ChordalWeighting weighting_;
  std::vector<EdgeTerms> edges_;           // internal edges, then separators
  std::vector<CoarseBlock<D>> own_basis_;  // by position in problem_.own
};

// The coarse system every robot solves: D·blocks unknowns, factored once per stage.
template <int D>
class CoarseRotationSystem {
 public:
  explicit CoarseRotationSystem(std::size_t num_blocks);
  void AddRow(std::uint32_t block, const CoarseRow<D>& row);
  void Factor();
  // Each block's factor E_b for the right-hand sides of all blocks (by block id).
  [[nodiscard]] std::vector<CoarseBlock<D>> Solve(std::span<const CoarseBlock<D>> rhs) const;

 private:
  Eigen::MatrixXd matrix_;
  Eigen::LDLT<Eigen::MatrixXd> factor_;
};

}  // namespace bdpgo::solver::detail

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
// the same small system (solver/coarse_system.hpp) and applies its blocks' factors.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <bdpgo/core/costs.hpp>
#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/solver/robot_problem.hpp>

#include "solver/coarse_system.hpp"

namespace bdpgo::solver::detail {

// The coarse terms of one block, over the stage's shared values X (every vertex's current relaxed
// rotation, transposed: own, anchors and the copies of the neighbours').
template <int D>
class CoarseRotationTerms {
 public:
  using Move = CoarseEntry<D>;  // a block's right factor E_b
  explicit CoarseRotationTerms(const CoarseBlockContext<D>& context) : context_(context) {}

  // Takes the basis P_v = X_v from `shared` and returns this block's row of the coarse matrix.
  CoarseRow<D> BeginStage(std::span<const CoarseEntry<D>> shared);
  // −Σ_v P_vᵀ·∇_v of the stage's cost at `shared`, over this block's poses and edge ends.
  [[nodiscard]] CoarseEntry<D> RightHandSide(std::span<const CoarseEntry<D>> shared) const;
  // X_v += P_v·factor for the block's free poses, written into `shared`.
  void Apply(const CoarseEntry<D>& factor, std::span<CoarseEntry<D>> shared) const;
  // Values sent for each entry of the row, and for one right-hand side.
  [[nodiscard]] static constexpr std::size_t ValuesPerRowEntry() { return D * D; }
  [[nodiscard]] static constexpr std::size_t ValuesPerRightHandSide() { return D * D; }

 private:
  // One edge's terms: its residual X_j − R̃ᵀX_i, and the factor −Σ κ·Jᵀ over the block's free
  // ends of it that maps the residual to the edge's share of the right-hand side.
  struct EdgeTerms {
    VertexIndex from = 0;
    VertexIndex to = 0;
    CoarseEntry<D> rotation_t;  // R̃ᵀ
    CoarseEntry<D> to_rhs;
  };

  CoarseBlockContext<D> context_;
  std::vector<EdgeTerms> edges_;           // internal edges, then separators
  std::vector<CoarseEntry<D>> own_basis_;  // by position in problem_.own
};

}  // namespace bdpgo::solver::detail

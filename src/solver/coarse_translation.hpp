// Private to solver: the coarse correction of DGS's pose stage (DgsOptions::coarse_correction).
//
// The pose stage solves one Gauss–Newton step by block Gauss–Seidel, and the translations meet
// the rotation stage's difficulty (solver/coarse_rotation.hpp): a smooth error that spans the
// swarm, each block shifted a little against its neighbours, crosses one neighbour per sweep.
// Before every sweep after the first, the correction shifts each block b's free increments by a
// translation of its own, δt_v ← δt_v + s_b, with the shifts (D per block) minimizing the step's
// quadratic model over those moves, a Galerkin correction as in the rotation stage.
//
// Translations only, because the chordal cost is affine in them and the step adds δt: a shift
// moves the nonlinear cost exactly as the model says. A rigid motion of each block (a turn as
// well) was measured to lead the sweeps to a state whose model cost was low and whose nonlinear
// cost was far off (docs/solvers.md). A shift leaves every internal edge between free poses as it
// is, so only the separators and the edges to anchors enter the terms.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <bdpgo/core/costs.hpp>
#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/solver/robot_problem.hpp>

#include "solver/coarse_system.hpp"

namespace bdpgo::solver::detail {

// The coarse terms of one block over the stage's shared increments (every vertex's current
// δ = [δt; δθ]: own, anchors at zero, and the copies of the neighbours').
template <int D>
class CoarseTranslationTerms {
 public:
  using Move = Vector<D>;  // a block's shift s_b

  explicit CoarseTranslationTerms(const CoarseBlockContext<D>& context) : context_(context) {}

  // Linearizes the block's cut edges at `linearization` (the stage's, every vertex's pose) and
  // returns this block's row of the coarse matrix.
  CoarseRow<D> BeginStage(std::span<const Pose<D>> linearization);
  // −Σ_v ∇_{δt_v} of the step's model at `shared`, over this block's free poses.
  [[nodiscard]] Move RightHandSide(std::span<const Tangent<D>> shared) const;
  // δt_v += shift for the block's free poses, written into `shared`.
  void Apply(const Move& shift, std::span<Tangent<D>> shared) const;
  // Values sent for each entry of the row (a weight times the identity), and for one right-hand
  // side.
  [[nodiscard]] static constexpr std::size_t ValuesPerRowEntry() { return 1; }
  [[nodiscard]] static constexpr std::size_t ValuesPerRightHandSide() { return D; }

 private:
  // One cut edge's translation rows of the model: r + J_i·δ_i + J_j·δ_j, and the factor that maps
  // them to the edge's share of the right-hand side.
  struct EdgeTerms {
    VertexIndex from = 0;
    VertexIndex to = 0;
    Vector<D> residual;
    Eigen::Matrix<double, D, kTangentDim<D>> jacobian_i;
    Eigen::Matrix<double, D, kTangentDim<D>> jacobian_j;
    CoarseEntry<D> to_rhs;
  };

  CoarseBlockContext<D> context_;
  std::vector<EdgeTerms> edges_;
};

}  // namespace bdpgo::solver::detail

// Private to solver: the coarse correction of DGS's translations (DgsOptions::coarse_correction),
// in the pose stage and in the translation stage (DgsOptions::translation_stage).
//
// The pose stage solves one Gauss–Newton step by block Gauss–Seidel, and the translations meet
// the rotation stage's difficulty (solver/coarse_rotation.hpp): a smooth error that spans the
// swarm, each block shifted a little against its neighbours, crosses one neighbour per sweep.
// Before every sweep after the first, the correction shifts each block b's free translations by
// a translation of its own, t_v ← t_v + s_b (δt_v in the pose stage), with the shifts (D per
// block) minimizing the stage's quadratic cost over those moves, a Galerkin correction as in the
// rotation stage. The translation stage's cost is a τ-weighted Laplacian in the translations, the
// case such a correction fits best.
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

// The coarse terms of one block over a stage's shared values, `Unknowns` per vertex: the pose
// stage's increments δ = [δt; δθ] (kTangentDim<D>; anchors at zero), or the translation stage's
// translations t (D; anchors at theirs), of the own poses and the copies of the neighbours'.
template <int D, int Unknowns = kTangentDim<D>>
class CoarseTranslationTerms {
 public:
  static_assert(Unknowns == kTangentDim<D> || Unknowns == D, "increments or translations");
  using Move = Vector<D>;  // a block's shift s_b
  using Value = Eigen::Matrix<double, Unknowns, 1>;

  explicit CoarseTranslationTerms(const CoarseBlockContext<D>& context) : context_(context) {}

  // Takes the block's cut edges' translation rows at `poses` (every vertex's: the pose stage's
  // linearization point, or the rotations the translation stage solves at) and returns this
  // block's row of the coarse matrix.
  CoarseRow<D> BeginStage(std::span<const Pose<D>> poses);
  // −Σ_v ∇_{t_v} of the stage's cost at `shared`, over this block's free poses.
  [[nodiscard]] Move RightHandSide(std::span<const Value> shared) const;
  // t_v += shift for the block's free poses, written into `shared`.
  void Apply(const Move& shift, std::span<Value> shared) const;
  // Values sent for each entry of the row (a weight times the identity), and for one right-hand
  // side.
  [[nodiscard]] static constexpr std::size_t ValuesPerRowEntry() { return 1; }
  [[nodiscard]] static constexpr std::size_t ValuesPerRightHandSide() { return D; }

 private:
  // One cut edge's translation rows, affine in the shared values: r + J_i·x_i + J_j·x_j, and the
  // factor that maps them to the edge's share of the right-hand side.
  struct EdgeTerms {
    VertexIndex from = 0;
    VertexIndex to = 0;
    Vector<D> residual;
    Eigen::Matrix<double, D, Unknowns> jacobian_i;
    Eigen::Matrix<double, D, Unknowns> jacobian_j;
    CoarseEntry<D> to_rhs;
  };

  // The edge's translation rows √τ·(t_j − t_i − R_i t̃) at `poses`, in the shared values.
  EdgeTerms TranslationRows(const Edge<D>& edge,
                            const ChordalWeight& weight,
                            std::span<const Pose<D>> poses) const;

  CoarseBlockContext<D> context_;
  std::vector<EdgeTerms> edges_;
};

}  // namespace bdpgo::solver::detail

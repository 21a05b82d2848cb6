// Private to solver: a pose-graph objective as a Ceres problem, with automatic differentiation.
// Parameters: (x, y, θ) per pose in 2D; a translation and an Eigen-order unit quaternion (on
// Ceres' quaternion manifold) in 3D.
//
// Both objectives are Σ ‖S·e‖² over the edges, with e = [t(Δ); rotation error of Δ] and
// Δ = Z⁻¹·T_i⁻¹·T_j:
//  - χ²: rotation error = the rotation vector of Δ (the wrapped angle in 2D), S = chol(Ω)ᵀ;
//  - chordal: rotation error = 2 sin(θ/2)·axis (2·q_vec in 3D), S = diag(√τ·I, √(2κ)·I).
//    Since ‖R_j − R_i R̃‖²_F = 8 sin²(θ/2) and ‖t(Δ)‖ = ‖t_j − t_i − R_i t̃‖, this is exactly the
//    chordal cost F; written this way its residual has the manifold's dimension, and
//    Gauss–Newton converges as fast as on χ² (the 9-entry matrix residual carries a normal
//    component that Gauss–Newton's Hessian misreads as curvature).
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <ceres/ordered_groups.h>
#include <ceres/problem.h>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/solver/central.hpp>

namespace bdpgo::solver::detail {

template <int D>
class PoseProblem {
 public:
  // `start` holds one pose per vertex; anchors stay constant.
  PoseProblem(const PoseGraph<D>& graph,
              CostType cost,
              const std::vector<Pose<D>>& start,
              const std::vector<bool>& anchors);
  PoseProblem(const PoseProblem&) = delete;
  PoseProblem& operator=(const PoseProblem&) = delete;

  ceres::Problem& problem() { return *problem_; }
  // Ceres' elimination ordering that eliminates the vertices' blocks in `order` (a permutation of
  // the vertices).
  [[nodiscard]] std::shared_ptr<ceres::ParameterBlockOrdering> EliminationOrdering(
      const std::vector<VertexIndex>& order);
  [[nodiscard]] std::vector<Pose<D>> Poses() const;

 private:
  // Per pose: [x, y, θ] in 2D; [x, y, z, qx, qy, qz, qw] in 3D.
  std::vector<std::array<double, D == 2 ? 3 : 7>> parameters_;
  std::unique_ptr<ceres::Problem> problem_;
};

template <>
PoseProblem<2>::PoseProblem(const PoseGraph<2>&,
                            CostType,
                            const std::vector<Pose<2>>&,
                            const std::vector<bool>&);
template <>
PoseProblem<3>::PoseProblem(const PoseGraph<3>&,
                            CostType,
                            const std::vector<Pose<3>>&,
                            const std::vector<bool>&);
template <>
std::vector<Pose<2>> PoseProblem<2>::Poses() const;
template <>
std::vector<Pose<3>> PoseProblem<3>::Poses() const;

}  // namespace bdpgo::solver::detail

// The two costs bdpgo reports, evaluated over a whole graph.
//
// Chordal cost (the paper's Eq. 1, SE-Sync's F, no ½):
//   F = Σ_edges κ‖R_j − R_i R̃_ij‖²_F + τ‖t_j − t_i − R_i t̃_ij‖²
// with either SE-Sync weights derived from the information matrix Ω (tangent order [t; r]):
//   3D: τ = 3/tr(Ω_tt⁻¹), κ = 3/(2·tr(Ω_RR⁻¹));   2D: τ = 2/tr(Ω_tt⁻¹), κ = Ω_θθ
// or unit weights κ = τ = 1, which is what DGS optimizes and reports.
//
// g2o χ² (no ½): Σ eᵀ Ω e with e = [t(Δ); q_vec(Δ)] in 3D (unit quaternion with w ≥ 0) and
// e = [t(Δ); wrap(θ(Δ))] in 2D, where Δ = Z_ij⁻¹ · T_i⁻¹ · T_j.
#pragma once

#include <span>

#include <bdpgo/core/pose.hpp>
#include <bdpgo/core/pose_graph.hpp>

namespace bdpgo {

struct ChordalWeight {
  double kappa = 1.0;  // rotation weight
  double tau = 1.0;    // translation weight
};

enum class ChordalWeighting {
  kSeSync,  // κ, τ from the information matrix (SE-Sync, dpgo, ASAPP)
  kUnit,    // κ = τ = 1 (DGS)
};

template <int D>
ChordalWeight SeSyncWeight(const Information<D>& information);
template <int D>
ChordalWeight EdgeWeight(const Edge<D>& edge, ChordalWeighting weighting);

// Stacked chordal residual r = [√κ·vec(R_i R̃ − R_j); √τ·(t_j − t_i − R_i t̃)], column-major vec,
// so that rᵀr is the edge's chordal cost.
template <int D>
inline constexpr int kChordalResidualDim = D* D + D;
template <int D>
using ChordalResidualVector = Eigen::Matrix<double, kChordalResidualDim<D>, 1>;
template <int D>
using ChordalJacobian = Eigen::Matrix<double, kChordalResidualDim<D>, kTangentDim<D>>;

// The residual, and optionally its Jacobians with respect to the perturbation the chordal solvers
// use: R ← R·Exp(δθ), t ← t + δt, stacked as [δt; δθ]. (The translation increment is global,
// which keeps the translation rows linear; this is not the SE(d) right perturbation.)
template <int D>
ChordalResidualVector<D> ChordalResidual(const Pose<D>& pose_i,
                                         const Pose<D>& pose_j,
                                         const Pose<D>& measurement,
                                         const ChordalWeight& weight,
                                         ChordalJacobian<D>* jacobian_i = nullptr,
                                         ChordalJacobian<D>* jacobian_j = nullptr);

// One edge's terms of the Gauss–Newton normal equations of the chordal cost, with r, J_i, J_j as
// ChordalResidual gives them: H_ii = J_iᵀJ_i, H_jj = J_jᵀJ_j, H_ij = J_iᵀJ_j, g_i = J_iᵀr,
// g_j = J_jᵀr. Computed from the Jacobians' block structure (identity and zero blocks, rotation
// rows that do not depend on the translations) instead of dense 12×6 products.
template <int D>
struct ChordalNormalTerms {
  Eigen::Matrix<double, kTangentDim<D>, kTangentDim<D>> hessian_ii;
  Eigen::Matrix<double, kTangentDim<D>, kTangentDim<D>> hessian_jj;
  Eigen::Matrix<double, kTangentDim<D>, kTangentDim<D>> hessian_ij;
  Tangent<D> gradient_i;
  Tangent<D> gradient_j;
};
template <int D>
ChordalNormalTerms<D> ChordalNormalEquations(const Pose<D>& pose_i,
                                             const Pose<D>& pose_j,
                                             const Pose<D>& measurement,
                                             const ChordalWeight& weight);

// The perturbation of ChordalResidual's Jacobians applied to a pose: R·Exp(δθ), t + δt, with
// δ = [δt; δθ].
template <int D>
Pose<D> ApplyChordalIncrement(const Pose<D>& pose, const Tangent<D>& delta);

// g2o's error vector e for one edge (see the file comment).
template <int D>
Tangent<D> Chi2Error(const Pose<D>& pose_i, const Pose<D>& pose_j, const Pose<D>& measurement);

template <>
ChordalWeight SeSyncWeight<2>(const Information<2>& information);
template <>
ChordalWeight SeSyncWeight<3>(const Information<3>& information);
template <>
Tangent<2> Chi2Error<2>(const Pose<2>& pose_i, const Pose<2>& pose_j, const Pose<2>& measurement);
template <>
Tangent<3> Chi2Error<3>(const Pose<3>& pose_i, const Pose<3>& pose_j, const Pose<3>& measurement);

// Costs over every edge, with `poses` indexed like the graph's vertices.
template <int D>
double ChordalCost(const PoseGraph<D>& graph,
                   std::span<const Pose<D>> poses,
                   ChordalWeighting weighting);
template <int D>
double Chi2Cost(const PoseGraph<D>& graph, std::span<const Pose<D>> poses);

}  // namespace bdpgo

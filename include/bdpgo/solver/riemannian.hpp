// Riemannian tools for ASAPP on O(d) (the rank-d case of the Stiefel manifold St(d, d)), with
// the embedded metric (solvers.md §3).
#pragma once

#include <bdpgo/core/pose.hpp>

namespace bdpgo::solver {

// The projection of a Euclidean gradient G at Y onto the tangent space: G − Y·sym(YᵀG), with
// sym(A) = (A + Aᵀ)/2. The result ξ satisfies Yᵀξ + ξᵀY = 0.
template <int D>
RotationMatrix<D> ProjectToTangent(const RotationMatrix<D>& y, const RotationMatrix<D>& gradient);

// The QF retraction: the Q factor of the QR decomposition of Y + ξ, with R's diagonal positive.
// It keeps the sign of det(Y + ξ), so a rotation stays a rotation for small steps. Y + ξ must have
// full rank (any gradient step smaller than 1 in norm from an orthogonal Y has).
template <int D>
RotationMatrix<D> QfRetraction(const RotationMatrix<D>& y, const RotationMatrix<D>& step);

}  // namespace bdpgo::solver

// Rigid-body poses SE(2) and SE(3), stored as a rotation matrix plus a translation, with the Lie
// group operations the solvers need.
//
// Conventions used everywhere in bdpgo:
//  - A tangent vector is ordered [translation; rotation], as g2o orders its information matrices:
//    (x, y, θ) in 2D and (ρx, ρy, ρz, ωx, ωy, ωz) in 3D.
//  - Perturbations are on the right: T ⊞ ξ = T · Exp(ξ). Jacobians below follow this convention.
#pragma once

#include <Eigen/Dense>

namespace bdpgo {

template <int D>
inline constexpr int kTangentDim = D == 2 ? 3 : 6;
// Degrees of freedom of the rotation part: 1 in 2D, 3 in 3D.
template <int D>
inline constexpr int kRotationDim = D == 2 ? 1 : 3;

template <int D>
using RotationMatrix = Eigen::Matrix<double, D, D>;
template <int D>
using Vector = Eigen::Matrix<double, D, 1>;
template <int D>
using Tangent = Eigen::Matrix<double, kTangentDim<D>, 1>;
template <int D>
using TangentMatrix = Eigen::Matrix<double, kTangentDim<D>, kTangentDim<D>>;
// Information matrix of a relative-pose measurement, in tangent order [translation; rotation].
template <int D>
using Information = TangentMatrix<D>;

template <int D>
class Pose {
  static_assert(D == 2 || D == 3, "poses are planar or spatial");

 public:
  Pose() : rotation_(RotationMatrix<D>::Identity()), translation_(Vector<D>::Zero()) {}
  Pose(const RotationMatrix<D>& rotation, const Vector<D>& translation)
      : rotation_(rotation), translation_(translation) {}

  static Pose Identity() { return Pose(); }

  [[nodiscard]] const RotationMatrix<D>& rotation() const { return rotation_; }
  [[nodiscard]] const Vector<D>& translation() const { return translation_; }
  RotationMatrix<D>& mutable_rotation() { return rotation_; }
  Vector<D>& mutable_translation() { return translation_; }

  // this · other.
  Pose operator*(const Pose& other) const {
    return Pose(rotation_ * other.rotation_, rotation_ * other.translation_ + translation_);
  }
  // Transforms a point expressed in this pose's frame.
  Vector<D> operator*(const Vector<D>& point) const { return rotation_ * point + translation_; }
  [[nodiscard]] Pose Inverse() const {
    const RotationMatrix<D> rt = rotation_.transpose();
    return Pose(rt, -(rt * translation_));
  }
  // this⁻¹ · other: `other` expressed in this pose's frame.
  [[nodiscard]] Pose Between(const Pose& other) const { return Inverse() * other; }

 private:
  RotationMatrix<D> rotation_;
  Vector<D> translation_;
};

using SE2 = Pose<2>;
using SE3 = Pose<3>;

// --- Rotations ---------------------------------------------------------------------------------

// The skew-symmetric matrix [w]× with [w]× v = w × v.
Eigen::Matrix3d Hat(const Eigen::Vector3d& w);
// Planar rotation by an angle in radians.
Eigen::Matrix2d Rotation2(double angle);
// The angle of a planar rotation, in (−π, π].
double Angle(const Eigen::Matrix2d& rotation);
// Rodrigues' formula.
Eigen::Matrix3d So3Exp(const Eigen::Vector3d& w);
// The rotation vector (axis times angle, angle in [0, π]); accurate near 0 and near π.
Eigen::Vector3d So3Log(const Eigen::Matrix3d& rotation);
// The rotation nearest to M in the Frobenius norm (SVD with the determinant corrected to +1).
template <int D>
RotationMatrix<D> ProjectToRotation(const RotationMatrix<D>& m);
// Wraps an angle into (−π, π].
double WrapAngle(double angle);

// --- The Lie group SE(D) -------------------------------------------------------------------------

template <int D>
Pose<D> Exp(const Tangent<D>& xi);
template <int D>
Tangent<D> Log(const Pose<D>& pose);
// Ad(T), with T · Exp(ξ) = Exp(Ad(T) ξ) · T.
template <int D>
TangentMatrix<D> Adjoint(const Pose<D>& pose);

// a · b, with the Jacobians of the result with respect to right perturbations of a and b.
template <int D>
Pose<D> Compose(const Pose<D>& a,
                const Pose<D>& b,
                TangentMatrix<D>* jacobian_a = nullptr,
                TangentMatrix<D>* jacobian_b = nullptr);
// T⁻¹, with its Jacobian with respect to a right perturbation of T.
template <int D>
Pose<D> Inverse(const Pose<D>& pose, TangentMatrix<D>* jacobian = nullptr);

template <>
Pose<2> Exp<2>(const Tangent<2>& xi);
template <>
Pose<3> Exp<3>(const Tangent<3>& xi);
template <>
Tangent<2> Log<2>(const Pose<2>& pose);
template <>
Tangent<3> Log<3>(const Pose<3>& pose);
template <>
TangentMatrix<2> Adjoint<2>(const Pose<2>& pose);
template <>
TangentMatrix<3> Adjoint<3>(const Pose<3>& pose);

// True when both parts agree to `tolerance` (max absolute difference of the entries).
template <int D>
bool IsApprox(const Pose<D>& a, const Pose<D>& b, double tolerance);

}  // namespace bdpgo

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <bdpgo/core/pose.hpp>

namespace bdpgo {
namespace {

// Below this angle the series expansions replace the closed forms, whose divisions lose accuracy.
constexpr double kSmallAngle = 1e-5;

// V(θ) of SE(2): t = V(θ) ρ in Exp.
Eigen::Matrix2d Se2V(double theta) {
  double a;  // sin θ / θ
  double b;  // (1 − cos θ) / θ
  if (std::abs(theta) < kSmallAngle) {
    a = 1.0 - theta * theta / 6.0;
    b = theta / 2.0 - theta * theta * theta / 24.0;
  } else {
    a = std::sin(theta) / theta;
    b = (1.0 - std::cos(theta)) / theta;
  }
  Eigen::Matrix2d v;
  v << a, -b, b, a;
  return v;
}

// V(ω) of SE(3): t = V(ω) ρ in Exp.
Eigen::Matrix3d Se3V(const Eigen::Vector3d& w) {
  const double theta = w.norm();
  const Eigen::Matrix3d w_hat = Hat(w);
  double c1;  // (1 − cos θ) / θ²
  double c2;  // (θ − sin θ) / θ³
  if (theta < kSmallAngle) {
    c1 = 0.5 - theta * theta / 24.0;
    c2 = 1.0 / 6.0 - theta * theta / 120.0;
  } else {
    c1 = (1.0 - std::cos(theta)) / (theta * theta);
    c2 = (theta - std::sin(theta)) / (theta * theta * theta);
  }
  return Eigen::Matrix3d::Identity() + c1 * w_hat + c2 * w_hat * w_hat;
}

// V(ω)⁻¹ of SE(3), for Log.
Eigen::Matrix3d Se3VInverse(const Eigen::Vector3d& w) {
  const double theta = w.norm();
  const Eigen::Matrix3d w_hat = Hat(w);
  double c;  // (1 − θ sin θ / (2(1 − cos θ))) / θ²
  if (theta < kSmallAngle) {
    c = 1.0 / 12.0 + theta * theta / 720.0;
  } else {
    c = (1.0 - theta * std::sin(theta) / (2.0 * (1.0 - std::cos(theta)))) / (theta * theta);
  }
  return Eigen::Matrix3d::Identity() - 0.5 * w_hat + c * w_hat * w_hat;
}

}  // namespace

Eigen::Matrix3d Hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return m;
}

Eigen::Matrix2d Rotation2(double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

double Angle(const Eigen::Matrix2d& rotation) { return std::atan2(rotation(1, 0), rotation(0, 0)); }

double WrapAngle(double angle) {
  const double wrapped = std::remainder(angle, 2.0 * std::numbers::pi);
  return wrapped == -std::numbers::pi ? std::numbers::pi : wrapped;
}

Eigen::Matrix3d So3Exp(const Eigen::Vector3d& w) {
  const double theta = w.norm();
  const Eigen::Matrix3d w_hat = Hat(w);
  double a;  // sin θ / θ
  double b;  // (1 − cos θ) / θ²
  if (theta < kSmallAngle) {
    a = 1.0 - theta * theta / 6.0;
    b = 0.5 - theta * theta / 24.0;
  } else {
    a = std::sin(theta) / theta;
    b = (1.0 - std::cos(theta)) / (theta * theta);
  }
  return Eigen::Matrix3d::Identity() + a * w_hat + b * w_hat * w_hat;
}

Eigen::Vector3d So3Log(const Eigen::Matrix3d& rotation) {
  // Through the unit quaternion: stable near 0 (vector part ≈ ω/2) and near π (scalar part ≈ 0).
  Eigen::Quaterniond q(rotation);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double vec_norm = q.vec().norm();
  if (vec_norm < 1e-12) return 2.0 * q.vec();  // first order, exact to rounding
  const double theta = 2.0 * std::atan2(vec_norm, q.w());
  return (theta / vec_norm) * q.vec();
}

template <int D>
RotationMatrix<D> ProjectToRotation(const RotationMatrix<D>& m) {
  if constexpr (D == 2) {
    // R(θ) maximizes tr(R(θ)ᵀ M) = cos θ · (m00 + m11) + sin θ · (m10 − m01): a closed form, a
    // sixth of the SVD's time, and DGS projects every pose after its rotation stage.
    return Rotation2(std::atan2(m(1, 0) - m(0, 1), m(0, 0) + m(1, 1)));
  }
  Eigen::JacobiSVD<RotationMatrix<D>> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  RotationMatrix<D> correction = RotationMatrix<D>::Identity();
  correction(D - 1, D - 1) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * correction * svd.matrixV().transpose();
}

template <>
Pose<2> Exp<2>(const Tangent<2>& xi) {
  return Pose<2>(Rotation2(xi(2)), Se2V(xi(2)) * xi.head<2>());
}

template <>
Pose<3> Exp<3>(const Tangent<3>& xi) {
  const Eigen::Vector3d w = xi.tail<3>();
  return Pose<3>(So3Exp(w), Se3V(w) * xi.head<3>());
}

template <>
Tangent<2> Log<2>(const Pose<2>& pose) {
  const double theta = Angle(pose.rotation());
  Tangent<2> xi;
  xi.head<2>() = Se2V(theta).inverse() * pose.translation();
  xi(2) = theta;
  return xi;
}

template <>
Tangent<3> Log<3>(const Pose<3>& pose) {
  const Eigen::Vector3d w = So3Log(pose.rotation());
  Tangent<3> xi;
  xi.head<3>() = Se3VInverse(w) * pose.translation();
  xi.tail<3>() = w;
  return xi;
}

template <>
TangentMatrix<2> Adjoint<2>(const Pose<2>& pose) {
  TangentMatrix<2> ad = TangentMatrix<2>::Zero();
  ad.topLeftCorner<2, 2>() = pose.rotation();
  ad(0, 2) = pose.translation().y();
  ad(1, 2) = -pose.translation().x();
  ad(2, 2) = 1.0;
  return ad;
}

template <>
TangentMatrix<3> Adjoint<3>(const Pose<3>& pose) {
  TangentMatrix<3> ad = TangentMatrix<3>::Zero();
  ad.topLeftCorner<3, 3>() = pose.rotation();
  ad.topRightCorner<3, 3>() = Hat(pose.translation()) * pose.rotation();
  ad.bottomRightCorner<3, 3>() = pose.rotation();
  return ad;
}

template <int D>
Pose<D> Compose(const Pose<D>& a,
                const Pose<D>& b,
                TangentMatrix<D>* jacobian_a,
                TangentMatrix<D>* jacobian_b) {
  // (a·Exp(δ))·b = (a·b)·Exp(Ad(b⁻¹) δ), and a·(b·Exp(δ)) = (a·b)·Exp(δ).
  if (jacobian_a != nullptr) *jacobian_a = Adjoint(b.Inverse());
  if (jacobian_b != nullptr) jacobian_b->setIdentity();
  return a * b;
}

template <int D>
Pose<D> Inverse(const Pose<D>& pose, TangentMatrix<D>* jacobian) {
  // (T·Exp(δ))⁻¹ = Exp(−δ)·T⁻¹ = T⁻¹·Exp(−Ad(T) δ).
  if (jacobian != nullptr) *jacobian = -Adjoint(pose);
  return pose.Inverse();
}

template <int D>
bool IsApprox(const Pose<D>& a, const Pose<D>& b, double tolerance) {
  return (a.rotation() - b.rotation()).cwiseAbs().maxCoeff() <= tolerance &&
         (a.translation() - b.translation()).cwiseAbs().maxCoeff() <= tolerance;
}

#define BDPGO_INSTANTIATE_POSE(D)                                            \
  template RotationMatrix<D> ProjectToRotation<D>(const RotationMatrix<D>&); \
  template Pose<D> Compose<D>(                                               \
      const Pose<D>&, const Pose<D>&, TangentMatrix<D>*, TangentMatrix<D>*); \
  template Pose<D> Inverse<D>(const Pose<D>&, TangentMatrix<D>*);            \
  template bool IsApprox<D>(const Pose<D>&, const Pose<D>&, double);

BDPGO_INSTANTIATE_POSE(2)
BDPGO_INSTANTIATE_POSE(3)
#undef BDPGO_INSTANTIATE_POSE

}  // namespace bdpgo

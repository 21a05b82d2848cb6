#include <Eigen/Geometry>
#include <Eigen/LU>

#include <bdpgo/core/costs.hpp>

namespace bdpgo {
namespace {

// d/dδ of R·Exp(δ) at δ = 0 is R·G_k for the generators G_k of so(D).
template <int D>
RotationMatrix<D> Generator(int k);

template <>
RotationMatrix<2> Generator<2>(int /*k*/) {
  RotationMatrix<2> g;
  g << 0.0, -1.0, 1.0, 0.0;
  return g;
}

template <>
RotationMatrix<3> Generator<3>(int k) {
  return Hat(Eigen::Vector3d::Unit(k));
}

RotationMatrix<2> RotationExp(const Eigen::Matrix<double, 1, 1>& w) { return Rotation2(w(0)); }
RotationMatrix<3> RotationExp(const Eigen::Vector3d& w) { return So3Exp(w); }

}  // namespace

template <int D>
Pose<D> ApplyChordalIncrement(const Pose<D>& pose, const Tangent<D>& delta) {
  const Eigen::Matrix<double, kRotationDim<D>, 1> w = delta.template tail<kRotationDim<D>>();
  return Pose<D>(pose.rotation() * RotationExp(w), pose.translation() + delta.template head<D>());
}

template Pose<2> ApplyChordalIncrement<2>(const Pose<2>&, const Tangent<2>&);
template Pose<3> ApplyChordalIncrement<3>(const Pose<3>&, const Tangent<3>&);

template <>
ChordalWeight SeSyncWeight<2>(const Information<2>& information) {
  const Eigen::Matrix2d cov_t = information.topLeftCorner<2, 2>().inverse();
  return {information(2, 2), 2.0 / cov_t.trace()};
}

template <>
ChordalWeight SeSyncWeight<3>(const Information<3>& information) {
  const Eigen::Matrix3d cov_t = information.topLeftCorner<3, 3>().inverse();
  const Eigen::Matrix3d cov_r = information.bottomRightCorner<3, 3>().inverse();
  return {3.0 / (2.0 * cov_r.trace()), 3.0 / cov_t.trace()};
}

template <int D>
ChordalWeight EdgeWeight(const Edge<D>& edge, ChordalWeighting weighting) {
  return weighting == ChordalWeighting::kUnit ? ChordalWeight{1.0, 1.0}
                                              : SeSyncWeight<D>(edge.information);
}

template <int D>
ChordalResidualVector<D> ChordalResidual(const Pose<D>& pose_i,
                                         const Pose<D>& pose_j,
                                         const Pose<D>& measurement,
                                         const ChordalWeight& weight,
                                         ChordalJacobian<D>* jacobian_i,
                                         ChordalJacobian<D>* jacobian_j) {
  constexpr int kRot = kRotationDim<D>;
  const double sk = std::sqrt(weight.kappa);
  const double st = std::sqrt(weight.tau);
  const RotationMatrix<D>& ri = pose_i.rotation();
  const RotationMatrix<D>& rj = pose_j.rotation();
  const RotationMatrix<D>& rm = measurement.rotation();
  const Vector<D>& tm = measurement.translation();

  ChordalResidualVector<D> r;
  const RotationMatrix<D> rot_error = ri * rm - rj;
  r.template head<D * D>() =
      sk * Eigen::Map<const Eigen::Matrix<double, D * D, 1>>(rot_error.data());
  r.template tail<D>() = st * (pose_j.translation() - pose_i.translation() - ri * tm);

  if (jacobian_i != nullptr) {
    jacobian_i->setZero();
    jacobian_i->template block<D, D>(D * D, 0) = -st * RotationMatrix<D>::Identity();
    for (int k = 0; k < kRot; ++k) {
      const RotationMatrix<D> d_rot = ri * Generator<D>(k) * rm;
      jacobian_i->template block<D * D, 1>(0, D + k) =
          sk * Eigen::Map<const Eigen::Matrix<double, D * D, 1>>(d_rot.data());
      jacobian_i->template block<D, 1>(D * D, D + k) = -st * ri * Generator<D>(k) * tm;
    }
  }
  if (jacobian_j != nullptr) {
    jacobian_j->setZero();
    jacobian_j->template block<D, D>(D * D, 0) = st * RotationMatrix<D>::Identity();
    for (int k = 0; k < kRot; ++k) {
      const RotationMatrix<D> d_rot = -(rj * Generator<D>(k));
      jacobian_j->template block<D * D, 1>(0, D + k) =
          sk * Eigen::Map<const Eigen::Matrix<double, D * D, 1>>(d_rot.data());
    }
  }
  return r;
}

template <int D>
ChordalNormalTerms<D> ChordalNormalEquations(const Pose<D>& pose_i,
                                             const Pose<D>& pose_j,
                                             const Pose<D>& measurement,
                                             const ChordalWeight& weight) {
  // J_i = [0, √κ·A; −√τ·I, −√τ·C] and J_j = [0, −√κ·B; √τ·I, 0] (rotation rows over translation
  // rows, [δt, δθ] columns), with column k of A, B, C being vec(R_i G_k R̃), vec(R_j G_k) and
  // R_i G_k t̃.
  constexpr int kRot = kRotationDim<D>;
  using RotationRows = Eigen::Matrix<double, D * D, kRot>;
  const RotationMatrix<D>& ri = pose_i.rotation();
  const RotationMatrix<D>& rj = pose_j.rotation();
  const RotationMatrix<D>& rm = measurement.rotation();
  RotationRows a;
  RotationRows b;
  Eigen::Matrix<double, D, kRot> c;
  for (int k = 0; k < kRot; ++k) {
    const RotationMatrix<D> ri_g = ri * Generator<D>(k);
    const RotationMatrix<D> ri_g_rm = ri_g * rm;
    const RotationMatrix<D> rj_g = rj * Generator<D>(k);
    a.col(k) = Eigen::Map<const Eigen::Matrix<double, D * D, 1>>(ri_g_rm.data());
    b.col(k) = Eigen::Map<const Eigen::Matrix<double, D * D, 1>>(rj_g.data());
    c.col(k) = ri_g * measurement.translation();
  }
  const double kappa = weight.kappa;
  const double tau = weight.tau;
  const RotationMatrix<D> rot_error = ri * rm - rj;
  const Eigen::Matrix<double, D * D, 1> r_rot =
      Eigen::Map<const Eigen::Matrix<double, D * D, 1>>(rot_error.data());
  const Vector<D> r_t =
      pose_j.translation() - pose_i.translation() - ri * measurement.translation();
  const RotationMatrix<D> identity = RotationMatrix<D>::Identity();

  // The residual's √κ and √τ are folded in: every term is κ or τ times a product.
  ChordalNormalTerms<D> terms;
  terms.hessian_ii.template topLeftCorner<D, D>() = tau * identity;
  terms.hessian_ii.template topRightCorner<D, kRot>() = tau * c;
  terms.hessian_ii.template bottomLeftCorner<kRot, D>() = tau * c.transpose();
  terms.hessian_ii.template bottomRightCorner<kRot, kRot>() =
      kappa * a.transpose() * a + tau * c.transpose() * c;
  terms.hessian_jj.setZero();
  terms.hessian_jj.template topLeftCorner<D, D>() = tau * identity;
  terms.hessian_jj.template bottomRightCorner<kRot, kRot>() = kappa * b.transpose() * b;
  terms.hessian_ij.setZero();
  terms.hessian_ij.template topLeftCorner<D, D>() = -tau * identity;
  terms.hessian_ij.template bottomLeftCorner<kRot, D>() = -tau * c.transpose();
  terms.hessian_ij.template bottomRightCorner<kRot, kRot>() = -kappa * a.transpose() * b;
  terms.gradient_i.template head<D>() = -tau * r_t;
  terms.gradient_i.template tail<kRot>() =
      kappa * a.transpose() * r_rot - tau * c.transpose() * r_t;
  terms.gradient_j.template head<D>() = tau * r_t;
  terms.gradient_j.template tail<kRot>() = -kappa * b.transpose() * r_rot;
  return terms;
}

template <>
Tangent<2> Chi2Error<2>(const Pose<2>& pose_i, const Pose<2>& pose_j, const Pose<2>& measurement) {
  const Pose<2> delta = measurement.Inverse() * pose_i.Between(pose_j);
  Tangent<2> e;
  e.head<2>() = delta.translation();
  e(2) = Angle(delta.rotation());
  return e;
}

template <>
Tangent<3> Chi2Error<3>(const Pose<3>& pose_i, const Pose<3>& pose_j, const Pose<3>& measurement) {
  const Pose<3> delta = measurement.Inverse() * pose_i.Between(pose_j);
  Eigen::Quaterniond q(delta.rotation());
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  Tangent<3> e;
  e.head<3>() = delta.translation();
  e.tail<3>() = So3Log(delta.rotation());
  return e;
}

template <int D>
double ChordalCost(const PoseGraph<D>& graph,
                   std::span<const Pose<D>> poses,
                   ChordalWeighting weighting) {
  BDPGO_ASSERT(poses.size() == graph.num_vertices(), "one pose per vertex");
  double cost = 0.0;
  for (const Edge<D>& e : graph.edges()) {
    cost += ChordalResidual<D>(poses[e.from], poses[e.to], e.measurement, EdgeWeight(e, weighting))
                .squaredNorm();
  }
  return cost;
}

template <int D>
double Chi2Cost(const PoseGraph<D>& graph, std::span<const Pose<D>> poses) {
  BDPGO_ASSERT(poses.size() == graph.num_vertices(), "one pose per vertex");
  double cost = 0.0;
  for (const Edge<D>& e : graph.edges()) {
    const Tangent<D> error = Chi2Error<D>(poses[e.from], poses[e.to], e.measurement);
    cost += error.dot(e.information * error);
  }
  return cost;
}

#define BDPGO_INSTANTIATE_COSTS(D)                                                                 \
  template ChordalWeight EdgeWeight<D>(const Edge<D>&, ChordalWeighting);                          \
  template ChordalResidualVector<D> ChordalResidual<D>(const Pose<D>&,                             \
                                                       const Pose<D>&,                             \
                                                       const Pose<D>&,                             \
                                                       const ChordalWeight&,                       \
                                                       ChordalJacobian<D>*,                        \
                                                       ChordalJacobian<D>*);                       \
  template ChordalNormalTerms<D> ChordalNormalEquations<D>(                                        \
      const Pose<D>&, const Pose<D>&, const Pose<D>&, const ChordalWeight&);                       \
  template double ChordalCost<D>(const PoseGraph<D>&, std::span<const Pose<D>>, ChordalWeighting); \
  template double Chi2Cost<D>(const PoseGraph<D>&, std::span<const Pose<D>>);

BDPGO_INSTANTIATE_COSTS(2)
BDPGO_INSTANTIATE_COSTS(3)
#undef BDPGO_INSTANTIATE_COSTS

}  // namespace bdpgo

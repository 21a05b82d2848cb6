#include "solver/chi2_problem.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <ceres/autodiff_cost_function.h>
#include <ceres/manifold.h>
#include <ceres/rotation.h>

namespace bdpgo::solver::detail {
namespace {

// S with SᵀS = Ω, so that ‖S e‖² = eᵀΩe.
template <int N>
Eigen::Matrix<double, N, N> SqrtInformation(const Eigen::Matrix<double, N, N>& information) {
  return information.llt().matrixU();
}

// g2o EDGE_SE2 error: Δ = Z⁻¹ T_i⁻¹ T_j, e = [t(Δ); wrap(θ(Δ))].
class PlanarChi2Residual {
 public:
  PlanarChi2Residual(const Pose<2>& measurement, const Information<2>& information)
      : measurement_translation_(measurement.translation()),
        measurement_angle_(Angle(measurement.rotation())),
        sqrt_information_(SqrtInformation<3>(information)) {}

  template <typename T>
  bool operator()(const T* a, const T* b, T* residual) const {
    using std::cos;
    using std::sin;
    const T ca = cos(a[2]);
    const T sa = sin(a[2]);
    const T dx = b[0] - a[0];
    const T dy = b[1] - a[1];
    const T tx = ca * dx + sa * dy - measurement_translation_.x();
    const T ty = -sa * dx + ca * dy - measurement_translation_.y();
    const double cm = std::cos(measurement_angle_);
    const double sm = std::sin(measurement_angle_);
    const T dtheta = b[2] - a[2] - measurement_angle_;
    Eigen::Matrix<T, 3, 1> e;
    e << cm * tx + sm * ty, -sm * tx + cm * ty, ceres::atan2(sin(dtheta), cos(dtheta));
    Eigen::Map<Eigen::Matrix<T, 3, 1>> r(residual);
    r = sqrt_information_.cast<T>() * e;
    return true;
  }

 private:
  Eigen::Vector2d measurement_translation_;
  double measurement_angle_;
  Eigen::Matrix3d sqrt_information_;
};

// g2o EDGE_SE3:QUAT error: Δ = Z⁻¹ T_i⁻¹ T_j, e = [t(Δ); q_vec(Δ)] with q(Δ)_w ≥ 0.
class SpatialChi2Residual {
 public:
  SpatialChi2Residual(const Pose<3>& measurement, const Information<3>& information)
      : inverse_rotation_(Eigen::Quaterniond(measurement.rotation()).conjugate()),
        measurement_translation_(measurement.translation()),
        sqrt_information_(SqrtInformation<6>(information)) {}

  template <typename T>
  bool operator()(const T* ti, const T* qi, const T* tj, const T* qj, T* residual) const {
    using Vector3T = Eigen::Matrix<T, 3, 1>;
    const Eigen::Map<const Vector3T> pi(ti);
    const Eigen::Map<const Vector3T> pj(tj);
    const Eigen::Map<const Eigen::Quaternion<T>> rot_i(qi);
    const Eigen::Map<const Eigen::Quaternion<T>> rot_j(qj);
    const Eigen::Quaternion<T> rot_i_inverse = rot_i.conjugate();
    const Eigen::Quaternion<T> m_inverse = inverse_rotation_.cast<T>();
    const Eigen::Quaternion<T> q_delta = m_inverse * (rot_i_inverse * rot_j);
    const Vector3T t_delta = m_inverse * (rot_i_inverse * (pj - pi) - measurement_translation_.cast<T>());
    Eigen::Matrix<T, 6, 1> e;
    e.template head<3>() = t_delta;
    e.template tail<3>() = q_delta.w() < T(0) ? Vector3T(-q_delta.vec()) : Vector3T(q_delta.vec());
    Eigen::Map<Eigen::Matrix<T, 6, 1>> r(residual);
    r = sqrt_information_.cast<T>() * e;
    return true;
  }

 private:
  Eigen::Quaterniond inverse_rotation_;
  Eigen::Vector3d measurement_translation_;
  Eigen::Matrix<double, 6, 6> sqrt_information_;
};

}  // namespace

template <>
Chi2Problem<2>::Chi2Problem(const PoseGraph<2>& graph,
                            const std::vector<Pose<2>>& start,
                            const std::vector<bool>& anchors)
    : parameters_(graph.num_vertices()), problem_(std::make_unique<ceres::Problem>()) {
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v) {
    parameters_[v] = {start[v].translation().x(), start[v].translation().y(), Angle(start[v].rotation())};
  }
  for (const Edge<2>& e : graph.edges()) {
    auto* cost = new ceres::AutoDiffCostFunction<PlanarChi2Residual, 3, 3, 3>(
        new PlanarChi2Residual(e.measurement, e.information));
    problem_->AddResidualBlock(cost, nullptr, parameters_[e.from].data(), parameters_[e.to].data());
  }
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v) {
    if (anchors[v] && problem_->HasParameterBlock(parameters_[v].data())) {
      problem_->SetParameterBlockConstant(parameters_[v].data());
    }
  }
}

template <>
Chi2Problem<3>::Chi2Problem(const PoseGraph<3>& graph,
                            const std::vector<Pose<3>>& start,
                            const std::vector<bool>& anchors)
    : parameters_(graph.num_vertices()), problem_(std::make_unique<ceres::Problem>()) {
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v) {
    const Eigen::Quaterniond q(start[v].rotation());
    const Eigen::Vector3d& t = start[v].translation();
    parameters_[v] = {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
  }
  for (const Edge<3>& e : graph.edges()) {
    auto* cost = new ceres::AutoDiffCostFunction<SpatialChi2Residual, 6, 3, 4, 3, 4>(
        new SpatialChi2Residual(e.measurement, e.information));
    problem_->AddResidualBlock(cost,
                               nullptr,
                               parameters_[e.from].data(),
                               parameters_[e.from].data() + 3,
                               parameters_[e.to].data(),
                               parameters_[e.to].data() + 3);
  }
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v) {
    double* rotation = parameters_[v].data() + 3;
    if (!problem_->HasParameterBlock(rotation)) continue;
    problem_->SetManifold(rotation, new ceres::EigenQuaternionManifold);
    if (anchors[v]) {
      problem_->SetParameterBlockConstant(parameters_[v].data());
      problem_->SetParameterBlockConstant(rotation);
    }
  }
}

template <>
std::vector<Pose<2>> Chi2Problem<2>::Poses() const {
  std::vector<Pose<2>> poses;
  poses.reserve(parameters_.size());
  for (const auto& p : parameters_) poses.emplace_back(Rotation2(p[2]), Eigen::Vector2d(p[0], p[1]));
  return poses;
}

template <>
std::vector<Pose<3>> Chi2Problem<3>::Poses() const {
  std::vector<Pose<3>> poses;
  poses.reserve(parameters_.size());
  for (const auto& p : parameters_) {
    const Eigen::Quaterniond q(p[6], p[3], p[4], p[5]);
    poses.emplace_back(q.normalized().toRotationMatrix(), Eigen::Vector3d(p[0], p[1], p[2]));
  }
  return poses;
}

}  // namespace bdpgo::solver::detail

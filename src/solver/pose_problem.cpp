#include "solver/pose_problem.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <ceres/autodiff_cost_function.h>
#include <ceres/manifold.h>
#include <ceres/rotation.h>

#include <bdpgo/core/costs.hpp>

namespace bdpgo::solver::detail {
namespace {

// S such that ‖S·e‖² is the edge's cost (see the header).
template <int D>
Information<D> ResidualWeight(const Edge<D>& edge, CostType cost) {
  if (cost == CostType::kChi2) return edge.information.llt().matrixU();
  const ChordalWeight w = SeSyncWeight<D>(edge.information);
  Information<D> s = Information<D>::Zero();
  s.template topLeftCorner<D, D>().diagonal().setConstant(std::sqrt(w.tau));
  constexpr int kRot = kRotationDim<D>;
  s.template bottomRightCorner<kRot, kRot>().diagonal().setConstant(std::sqrt(2.0 * w.kappa));
  return s;
}

class PlanarResidual {
 public:
  PlanarResidual(const Pose<2>& measurement, CostType cost, const Information<2>& weight)
      : measurement_translation_(measurement.translation()),
        measurement_angle_(Angle(measurement.rotation())),
        cost_(cost),
        weight_(weight) {}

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
    const T rotation_error = cost_ == CostType::kChi2 ? ceres::atan2(sin(dtheta), cos(dtheta))
                                                      : T(2) * sin(dtheta / T(2));
    Eigen::Matrix<T, 3, 1> e;
    e << cm * tx + sm * ty, -sm * tx + cm * ty, rotation_error;
    Eigen::Map<Eigen::Matrix<T, 3, 1>> r(residual);
    r = weight_.cast<T>() * e;
    return true;
  }

 private:
  Eigen::Vector2d measurement_translation_;
  double measurement_angle_;
  CostType cost_;
  Information<2> weight_;
};

class SpatialResidual {
 public:
  SpatialResidual(const Pose<3>& measurement, CostType cost, const Information<3>& weight)
      : inverse_rotation_(Eigen::Quaterniond(measurement.rotation()).conjugate()),
        measurement_translation_(measurement.translation()),
        cost_(cost),
        weight_(weight) {}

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
    Eigen::Matrix<T, 6, 1> e;
    e.template head<3>() =
        m_inverse * (rot_i_inverse * (pj - pi) - measurement_translation_.cast<T>());
    if (cost_ == CostType::kChi2) {
      const T wxyz[4] = {q_delta.w(), q_delta.x(), q_delta.y(), q_delta.z()};
      T rotation_vector[3];
      ceres::QuaternionToAngleAxis(wxyz, rotation_vector);
      e.template tail<3>() = Vector3T(rotation_vector[0], rotation_vector[1], rotation_vector[2]);
    } else {
      e.template tail<3>() = T(2) * q_delta.vec();  // the sign of q is irrelevant to ‖·‖
    }
    Eigen::Map<Eigen::Matrix<T, 6, 1>> r(residual);
    r = weight_.cast<T>() * e;
    return true;
  }

 private:
  Eigen::Quaterniond inverse_rotation_;
  Eigen::Vector3d measurement_translation_;
  CostType cost_;
  Information<3> weight_;
};

}  // namespace

template <>
PoseProblem<2>::PoseProblem(const PoseGraph<2>& graph,
                            CostType cost,
                            const std::vector<Pose<2>>& start,
                            const std::vector<bool>& anchors)
    : parameters_(graph.num_vertices()), problem_(std::make_unique<ceres::Problem>()) {
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v) {
    parameters_[v] = {
        start[v].translation().x(), start[v].translation().y(), Angle(start[v].rotation())};
  }
  for (const Edge<2>& e : graph.edges()) {
    auto* residual = new ceres::AutoDiffCostFunction<PlanarResidual, 3, 3, 3>(
        new PlanarResidual(e.measurement, cost, ResidualWeight(e, cost)));
    problem_->AddResidualBlock(
        residual, nullptr, parameters_[e.from].data(), parameters_[e.to].data());
  }
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v) {
    if (anchors[v] && problem_->HasParameterBlock(parameters_[v].data())) {
      problem_->SetParameterBlockConstant(parameters_[v].data());
    }
  }
}

template <>
PoseProblem<3>::PoseProblem(const PoseGraph<3>& graph,
                            CostType cost,
                            const std::vector<Pose<3>>& start,
                            const std::vector<bool>& anchors)
    : parameters_(graph.num_vertices()), problem_(std::make_unique<ceres::Problem>()) {
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v) {
    const Eigen::Quaterniond q(start[v].rotation());
    const Eigen::Vector3d& t = start[v].translation();
    parameters_[v] = {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
  }
  for (const Edge<3>& e : graph.edges()) {
    auto* residual = new ceres::AutoDiffCostFunction<SpatialResidual, 6, 3, 4, 3, 4>(
        new SpatialResidual(e.measurement, cost, ResidualWeight(e, cost)));
    problem_->AddResidualBlock(residual,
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

template <int D>
std::shared_ptr<ceres::ParameterBlockOrdering> PoseProblem<D>::EliminationOrdering(
    const std::vector<VertexIndex>& order) {
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  for (std::size_t k = 0; k < order.size(); ++k) {
    double* block = parameters_[order[k]].data();
    const int group = static_cast<int>(k);
    if (problem_->HasParameterBlock(block)) ordering->AddElementToGroup(block, group);
    if constexpr (D == 3) {
      if (problem_->HasParameterBlock(block + 3)) ordering->AddElementToGroup(block + 3, group);
    }
  }
  return ordering;
}

template std::shared_ptr<ceres::ParameterBlockOrdering> PoseProblem<2>::EliminationOrdering(
    const std::vector<VertexIndex>&);
template std::shared_ptr<ceres::ParameterBlockOrdering> PoseProblem<3>::EliminationOrdering(
    const std::vector<VertexIndex>&);

template <>
std::vector<Pose<2>> PoseProblem<2>::Poses() const {
  std::vector<Pose<2>> poses;
  poses.reserve(parameters_.size());
  for (const auto& p : parameters_)
    poses.emplace_back(Rotation2(p[2]), Eigen::Vector2d(p[0], p[1]));
  return poses;
}

template <>
std::vector<Pose<3>> PoseProblem<3>::Poses() const {
  std::vector<Pose<3>> poses;
  poses.reserve(parameters_.size());
  for (const auto& p : parameters_) {
    const Eigen::Quaterniond q(p[6], p[3], p[4], p[5]);
    poses.emplace_back(q.normalized().toRotationMatrix(), Eigen::Vector3d(p[0], p[1], p[2]));
  }
  return poses;
}

}  // namespace bdpgo::solver::detail

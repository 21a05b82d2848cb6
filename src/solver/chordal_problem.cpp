#include "solver/chordal_problem.hpp"

#include <ceres/manifold.h>
#include <ceres/sized_cost_function.h>

#include <bdpgo/core/costs.hpp>

namespace bdpgo::solver::detail {
namespace {

template <int D>
RotationMatrix<D> RotationExp(const double* delta) {
  if constexpr (D == 2) {
    return Rotation2(delta[0]);
  } else {
    return So3Exp(Eigen::Vector3d(delta[0], delta[1], delta[2]));
  }
}

// The generator G_k of so(D): d/dδ_k R·Exp(δ) at δ = 0 is R·G_k.
template <int D>
RotationMatrix<D> Generator(int k) {
  if constexpr (D == 2) {
    RotationMatrix<2> g;
    g << 0.0, -1.0, 1.0, 0.0;
    return g;
  } else {
    return Hat(Eigen::Vector3d::Unit(k));
  }
}

// SO(D) embedded as column-major D×D matrices, with R ⊞ δ = R·Exp(δ).
template <int D>
class RotationMatrixManifold final : public ceres::Manifold {
  static constexpr int kAmbient = D * D;
  static constexpr int kTangent = kRotationDim<D>;
  using Map = Eigen::Map<const RotationMatrix<D>>;
  // Eigen requires column vectors to be column-major; in 2D the tangent space has one dimension.
  using PlusJacobianMatrix =
      Eigen::Matrix<double, kAmbient, kTangent, kTangent == 1 ? Eigen::ColMajor : Eigen::RowMajor>;
  using MinusJacobianMatrix = Eigen::Matrix<double, kTangent, kAmbient, Eigen::RowMajor>;

 public:
  int AmbientSize() const override { return kAmbient; }
  int TangentSize() const override { return kTangent; }

  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override {
    Eigen::Map<RotationMatrix<D>> result(x_plus_delta);
    result = Map(x) * RotationExp<D>(delta);
    return true;
  }
  bool PlusJacobian(const double* x, double* jacobian) const override {
    Eigen::Map<PlusJacobianMatrix> j(jacobian);
    for (int k = 0; k < kTangent; ++k) {
      const RotationMatrix<D> column = Map(x) * Generator<D>(k);
      j.col(k) = Eigen::Map<const Eigen::Matrix<double, kAmbient, 1>>(column.data());
    }
    return true;
  }
  bool Minus(const double* y, const double* x, double* y_minus_x) const override {
    const RotationMatrix<D> relative = Map(x).transpose() * Map(y);
    if constexpr (D == 2) {
      y_minus_x[0] = Angle(relative);
    } else {
      Eigen::Map<Eigen::Vector3d> result(y_minus_x);
      result = So3Log(relative);
    }
    return true;
  }
  bool MinusJacobian(const double* x, double* jacobian) const override {
    // The columns of PlusJacobian are orthogonal with squared norm 2, so its pseudo-inverse is
    // half its transpose.
    PlusJacobianMatrix plus;
    PlusJacobian(x, plus.data());
    Eigen::Map<MinusJacobianMatrix> result(jacobian);
    result = 0.5 * plus.transpose();
    return true;
  }
};

// r = [√κ·vec(R_i R̃ − R_j); √τ·(t_j − t_i − R_i t̃)], parameters (t_i, R_i, t_j, R_j).
template <int D>
class ChordalEdgeCost final
    : public ceres::SizedCostFunction<kChordalResidualDim<D>, D, D * D, D, D * D> {
  static constexpr int kRows = kChordalResidualDim<D>;
  template <int Cols>
  using Jacobian = Eigen::Map<Eigen::Matrix<double, kRows, Cols, Eigen::RowMajor>>;

 public:
  ChordalEdgeCost(const Pose<D>& measurement, const ChordalWeight& weight)
      : measurement_(measurement), sqrt_kappa_(std::sqrt(weight.kappa)), sqrt_tau_(std::sqrt(weight.tau)) {}

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const Eigen::Map<const Vector<D>> ti(parameters[0]);
    const Eigen::Map<const RotationMatrix<D>> ri(parameters[1]);
    const Eigen::Map<const Vector<D>> tj(parameters[2]);
    const Eigen::Map<const RotationMatrix<D>> rj(parameters[3]);
    const RotationMatrix<D>& rm = measurement_.rotation();
    const Vector<D>& tm = measurement_.translation();

    const RotationMatrix<D> rot_error = ri * rm - rj;
    Eigen::Map<Eigen::Matrix<double, kRows, 1>> r(residuals);
    r.template head<D * D>() =
        sqrt_kappa_ * Eigen::Map<const Eigen::Matrix<double, D * D, 1>>(rot_error.data());
    r.template tail<D>() = sqrt_tau_ * (tj - ti - ri * tm);
    if (jacobians == nullptr) return true;

    if (jacobians[0] != nullptr) {
      Jacobian<D> j(jacobians[0]);
      j.setZero();
      j.template bottomRows<D>() = -sqrt_tau_ * RotationMatrix<D>::Identity();
    }
    if (jacobians[1] != nullptr) {
      // vec(R_i R̃)[a + D·b] = Σ_c R_i(a, c) R̃(c, b);  (R_i t̃)[a] = Σ_c R_i(a, c) t̃(c).
      Jacobian<D * D> j(jacobians[1]);
      j.setZero();
      for (int a = 0; a < D; ++a) {
        for (int c = 0; c < D; ++c) {
          for (int b = 0; b < D; ++b) j(a + D * b, a + D * c) = sqrt_kappa_ * rm(c, b);
          j(D * D + a, a + D * c) = -sqrt_tau_ * tm(c);
        }
      }
    }
    if (jacobians[2] != nullptr) {
      Jacobian<D> j(jacobians[2]);
      j.setZero();
      j.template bottomRows<D>() = sqrt_tau_ * RotationMatrix<D>::Identity();
    }
    if (jacobians[3] != nullptr) {
      Jacobian<D * D> j(jacobians[3]);
      j.setZero();
      j.template topRows<D * D>() = -sqrt_kappa_ * Eigen::Matrix<double, D * D, D * D>::Identity();
    }
    return true;
  }

 private:
  Pose<D> measurement_;
  double sqrt_kappa_;
  double sqrt_tau_;
};

}  // namespace

template <int D>
ChordalProblem<D>::ChordalProblem(const PoseGraph<D>& graph,
                                  const std::vector<Pose<D>>& start,
                                  const std::vector<bool>& anchors)
    : problem_(std::make_unique<ceres::Problem>()) {
  for (const Pose<D>& p : start) {
    translations_.push_back(p.translation());
    rotations_.push_back(p.rotation());
  }
  for (const Edge<D>& e : graph.edges()) {
    problem_->AddResidualBlock(
        new ChordalEdgeCost<D>(e.measurement, EdgeWeight(e, ChordalWeighting::kSeSync)),
        nullptr,
        translations_[e.from].data(),
        rotations_[e.from].data(),
        translations_[e.to].data(),
        rotations_[e.to].data());
  }
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v) {
    double* rotation = rotations_[v].data();
    if (!problem_->HasParameterBlock(rotation)) continue;
    problem_->SetManifold(rotation, new RotationMatrixManifold<D>);
    if (anchors[v]) {
      problem_->SetParameterBlockConstant(translations_[v].data());
      problem_->SetParameterBlockConstant(rotation);
    }
  }
}

template <int D>
std::vector<Pose<D>> ChordalProblem<D>::Poses() const {
  std::vector<Pose<D>> poses;
  poses.reserve(translations_.size());
  // Exp keeps the blocks orthonormal up to rounding; the projection removes the drift.
  for (std::size_t v = 0; v < translations_.size(); ++v) {
    poses.emplace_back(ProjectToRotation<D>(rotations_[v]), translations_[v]);
  }
  return poses;
}

template class ChordalProblem<2>;
template class ChordalProblem<3>;

}  // namespace bdpgo::solver::detail

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include <bdpgo/core/pose.hpp>

#include "testing/testing.hpp"

namespace bdpgo {
namespace {

using testing::RandomPose;

template <int D>
Tangent<D> RandomTangent(Rng* rng, double scale) {
  Tangent<D> xi;
  for (int k = 0; k < kTangentDim<D>; ++k) xi(k) = rng->Uniform(-scale, scale);
  return xi;
}

// Numerical Jacobian of f at x for right perturbations: column k = Log(f(x)⁻¹ f(x·Exp(h e_k))) / h,
// by central differences.
template <int D, typename F>
TangentMatrix<D> NumericalJacobian(F f, const Pose<D>& x) {
  constexpr double h = 1e-6;
  TangentMatrix<D> j;
  const Pose<D> fx_inverse = f(x).Inverse();
  for (int k = 0; k < kTangentDim<D>; ++k) {
    const Tangent<D> step = h * Tangent<D>::Unit(k);
    const Tangent<D> plus = Log<D>(fx_inverse * f(x * Exp<D>(step)));
    const Tangent<D> minus = Log<D>(fx_inverse * f(x * Exp<D>(-step)));
    j.col(k) = (plus - minus) / (2 * h);
  }
  return j;
}

template <typename T>
class PoseTest : public ::testing::Test {};
using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(PoseTest, Dimensions);

TYPED_TEST(PoseTest, ExpOfLogIsIdentityMap) {
  constexpr int D = TypeParam::value;
  Rng rng(1);
  for (int trial = 0; trial < 100; ++trial) {
    const Pose<D> pose = RandomPose<D>(&rng);
    EXPECT_TRUE(IsApprox(Exp<D>(Log<D>(pose)), pose, 1e-9));
  }
}

TYPED_TEST(PoseTest, LogOfExpIsIdentityMapForSmallAndModerateAngles) {
  constexpr int D = TypeParam::value;
  Rng rng(2);
  for (double scale : {1e-9, 1e-6, 1e-3, 0.5, 2.0}) {
    const Tangent<D> xi = RandomTangent<D>(&rng, scale);
    EXPECT_LT((Log<D>(Exp<D>(xi)) - xi).norm(), 1e-9 * std::max(1.0, scale)) << "scale " << scale;
  }
}

TYPED_TEST(PoseTest, ComposeAndInverseAreConsistent) {
  constexpr int D = TypeParam::value;
  Rng rng(3);
  const Pose<D> a = RandomPose<D>(&rng);
  const Pose<D> b = RandomPose<D>(&rng);
  EXPECT_TRUE(IsApprox(a * a.Inverse(), Pose<D>::Identity(), 1e-12));
  EXPECT_TRUE(IsApprox((a * b).Inverse(), b.Inverse() * a.Inverse(), 1e-12));
  EXPECT_TRUE(IsApprox(a * a.Between(b), b, 1e-12));
  const Vector<D> p = Vector<D>::Ones();
  EXPECT_LT(((a * b) * p - a * (b * p)).norm(), 1e-12);
}

TYPED_TEST(PoseTest, AdjointMovesPerturbationsAcross) {
  constexpr int D = TypeParam::value;
  Rng rng(4);
  const Pose<D> t = RandomPose<D>(&rng);
  const Tangent<D> xi = RandomTangent<D>(&rng, 0.3);
  EXPECT_TRUE(IsApprox(t * Exp<D>(xi), Exp<D>(Adjoint(t) * xi) * t, 1e-12));
}

TYPED_TEST(PoseTest, ComposeJacobiansMatchNumericalDifferentiation) {
  constexpr int D = TypeParam::value;
  Rng rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const Pose<D> a = RandomPose<D>(&rng);
    const Pose<D> b = RandomPose<D>(&rng);
    TangentMatrix<D> ja;
    TangentMatrix<D> jb;
    Compose(a, b, &ja, &jb);
    const auto numeric_a = NumericalJacobian<D>([&](const Pose<D>& x) { return x * b; }, a);
    const auto numeric_b = NumericalJacobian<D>([&](const Pose<D>& x) { return a * x; }, b);
    EXPECT_LT((ja - numeric_a).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((jb - numeric_b).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TYPED_TEST(PoseTest, InverseJacobianMatchesNumericalDifferentiation) {
  constexpr int D = TypeParam::value;
  Rng rng(6);
  for (int trial = 0; trial < 10; ++trial) {
    const Pose<D> t = RandomPose<D>(&rng);
    TangentMatrix<D> j;
    EXPECT_TRUE(IsApprox(Inverse(t, &j), t.Inverse(), 1e-15));
    const auto numeric = NumericalJacobian<D>([](const Pose<D>& x) { return x.Inverse(); }, t);
    EXPECT_LT((j - numeric).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TYPED_TEST(PoseTest, ProjectionReturnsTheNearestRotation) {
  constexpr int D = TypeParam::value;
  Rng rng(7);
  const RotationMatrix<D> r = RandomPose<D>(&rng).rotation();
  EXPECT_LT((ProjectToRotation<D>(r) - r).norm(), 1e-12);
  EXPECT_LT((ProjectToRotation<D>(2.5 * r) - r).norm(), 1e-12);  // scaling is removed
  RotationMatrix<D> reflected = r;
  reflected.col(0) *= -1.0;  // det −1: the projection still returns a rotation
  EXPECT_NEAR(ProjectToRotation<D>(reflected).determinant(), 1.0, 1e-12);
}

TYPED_TEST(PoseTest, ProjectionOfAnyMatrixIsNearerThanOtherRotations) {
  constexpr int D = TypeParam::value;
  Rng rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    RotationMatrix<D> m;
    for (int k = 0; k < m.size(); ++k) m(k) = rng.Uniform(-1.0, 1.0);
    const RotationMatrix<D> projected = ProjectToRotation<D>(m);
    EXPECT_LT((projected.transpose() * projected - RotationMatrix<D>::Identity()).norm(), 1e-12);
    EXPECT_NEAR(projected.determinant(), 1.0, 1e-12);
    for (int other = 0; other < 50; ++other) {
      const RotationMatrix<D> rotation = RandomPose<D>(&rng).rotation();
      EXPECT_LE((m - projected).norm(), (m - rotation).norm() + 1e-12);
    }
  }
}

TEST(So3Test, LogIsAccurateNearPi) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, -0.5).normalized();
  for (double angle : {std::numbers::pi - 1e-9, std::numbers::pi - 1e-4, 3.0}) {
    const Eigen::Vector3d w = So3Log(So3Exp(angle * axis));
    EXPECT_NEAR(w.norm(), angle, 1e-8);
    EXPECT_NEAR(std::abs(w.normalized().dot(axis)), 1.0, 1e-8);
  }
}

TEST(So3Test, HatIsTheCrossProduct) {
  const Eigen::Vector3d a(1, -2, 3);
  const Eigen::Vector3d b(0.5, 4, -1);
  EXPECT_LT((Hat(a) * b - a.cross(b)).norm(), 1e-15);
}

TEST(So2Test, WrapAngleMapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(WrapAngle(0.5), 0.5);
  EXPECT_NEAR(WrapAngle(2 * std::numbers::pi + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(WrapAngle(-std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(Angle(Rotation2(1.2)), 1.2, 1e-15);
}

}  // namespace
}  // namespace bdpgo

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <bdpgo/core/costs.hpp>

#include "testing/testing.hpp"

namespace bdpgo {
namespace {

using testing::RandomPose;

Pose<3> RotationAboutZ(double angle) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  r.topLeftCorner<2, 2>() = Rotation2(angle);
  return Pose<3>(r, Eigen::Vector3d::Zero());
}

// A two-vertex graph with one edge, for hand-computed costs.
template <int D>
PoseGraph<D> OneEdgeGraph(const Pose<D>& measurement, const Information<D>& information) {
  PoseGraph<D> graph;
  EXPECT_TRUE(graph.AddVertex(KeyframeId(0, 0), Pose<D>()).ok());
  EXPECT_TRUE(graph.AddVertex(KeyframeId(0, 1), Pose<D>()).ok());
  Edge<D> edge;
  edge.from = 0;
  edge.to = 1;
  edge.measurement = measurement;
  edge.information = information;
  EXPECT_TRUE(graph.AddEdge(edge).ok());
  return graph;
}

TEST(SeSyncWeightTest, IsotropicInformationGivesTheDocumentedWeights) {
  // solvers.md §7.3: Ω = diag(ω_t I, ω_R I) gives τ = ω_t and κ = ω_R / 2 in 3D.
  Information<3> info = Information<3>::Zero();
  info.diagonal() << 4, 4, 4, 10, 10, 10;
  const ChordalWeight w = SeSyncWeight<3>(info);
  EXPECT_DOUBLE_EQ(w.tau, 4.0);
  EXPECT_DOUBLE_EQ(w.kappa, 5.0);
  // Unit information: κ = 0.5, τ = 1.
  const ChordalWeight unit = SeSyncWeight<3>(Information<3>::Identity());
  EXPECT_DOUBLE_EQ(unit.kappa, 0.5);
  EXPECT_DOUBLE_EQ(unit.tau, 1.0);
}

TEST(SeSyncWeightTest, PlanarWeightsUseTheAngleInformationDirectly) {
  Information<2> info = Information<2>::Zero();
  info.diagonal() << 2, 8, 30;  // tr(Ω_tt⁻¹) = 0.625, so τ = 2 / 0.625
  const ChordalWeight w = SeSyncWeight<2>(info);
  EXPECT_DOUBLE_EQ(w.tau, 3.2);
  EXPECT_DOUBLE_EQ(w.kappa, 30.0);
}

TEST(ChordalCostTest, ThirtyDegreeRotationErrorMatchesTheClosedForm) {
  // solvers.md §7.2: ‖R_i R̃ − R_j‖²_F = 4(1 − cos θ) = 0.5359 for θ = 30°.
  const PoseGraph<3> graph =
      OneEdgeGraph<3>(RotationAboutZ(std::numbers::pi / 6), Information<3>::Identity());
  const std::vector<Pose<3>> poses = graph.Poses();
  const double unit = ChordalCost<3>(graph, poses, ChordalWeighting::kUnit);
  EXPECT_NEAR(unit, 4.0 * (1.0 - std::cos(std::numbers::pi / 6)), 1e-12);
  EXPECT_NEAR(unit, 0.5359, 1e-4);
  // SE-Sync weights for unit information have κ = ½.
  EXPECT_NEAR(ChordalCost<3>(graph, poses, ChordalWeighting::kSeSync), 0.5 * unit, 1e-12);
}

TEST(ChordalCostTest, TranslationTermIsRotatedIntoTheWorldFrame) {
  const Pose<2> measurement(Rotation2(0.0), Eigen::Vector2d(1.0, 0.0));
  PoseGraph<2> graph = OneEdgeGraph<2>(measurement, Information<2>::Identity());
  graph.SetPose(0, Pose<2>(Rotation2(std::numbers::pi / 2), Eigen::Vector2d::Zero()));
  graph.SetPose(1, Pose<2>(Rotation2(std::numbers::pi / 2), Eigen::Vector2d(0.0, 1.0)));
  // Pose 1 is exactly one metre ahead of pose 0, which faces +y: zero cost.
  EXPECT_NEAR(ChordalCost<2>(graph, graph.Poses(), ChordalWeighting::kUnit), 0.0, 1e-24);
  graph.SetPose(1, Pose<2>(Rotation2(std::numbers::pi / 2), Eigen::Vector2d(1.0, 0.0)));
  // Off by (1, −1): squared distance 2.
  EXPECT_NEAR(ChordalCost<2>(graph, graph.Poses(), ChordalWeighting::kUnit), 2.0, 1e-12);
}

template <typename T>
class ChordalResidualTest : public ::testing::Test {};
using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(ChordalResidualTest, Dimensions);

// The chordal perturbation: R ← R·Exp(δθ), t ← t + δt with δ = [δt; δθ].
template <int D>
Pose<D> ChordalPerturb(const Pose<D>& pose, const Tangent<D>& delta) {
  Tangent<D> rotation_only = Tangent<D>::Zero();
  rotation_only.template tail<kRotationDim<D>>() = delta.template tail<kRotationDim<D>>();
  return Pose<D>((pose * Exp<D>(rotation_only)).rotation(),
                 pose.translation() + delta.template head<D>());
}

// A random edge with its residual and Jacobians (ChordalResidual).
template <int D>
struct RandomEdge {
  Pose<D> pi, pj, m;
  ChordalResidualVector<D> r;
  ChordalJacobian<D> ji, jj;
};

// Calls check(edge) for ten random edges.
template <int D, typename Check>
void ForRandomEdges(std::uint64_t seed, const ChordalWeight& weight, Check check) {
  Rng rng(seed);
  for (int trial = 0; trial < 10; ++trial) {
    RandomEdge<D> e;
    e.pi = RandomPose<D>(&rng);
    e.pj = RandomPose<D>(&rng);
    e.m = RandomPose<D>(&rng);
    e.r = ChordalResidual<D>(e.pi, e.pj, e.m, weight, &e.ji, &e.jj);
    check(e);
  }
}

TYPED_TEST(ChordalResidualTest, JacobiansMatchNumericalDifferentiation) {
  constexpr int D = TypeParam::value;
  const ChordalWeight weight{2.5, 0.7};
  ForRandomEdges<D>(11, weight, [&](const RandomEdge<D>& e) {
    const auto& [pi, pj, m, r, ji, jj] = e;
    constexpr double h = 1e-6;
    for (int k = 0; k < kTangentDim<D>; ++k) {
      const Tangent<D> step = h * Tangent<D>::Unit(k);
      const ChordalResidualVector<D> di =
          (ChordalResidual<D>(ChordalPerturb(pi, step), pj, m, weight) -
           ChordalResidual<D>(ChordalPerturb(pi, Tangent<D>(-step)), pj, m, weight)) /
          (2 * h);
      const ChordalResidualVector<D> dj =
          (ChordalResidual<D>(pi, ChordalPerturb(pj, step), m, weight) -
           ChordalResidual<D>(pi, ChordalPerturb(pj, Tangent<D>(-step)), m, weight)) /
          (2 * h);
      EXPECT_LT((ji.col(k) - di).cwiseAbs().maxCoeff(), 1e-6) << "d/d pose i, column " << k;
      EXPECT_LT((jj.col(k) - dj).cwiseAbs().maxCoeff(), 1e-6) << "d/d pose j, column " << k;
    }
  });
}

TYPED_TEST(ChordalResidualTest, NormalEquationsAreTheJacobiansProducts) {
  constexpr int D = TypeParam::value;
  const ChordalWeight weight{2.5, 0.7};
  ForRandomEdges<D>(13, weight, [&](const RandomEdge<D>& e) {
    const auto& [pi, pj, m, r, ji, jj] = e;
    const ChordalNormalTerms<D> terms = ChordalNormalEquations<D>(pi, pj, m, weight);
    constexpr double kTolerance = 1e-12;
    EXPECT_LT((terms.hessian_ii - ji.transpose() * ji).cwiseAbs().maxCoeff(), kTolerance);
    EXPECT_LT((terms.hessian_jj - jj.transpose() * jj).cwiseAbs().maxCoeff(), kTolerance);
    EXPECT_LT((terms.hessian_ij - ji.transpose() * jj).cwiseAbs().maxCoeff(), kTolerance);
    EXPECT_LT((terms.gradient_i - ji.transpose() * r).cwiseAbs().maxCoeff(), kTolerance);
    EXPECT_LT((terms.gradient_j - jj.transpose() * r).cwiseAbs().maxCoeff(), kTolerance);
  });
}

TYPED_TEST(ChordalResidualTest, SquaredNormIsTheWeightedEdgeCost) {
  constexpr int D = TypeParam::value;
  Rng rng(12);
  const Pose<D> pi = RandomPose<D>(&rng);
  const Pose<D> pj = RandomPose<D>(&rng);
  const Pose<D> m = RandomPose<D>(&rng);
  const ChordalWeight weight{3.0, 0.5};
  const double expected =
      weight.kappa * (pi.rotation() * m.rotation() - pj.rotation()).squaredNorm() +
      weight.tau *
          (pj.translation() - pi.translation() - pi.rotation() * m.translation()).squaredNorm();
  EXPECT_NEAR(ChordalResidual<D>(pi, pj, m, weight).squaredNorm(), expected, 1e-10);
}

TEST(Chi2CostTest, IsZeroForConsistentPosesAndWeightedOtherwise) {
  Information<3> info = Information<3>::Zero();
  info.diagonal() << 1, 2, 3, 4, 5, 6;
  const Pose<3> measurement(So3Exp(Eigen::Vector3d(0.1, -0.2, 0.3)), Eigen::Vector3d(1, 2, 3));
  PoseGraph<3> graph = OneEdgeGraph<3>(measurement, info);
  graph.SetPose(1, measurement);
  EXPECT_NEAR(Chi2Cost<3>(graph, graph.Poses()), 0.0, 1e-20);
  // Translation off by 0.5 along y in the frame of the measurement: χ² = 2 · 0.25.
  graph.SetPose(1, measurement * Pose<3>(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0.5, 0)));
  EXPECT_NEAR(Chi2Cost<3>(graph, graph.Poses()), 0.5, 1e-12);
  // A rotation error of 0.2 rad about z: the geodesic error, weighted by Ω_zz = 6.
  graph.SetPose(1, measurement * RotationAboutZ(0.2));
  EXPECT_NEAR(Chi2Cost<3>(graph, graph.Poses()), 6 * 0.04, 1e-12);
}

TEST(Chi2CostTest, PlanarAngleErrorIsWrapped) {
  Information<2> info = Information<2>::Identity();
  const Pose<2> measurement(Rotation2(3.0), Eigen::Vector2d::Zero());
  PoseGraph<2> graph = OneEdgeGraph<2>(measurement, info);
  graph.SetPose(1, Pose<2>(Rotation2(-3.0), Eigen::Vector2d::Zero()));
  // −3 − 3 = −6 rad is 2π − 6 ≈ 0.283 rad away.
  const double error = 2 * std::numbers::pi - 6.0;
  EXPECT_NEAR(Chi2Cost<2>(graph, graph.Poses()), error * error, 1e-12);
}

}  // namespace
}  // namespace bdpgo

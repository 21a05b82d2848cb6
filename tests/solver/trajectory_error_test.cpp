#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <bdpgo/solver/trajectory_error.hpp>

#include "testing/testing.hpp"

namespace bdpgo::solver {
namespace {

TEST(TrajectoryErrorTest, IsZeroUpToTheGaugeOfTheFirstPose) {
  Rng rng(1);
  std::vector<Pose<3>> truth;
  for (int k = 0; k < 20; ++k) truth.push_back(testing::RandomPose<3>(&rng));
  const Pose<3> gauge = testing::RandomPose<3>(&rng);
  std::vector<Pose<3>> estimate;
  for (const Pose<3>& p : truth) estimate.push_back(gauge * p);
  const TrajectoryError e = testing::ValueOrDie(ComputeTrajectoryError<3>(estimate, truth));
  EXPECT_NEAR(e.translation_rmse, 0.0, 1e-12);
  EXPECT_NEAR(e.rotation_rmse_deg, 0.0, 1e-6);
}

TEST(TrajectoryErrorTest, OneDisplacedPoseGivesTheRootMeanSquare) {
  std::vector<Pose<2>> truth(4);
  std::vector<Pose<2>> estimate(4);
  estimate[2] = Pose<2>(Rotation2(std::numbers::pi / 18), Eigen::Vector2d(2, 0));  // 10°, 2 m
  const TrajectoryError e = testing::ValueOrDie(ComputeTrajectoryError<2>(estimate, truth));
  EXPECT_NEAR(e.translation_rmse, 1.0, 1e-12);  // √(4 / 4)
  EXPECT_NEAR(e.rotation_rmse_deg, 5.0, 1e-9);  // √(100 / 4)
}

TEST(TrajectoryErrorTest, MismatchedSizesAreAnError) {
  std::vector<Pose<2>> a(3);
  std::vector<Pose<2>> b(4);
  EXPECT_FALSE(ComputeTrajectoryError<2>(a, b).ok());
  EXPECT_FALSE(ComputeTrajectoryError<2>({}, {}).ok());
}

}  // namespace
}  // namespace bdpgo::solver

#include "testing/testing.hpp"

#include <algorithm>

#include <Eigen/Geometry>

namespace bdpgo::testing {

std::filesystem::path TestDataPath(const std::string& name) {
  return std::filesystem::path(BDPGO_TEST_DATA_DIR) / name;
}

std::optional<std::filesystem::path> SharedDatasetsDir() {
  const std::filesystem::path dir(BDPGO_SHARED_DATASETS_DIR);
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec)) return dir;
  return std::nullopt;
}

template <>
Pose<2> RandomPose<2>(Rng* rng) {
  return Pose<2>(Rotation2(rng->Uniform(-3.1, 3.1)),
                 Eigen::Vector2d(rng->Uniform(-5, 5), rng->Uniform(-5, 5)));
}

template <>
Pose<3> RandomPose<3>(Rng* rng) {
  Eigen::Quaterniond q(rng->Normal(), rng->Normal(), rng->Normal(), rng->Normal());
  return Pose<3>(q.normalized().toRotationMatrix(),
                 Eigen::Vector3d(rng->Uniform(-5, 5), rng->Uniform(-5, 5), rng->Uniform(-5, 5)));
}

template <int D>
::testing::AssertionResult PosesNear(std::span<const Pose<D>> actual,
                                     std::span<const Pose<D>> expected,
                                     double tolerance) {
  if (actual.size() != expected.size()) {
    return ::testing::AssertionFailure() << actual.size() << " poses, expected " << expected.size();
  }
  for (std::size_t k = 0; k < actual.size(); ++k) {
    if (!IsApprox(actual[k], expected[k], tolerance)) {
      return ::testing::AssertionFailure()
             << "pose " << k << " differs by more than " << tolerance << ":\n  rotation\n"
             << actual[k].rotation() << "\n  expected\n"
             << expected[k].rotation() << "\n  translation " << actual[k].translation().transpose()
             << "\n  expected " << expected[k].translation().transpose();
    }
  }
  return ::testing::AssertionSuccess();
}

template ::testing::AssertionResult PosesNear<2>(std::span<const Pose<2>>,
                                                 std::span<const Pose<2>>,
                                                 double);
template ::testing::AssertionResult PosesNear<3>(std::span<const Pose<3>>,
                                                 std::span<const Pose<3>>,
                                                 double);

}  // namespace bdpgo::testing

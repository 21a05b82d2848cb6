#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include <bdpgo/solver/trajectory_error.hpp>

namespace bdpgo::solver {
namespace {

template <int D>
double RotationAngle(const RotationMatrix<D>& r) {
  if constexpr (D == 2) {
    return std::abs(Angle(r));
  } else {
    return So3Log(r).norm();
  }
}

}  // namespace

template <int D>
Result<TrajectoryError> ComputeTrajectoryError(std::span<const Pose<D>> estimate,
                                               std::span<const Pose<D>> truth) {
  if (estimate.size() != truth.size() || estimate.empty()) {
    return Status::InvalidArgument(fmt::format(
        "the estimate has {} poses and the ground truth {}; they must match and be non-empty",
        estimate.size(),
        truth.size()));
  }
  const Pose<D> align = truth[0] * estimate[0].Inverse();
  double translation = 0.0;
  double rotation = 0.0;
  for (std::size_t k = 0; k < estimate.size(); ++k) {
    const Pose<D> aligned = align * estimate[k];
    translation += (aligned.translation() - truth[k].translation()).squaredNorm();
    const double angle = RotationAngle<D>(truth[k].rotation().transpose() * aligned.rotation());
    rotation += angle * angle;
  }
  const auto n = static_cast<double>(estimate.size());
  return TrajectoryError{std::sqrt(translation / n),
                         std::sqrt(rotation / n) * 180.0 / std::numbers::pi};
}

template Result<TrajectoryError> ComputeTrajectoryError<2>(std::span<const Pose<2>>,
                                                           std::span<const Pose<2>>);
template Result<TrajectoryError> ComputeTrajectoryError<3>(std::span<const Pose<3>>,
                                                           std::span<const Pose<3>>);

}  // namespace bdpgo::solver

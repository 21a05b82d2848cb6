// Absolute trajectory error of an estimate against ground truth, after aligning the first poses
// (the convention of the BDPGO evaluation scripts).
#pragma once

#include <span>

#include <bdpgo/core/pose.hpp>
#include <bdpgo/core/status.hpp>

namespace bdpgo::solver {

struct TrajectoryError {
  double translation_rmse = 0.0;   // metres
  double rotation_rmse_deg = 0.0;  // degrees
};

// Both spans are indexed alike and hold the same, non-zero number of poses.
template <int D>
Result<TrajectoryError> ComputeTrajectoryError(std::span<const Pose<D>> estimate,
                                               std::span<const Pose<D>> truth);

}  // namespace bdpgo::solver

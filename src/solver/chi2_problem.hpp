// Private to solver: the g2o χ² objective as a Ceres problem, with automatic differentiation.
// Parameters: (x, y, θ) per pose in 2D; translation and an Eigen-order unit quaternion in 3D.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <ceres/problem.h>

#include <bdpgo/core/pose_graph.hpp>

namespace bdpgo::solver::detail {

template <int D>
class Chi2Problem {
 public:
  // `start` holds one pose per vertex; anchors stay constant.
  Chi2Problem(const PoseGraph<D>& graph,
              const std::vector<Pose<D>>& start,
              const std::vector<bool>& anchors);
  Chi2Problem(const Chi2Problem&) = delete;
  Chi2Problem& operator=(const Chi2Problem&) = delete;

  ceres::Problem& problem() { return *problem_; }
  [[nodiscard]] std::vector<Pose<D>> Poses() const;

 private:
  // Per pose: [x, y, θ] in 2D; [x, y, z, qx, qy, qz, qw] in 3D.
  std::vector<std::array<double, D == 2 ? 3 : 7>> parameters_;
  std::unique_ptr<ceres::Problem> problem_;
};

template <>
Chi2Problem<2>::Chi2Problem(const PoseGraph<2>&, const std::vector<Pose<2>>&, const std::vector<bool>&);
template <>
Chi2Problem<3>::Chi2Problem(const PoseGraph<3>&, const std::vector<Pose<3>>&, const std::vector<bool>&);
template <>
std::vector<Pose<2>> Chi2Problem<2>::Poses() const;
template <>
std::vector<Pose<3>> Chi2Problem<3>::Poses() const;

}  // namespace bdpgo::solver::detail

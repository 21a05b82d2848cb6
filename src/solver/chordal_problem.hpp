// Private to solver: the chordal cost F (SE-Sync weights) as a Ceres problem with analytic
// Jacobians. Each pose is a translation block and a rotation-matrix block (column-major) on the
// manifold SO(D), updated as R ← R·Exp(δ); the residual is linear in both blocks.
#pragma once

#include <memory>
#include <vector>

#include <ceres/problem.h>

#include <bdpgo/core/pose_graph.hpp>

namespace bdpgo::solver::detail {

template <int D>
class ChordalProblem {
 public:
  ChordalProblem(const PoseGraph<D>& graph,
                 const std::vector<Pose<D>>& start,
                 const std::vector<bool>& anchors);
  ChordalProblem(const ChordalProblem&) = delete;
  ChordalProblem& operator=(const ChordalProblem&) = delete;

  ceres::Problem& problem() { return *problem_; }
  [[nodiscard]] std::vector<Pose<D>> Poses() const;

 private:
  std::vector<Vector<D>> translations_;
  std::vector<RotationMatrix<D>> rotations_;
  std::unique_ptr<ceres::Problem> problem_;
};

}  // namespace bdpgo::solver::detail

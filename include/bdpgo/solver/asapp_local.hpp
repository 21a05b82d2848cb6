// The local steps of one robot of ASAPP (asapp.hpp), for runners that are not in-process: the
// agent's DPGO session over a network. Each robot builds its own AsappLocal from the same graph
// and partition, takes gradient steps on its own poses whenever it likes, and exchanges its
// boundary values with the others, which may arrive late or not at all.
#pragma once

#include <memory>
#include <span>
#include <utility>
#include <vector>

#include <bdpgo/core/costs.hpp>
#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/core/status.hpp>

namespace bdpgo::solver {

// A pose of the rank-d relaxation: Y ∈ O(d), p ∈ ℝ^d.
template <int D>
struct AsappVariable {
  RotationMatrix<D> y = RotationMatrix<D>::Identity();
  Vector<D> p = Vector<D>::Zero();
};

// The step size every robot of a graph uses: `scale` / L, with L the Gershgorin bound on the
// Lipschitz constant of the gradient (0 for a graph without edges).
template <int D>
double AsappStepSize(const PoseGraph<D>& graph, ChordalWeighting weighting, double scale);

namespace detail {
template <int D>
class AsappRobot;
}

template <int D>
class AsappLocal {
 public:
  // Starts every pose (own and borrowed copies) from `initial`, one per vertex of `graph`. The
  // graph must outlive this. Fails if the partition does not match the graph.
  static Result<AsappLocal> Create(const PoseGraph<D>& graph,
                                   std::span<const RobotId> owner,
                                   std::size_t num_robots,
                                   RobotId robot,
                                   ChordalWeighting weighting,
                                   std::span<const Pose<D>> initial);
  AsappLocal(AsappLocal&&) noexcept;
  AsappLocal& operator=(AsappLocal&&) noexcept;
  ~AsappLocal();

  // One gradient step of size γ on every own pose, from the current copies.
  void Step(double step_size);
  // The own poses some other robot borrows, with their current values: what to send.
  [[nodiscard]] std::vector<std::pair<VertexIndex, AsappVariable<D>>> BoundaryValues() const;
  // Overwrites the copy of a borrowed pose; vertices this robot does not borrow are ignored.
  void Receive(VertexIndex v, const AsappVariable<D>& value);
  // The own poses rounded to SE(d), as (vertex, pose).
  [[nodiscard]] std::vector<std::pair<VertexIndex, Pose<D>>> OwnPoses() const;

 private:
  struct State;
  explicit AsappLocal(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace bdpgo::solver

// The local steps of one robot of DGS (dgs.hpp), for runners that are not in-process: the agent's
// DPGO session over a network. Every robot builds its own DgsLocal from the same graph and
// partition; it holds its copies of the values the robots exchange, steps its own blocks (the
// connected components of its part, one after another) and tells which of its values the others
// read. The runner moves the values between robots and decides when each robot steps.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include <bdpgo/core/costs.hpp>
#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/core/status.hpp>

namespace bdpgo::solver {

template <int D>
using RotationCopy = Eigen::Matrix<double, D, D>;  // a relaxed rotation (stage 1), transposed

// What one step of a robot did.
struct DgsStep {
  double change = 0.0;      // ‖x_new − x_old‖ over the blocks that stepped
  std::size_t waiting = 0;  // own blocks that nothing fresh ties down yet (flagged init.)
};

template <int D>
class DgsLocal {
 public:
  // `graph` (which must outlive this) holds the starting poses; `owner` the robot of every vertex
  // (< num_robots). Fails if the partition does not match the graph.
  static Result<DgsLocal> Create(const PoseGraph<D>& graph,
                                 std::span<const RobotId> owner,
                                 std::size_t num_robots,
                                 RobotId robot,
                                 ChordalWeighting weighting);
  DgsLocal(DgsLocal&&) noexcept;
  DgsLocal& operator=(DgsLocal&&) noexcept;
  ~DgsLocal();

  [[nodiscard]] RobotId robot() const;
  // Robots owning a pose this robot borrows, ascending.
  [[nodiscard]] const std::vector<RobotId>& neighbours() const;
  // Own vertices some other robot borrows: the values this robot sends, ascending.
  [[nodiscard]] const std::vector<VertexIndex>& boundary() const;
  // Vertices owned by another robot that this robot borrows, ascending.
  [[nodiscard]] const std::vector<VertexIndex>& borrowed() const;

  // Flagged initialization: in each stage a separator counts only once the block on its other
  // side has stepped in that stage, which the robot learns from the values it is sent; a block
  // that nothing fresh ties down yet waits. Without it every separator counts from the start.

  // --- Stage 1: the relaxed rotations ---
  void BeginRotationStage();
  // Steps every own block that can step, one after another. Fails if a block is singular with
  // every separator counted.
  Result<DgsStep> RotationStep(bool flagged, double relaxation);
  [[nodiscard]] const RotationCopy<D>& rotation(VertexIndex v) const;
  // A fresh value of a borrowed pose in this stage.
  void SetBorrowedRotation(VertexIndex v, const RotationCopy<D>& value);
  // The boundary vertices whose blocks have stepped in this stage: the values worth sending.
  [[nodiscard]] std::vector<VertexIndex> FreshBoundary() const;

  // --- Between the stages: each robot projects its rotations; the others read them ---
  void ProjectRotations();
  // Current pose estimates (own: this robot's; borrowed: the last copies set).
  [[nodiscard]] const Pose<D>& pose(VertexIndex v) const;
  void SetBorrowedPose(VertexIndex v, const Pose<D>& value);

  // --- Stage 2: one Gauss–Newton step on the poses, linearized at the current estimates ---
  void BeginPoseStage();
  Result<DgsStep> PoseStep(bool flagged, double relaxation);
  [[nodiscard]] const Tangent<D>& increment(VertexIndex v) const;
  void SetBorrowedIncrement(VertexIndex v, const Tangent<D>& value);
  // Moves the own poses by their increments; pose() then gives the result.
  void Retract();

 private:
  struct State;
  explicit DgsLocal(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace bdpgo::solver

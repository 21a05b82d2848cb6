// DGS, the two-stage distributed Gauss–Seidel of Choudhary et al. (solvers.md §2):
//  1. the chordal relaxation of the rotations, solved robot by robot, then projected to SO(d);
//  2. one Gauss–Newton step on the chordal pose cost, linearized at those rotations, solved the
//     same way.
// Each robot solves its block exactly with the latest copies of its neighbours' values; the
// robots' blocks (the connected components of their parts) take turns in an order grown from the
// block holding the gauge anchor (each next block the one with the most poses bordering those
// already ordered). With flagged initialization a
// robot ignores, in the first sweep of a stage, the separators to robots that have not updated in
// that stage yet. The gauge is held by GaugeAnchors (FIX-ed vertices, or the first vertex of each
// connected component), which keep their poses; with one robot DGS is the centralized two-stage
// solution.
//
// Robots run in-process, one after another; each records the CPU time of its own steps, and the
// Summary reports the time a swarm computing in parallel would take (solver/round_timer.hpp).
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include <bdpgo/core/costs.hpp>
#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/solver/summary.hpp>

namespace bdpgo::solver {

enum class DgsUpdate {
  kGaussSeidel,  // a robot's new values are seen by the robots after it in the same sweep
  kJacobi,       // all robots' new values are published at the end of the sweep
};
const char* ToString(DgsUpdate update);
bool FromString(std::string_view name, DgsUpdate* update);

struct DgsOptions {
  int max_iterations = 100;         // sweeps per stage, ≥ 1
  double rotation_threshold = 0.1;  // stage 1 stops when every robot changed by at most this
  double pose_threshold = 0.1;      // the same for stage 2 (‖Δx‖₂ over a robot's unknowns)
  DgsUpdate update = DgsUpdate::kGaussSeidel;
  double relaxation = 1.0;  // γ in (0, 2): x ← (1 − γ)·x + γ·x_new (SOR / JOR when ≠ 1)
  bool flagged_initialization = true;
  // Each connected component of a robot's part takes its own turn (the default), or each robot
  // solves its whole part at once, as distributed-mapper does. The local matrix is block-diagonal
  // over the components either way; what changes is when each is solved: whole parts can leave a
  // component tied to nothing in a first sweep (a singular system, reported as an error) and
  // converge slowly where a component hangs on a robot later in the order.
  bool robot_blocks = false;
  // Before every sweep after a stage's first, move each block by the few unknowns of its own
  // that lower the stage's cost most (a coarse correction over the blocks, solved by every
  // robot): its relaxed rotations by a right factor in stage 1 (solver/coarse_rotation.hpp), its
  // increments by a translation in stage 2 and its translations by one in the translation stage
  // (solver/coarse_translation.hpp). Not the paper's DGS; the same solution in fewer sweeps where
  // the parts cut the robots' trajectories. Costs D² values per block and sweep in stage 1, D in
  // the others.
  bool coarse_correction = false;
  // Between the two stages, solve for the translations at the projected rotations (a linear
  // least-squares problem, by the same block Gauss–Seidel, flagged), and start stage 2 from them
  // with every separator active, so that every robot factors stage 2's matrix once. Stage 2's
  // solution does not depend on the translations it starts from (the chordal cost is affine in
  // them), so the fixed point is the same; the start is closer. Not the paper's DGS.
  bool translation_stage = false;
  // Unit weights, as the paper's DGS; kSeSync weighs each edge by its information.
  ChordalWeighting weighting = ChordalWeighting::kUnit;
  // Runs of the solve, ≥ 1, to time it by. DGS in-process is deterministic: every run does the
  // same work and gives the same result, and the statistics take, robot by robot and round by
  // round, the median of the runs' times (TakeMedianStepTimes). On a shared machine a step of a
  // few microseconds measures up to 1.5× its length when an interrupt or another process falls
  // into it, and the one robot it hits sets the round's length and the utilization's maximum.
  // A benchmark's setting; 1 for a swarm that wants the solution.
  int timing_repeats = 1;
  // More runs for a short solve: as many as fit in this much wall time at the first run's
  // length, up to kMaxTimingRuns in all (0: timing_repeats alone). A short solve's steps are a
  // few microseconds, where an interruption weighs most; a long one's runs agree already. On the
  // protocol, 9 runs in place of 3 raised Intel's utilization from 91.3 to 92.1 % and Manhattan's
  // from 93.7 to 94.4, and Cubicle's by 0.1 point and Sphere's by none (docs/solvers.md).
  double timing_budget_s = 0.0;
  static constexpr int kMaxTimingRuns = 15;
  [[nodiscard]] Status Validate() const;
};

template <int D>
struct DgsResult {
  std::vector<Pose<D>> poses;                       // by dense index
  std::vector<RotationMatrix<D>> stage1_rotations;  // stage 1's projected rotations
  Summary summary;                                  // solver "dgs"; time_s is the critical path
};

// Solves `graph` from its current poses with the vertices distributed as `owner` says (one robot
// per vertex, < num_robots). Fails if the options or the partition are invalid, or if a robot's
// local system is singular (with robot_blocks, a part that is not internally connected: see
// ConnectParts), naming the robot and a pose.
template <int D>
Result<DgsResult<D>> SolveDgs(const PoseGraph<D>& graph,
                              std::span<const RobotId> owner,
                              std::size_t num_robots,
                              const DgsOptions& options = {});

}  // namespace bdpgo::solver

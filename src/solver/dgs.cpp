#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/core/enum_names.hpp>
#include <bdpgo/solver/chordal_initialization.hpp>
#include <bdpgo/solver/dgs.hpp>
#include <bdpgo/solver/robot_problem.hpp>
#include <bdpgo/solver/round_timer.hpp>

#include "solver/dgs_robot.hpp"

namespace bdpgo::solver {
namespace {

constexpr EnumNames<DgsUpdate, 2> kUpdateNames = {{
    {DgsUpdate::kGaussSeidel, "gauss-seidel"},
    {DgsUpdate::kJacobi, "jacobi"},
}};

// 32 bytes per pose value sent (an int32 id and 7 float32), as in the paper's scripts.
constexpr std::size_t kBytesPerPose = 32;

// The robots in the order they take turns (solvers.md §2.2, orderRobots): from the robot of the
// first anchor, repeatedly every robot with poses bordering the ordered ones, the most bordering
// first; a robot no ordered robot reaches starts again from its own anchor or id.
std::vector<RobotId> TurnOrder(const std::vector<RobotProblem>& problems,
                               std::span<const RobotId> owner,
                               const std::vector<bool>& anchors) {
  const std::size_t n = problems.size();
  std::vector<bool> has_anchor(n, false);
  for (VertexIndex v = 0; v < anchors.size(); ++v) {
    if (anchors[v]) has_anchor[owner[v]] = true;
  }
  std::vector<bool> ordered(n, false);
  std::vector<RobotId> order;
  const auto append = [&](RobotId r) {
    ordered[r] = true;
    order.push_back(r);
  };
  const auto remaining = [&](RobotId r) { return !ordered[r] && !problems[r].own.empty(); };
  while (true) {
    std::vector<std::pair<std::size_t, RobotId>> bordering;  // (−count, robot) sorts as wanted
    for (RobotId r = 0; r < n; ++r) {
      if (!remaining(r)) continue;
      std::size_t count = 0;
      for (VertexIndex v : problems[r].borrowed) count += ordered[owner[v]] ? 1 : 0;
      if (count > 0) bordering.emplace_back(count, r);
    }
    if (!bordering.empty()) {
      std::sort(bordering.begin(), bordering.end(), [](const auto& a, const auto& b) {
        return a.first != b.first ? a.first > b.first : a.second < b.second;
      });
      for (const auto& [count, r] : bordering) append(r);
      continue;
    }
    constexpr RobotId kNone = std::numeric_limits<RobotId>::max();
    RobotId start = kNone;
    for (RobotId r = 0; r < n && start == kNone; ++r) {
      if (remaining(r) && has_anchor[r]) start = r;
    }
    for (RobotId r = 0; r < n && start == kNone; ++r) {
      if (remaining(r)) start = r;
    }
    if (start == kNone) return order;
    append(start);
  }
}

// One DGS solve: the robots, the copies they share, and the clock of the rounds.
template <int D>
class DgsRun {
 public:
  DgsRun(const PoseGraph<D>& graph,
         std::span<const RobotId> owner,
         std::vector<RobotProblem> problems,
         const DgsOptions& options)
      : graph_(graph),
        owner_(owner),
        problems_(std::move(problems)),
        anchors_(GaugeAnchors(graph)),
        options_(options),
        timer_(problems_.size()) {
    for (const RobotProblem& p : problems_) {
      if (!p.own.empty()) robots_.emplace_back(graph, p, owner, anchors_, options.weighting);
    }
    const std::vector<RobotId> order = TurnOrder(problems_, owner, anchors_);
    for (RobotId r : order) {
      for (std::size_t k = 0; k < robots_.size(); ++k) {
        if (robots_[k].robot() == r) turns_.push_back(k);
      }
    }
    poses_.reserve(graph.num_vertices());
    for (VertexIndex v = 0; v < graph.num_vertices(); ++v) poses_.push_back(graph.vertex(v).pose);
  }

  Status Run(DistributedStatistics* statistics, bool* converged) {
    bool rotations_converged = false;
    bool poses_converged = false;
    BDPGO_RETURN_IF_ERROR(RunRotationStage(&statistics->rotation_iterations, &rotations_converged));
    ExchangeProjectedRotations();
    BDPGO_RETURN_IF_ERROR(RunPoseStage(&statistics->pose_iterations, &poses_converged));
    *converged = rotations_converged && poses_converged;
    statistics->robots = robots_.size();
    statistics->critical_path_s = timer_.critical_path_s();
    for (const auto& robot : robots_) {
      statistics->robot_time_s.push_back(timer_.robot_time_s()[robot.robot()]);
      // Every robot solves once per sweep.
      statistics->robot_iterations.push_back(statistics->rotation_iterations +
                                             statistics->pose_iterations);
    }
    statistics->comm_bytes = bytes_;
    for (const RobotProblem& p : problems_) statistics->additional_edges += p.additional_edges;
    return Status::Ok();
  }

  [[nodiscard]] const std::vector<Pose<D>>& poses() const { return poses_; }
  [[nodiscard]] int loose_robots() const { return loose_robots_; }
  [[nodiscard]] const std::vector<RotationMatrix<D>>& stage1_rotations() const {
    return stage1_rotations_;
  }

 private:
  // Each robot does `work` once, timed, in one round.
  template <typename Work>
  void Round(Work work) {
    timer_.BeginRound();
    for (std::size_t k : turns_) {
      const ThreadCpuStopwatch watch;
      work(robots_[k]);
      timer_.Record(robots_[k].robot(), watch.ElapsedSeconds());
    }
    timer_.EndRound();
  }

  // Sweeps of one stage: `step(robot, updated)` solves a robot's block and returns its change,
  // `publish(robot)` makes its values visible to the others.
  template <typename Step, typename Publish>
  Status Sweeps(double threshold, int* iterations, bool* converged, Step step, Publish publish) {
    std::vector<bool> updated(problems_.size(), !options_.flagged_initialization);
    const std::vector<bool> everyone(problems_.size(), true);
    const bool gauss_seidel = options_.update == DgsUpdate::kGaussSeidel;
    Status failure = Status::Ok();
    for (int sweep = 0; sweep < options_.max_iterations; ++sweep) {
      double largest_change = 0.0;
      Round([&](detail::DgsRobot<D>& robot) {
        if (!failure.ok()) return;
        // A robot that the updated neighbours alone do not tie down reads every neighbour's
        // copy, initial values included (unless the flagging is strict: then it fails below).
        const bool loose = sweep == 0 && options_.flagged_initialization &&
                           !options_.strict_flagged_initialization && !robot.TiedDown(updated);
        if (loose) ++loose_robots_;
        const std::vector<bool>& active = loose ? everyone : updated;
        bytes_ += kBytesPerPose * robot.ActiveBorrowed(active);
        Result<double> change = step(robot, active);
        if (!change.ok()) {
          failure = change.status();
          return;
        }
        if (!std::isfinite(*change)) {
          failure = Status::FailedPrecondition(fmt::format(
              "robot {}: DGS diverged in sweep {} (Jacobi and over-relaxed updates can; "
              "Gauss-Seidel with relaxation 1 cannot)",
              robot.robot(),
              sweep));
          return;
        }
        largest_change = std::max(largest_change, *change);
        if (gauss_seidel) publish(robot);
        updated[robot.robot()] = true;
      });
      BDPGO_RETURN_IF_ERROR(failure);
      if (!gauss_seidel) {
        for (const auto& robot : robots_) publish(robot);
      }
      *iterations = sweep + 1;
      if (sweep >= 1 && largest_change <= threshold) {
        *converged = true;
        return Status::Ok();
      }
    }
    *converged = false;
    return Status::Ok();
  }

  Status RunRotationStage(int* iterations, bool* converged) {
    rotations_.resize(graph_.num_vertices());
    for (VertexIndex v = 0; v < graph_.num_vertices(); ++v)
      rotations_[v] = poses_[v].rotation().transpose();
    Round([&](detail::DgsRobot<D>& robot) { robot.BeginRotationStage(poses_); });
    return Sweeps(
        options_.rotation_threshold,
        iterations,
        converged,
        [&](detail::DgsRobot<D>& robot, const std::vector<bool>& updated) {
          return robot.RotationStep(updated, rotations_, options_.relaxation);
        },
        [&](const detail::DgsRobot<D>& robot) { robot.PublishRotations(rotations_); });
  }

  // Every robot projects its rotations, then reads its neighbours' projected ones, so both sides
  // of a separator linearize at the same point (solvers.md §6).
  void ExchangeProjectedRotations() {
    Round([&](detail::DgsRobot<D>& robot) { robot.ProjectRotations(poses_); });
    for (const Pose<D>& pose : poses_) stage1_rotations_.push_back(pose.rotation());
    const std::vector<bool> everyone(problems_.size(), true);
    for (const auto& robot : robots_) bytes_ += kBytesPerPose * robot.ActiveBorrowed(everyone);
  }

  Status RunPoseStage(int* iterations, bool* converged) {
    increments_.assign(graph_.num_vertices(), Tangent<D>::Zero());
    Round([&](detail::DgsRobot<D>& robot) { robot.BeginPoseStage(poses_); });
    BDPGO_RETURN_IF_ERROR(Sweeps(
        options_.pose_threshold,
        iterations,
        converged,
        [&](detail::DgsRobot<D>& robot, const std::vector<bool>& updated) {
          return robot.PoseStep(updated, increments_, options_.relaxation);
        },
        [&](const detail::DgsRobot<D>& robot) { robot.PublishIncrements(increments_); }));
    const std::vector<Pose<D>> linearization = poses_;
    Round([&](detail::DgsRobot<D>& robot) { robot.Retract(linearization, poses_); });
    return Status::Ok();
  }

  const PoseGraph<D>& graph_;
  std::span<const RobotId> owner_;
  std::vector<RobotProblem> problems_;
  std::vector<bool> anchors_;
  DgsOptions options_;
  std::vector<detail::DgsRobot<D>> robots_;
  std::vector<std::size_t> turns_;  // robots_ positions, in turn order
  RoundTimer timer_;
  std::vector<Pose<D>> poses_;  // the estimate: stage 2's linearization point, then the result
  std::vector<detail::RotationBlock<D>> rotations_;  // stage 1 copies, transposed
  std::vector<Tangent<D>> increments_;               // stage 2 copies
  std::vector<RotationMatrix<D>> stage1_rotations_;
  std::size_t bytes_ = 0;
  int loose_robots_ = 0;  // first sweeps in which flagged initialization could not be kept
};

}  // namespace

const char* ToString(DgsUpdate update) { return NameOf(kUpdateNames, update); }
bool FromString(std::string_view name, DgsUpdate* update) {
  return ValueOf(kUpdateNames, name, update);
}

Status DgsOptions::Validate() const {
  if (max_iterations < 1) {
    return Status::InvalidArgument(
        fmt::format("dgs max_iterations = {} must be at least 1", max_iterations));
  }
  if (!(rotation_threshold >= 0.0) || !(pose_threshold >= 0.0)) {
    return Status::InvalidArgument("dgs change thresholds must be >= 0");
  }
  if (!(relaxation > 0.0 && relaxation < 2.0)) {
    return Status::InvalidArgument(
        fmt::format("dgs relaxation = {:g} must be in (0, 2)", relaxation));
  }
  return Status::Ok();
}

template <int D>
Result<DgsResult<D>> SolveDgs(const PoseGraph<D>& graph,
                              std::span<const RobotId> owner,
                              std::size_t num_robots,
                              const DgsOptions& options) {
  BDPGO_RETURN_IF_ERROR(options.Validate());
  Result<std::vector<RobotProblem>> problems = SplitIntoRobots(graph, owner, num_robots);
  if (!problems.ok()) return problems.status();
  DgsResult<D> result;
  Summary& summary = result.summary;
  summary.solver = "dgs";
  summary.cost = options.weighting == ChordalWeighting::kUnit ? "chordal_unit" : "chordal";
  summary.initialization = "file";
  std::vector<Pose<D>> initial;
  initial.reserve(graph.num_vertices());
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v) initial.push_back(graph.vertex(v).pose);
  summary.input = EvaluateCosts<D>(graph, initial);
  summary.initial = summary.input;
  DgsRun<D> run(graph, owner, std::move(*problems), options);
  bool converged = false;
  const Stopwatch wall;
  BDPGO_RETURN_IF_ERROR(run.Run(&summary.distributed, &converged));
  result.poses = run.poses();
  result.stage1_rotations = run.stage1_rotations();
  summary.final = EvaluateCosts<D>(graph, result.poses);
  summary.iterations =
      summary.distributed.rotation_iterations + summary.distributed.pose_iterations;
  summary.time_s = summary.distributed.critical_path_s;
  summary.termination = converged ? TerminationType::kConverged : TerminationType::kNoConvergence;
  summary.message = fmt::format(
      "{} rotation and {} pose sweeps over {} robots ({}); {} first sweeps read every "
      "neighbour; {:.3f} s of wall time in-process",
      summary.distributed.rotation_iterations,
      summary.distributed.pose_iterations,
      summary.distributed.robots,
      converged ? "both stages met their change thresholds" : "stopped at the sweep limit",
      run.loose_robots(),
      wall.ElapsedSeconds());
  return result;
}

template Result<DgsResult<2>> SolveDgs<2>(const PoseGraph<2>&,
                                          std::span<const RobotId>,
                                          std::size_t,
                                          const DgsOptions&);
template Result<DgsResult<3>> SolveDgs<3>(const PoseGraph<3>&,
                                          std::span<const RobotId>,
                                          std::size_t,
                                          const DgsOptions&);

}  // namespace bdpgo::solver

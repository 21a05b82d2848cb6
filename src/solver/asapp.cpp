#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include <fmt/format.h>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/core/enum_names.hpp>
#include <bdpgo/core/event_queue.hpp>
#include <bdpgo/core/split_cpu_timer.hpp>
#include <bdpgo/solver/asapp.hpp>
#include <bdpgo/solver/asapp_local.hpp>
#include <bdpgo/solver/chordal_initialization.hpp>
#include <bdpgo/solver/robot_problem.hpp>

#include "solver/asapp_robot.hpp"

namespace bdpgo::solver {
namespace {

constexpr EnumNames<StepTiming, 2> kTimingNames = {{
    {StepTiming::kMeasured, "measured"},
    {StepTiming::kModelled, "modelled"},
}};

constexpr std::size_t kBytesPerPose = 32;

// The rank-d variables rounded to SE(d), then moved rigidly so that `anchor` is back at
// `anchor_pose` (the cost does not see the gauge; the user's frame does).
template <int D>
std::vector<Pose<D>> Round(const std::vector<detail::Variable<D>>& values,
                           VertexIndex anchor,
                           const Pose<D>& anchor_pose) {
  std::vector<Pose<D>> poses;
  poses.reserve(values.size());
  for (const detail::Variable<D>& v : values) poses.emplace_back(ProjectToRotation<D>(v.y), v.p);
  if (poses.empty()) return poses;
  const Pose<D> correction = anchor_pose * poses[anchor].Inverse();
  for (Pose<D>& pose : poses) pose = correction * pose;
  return poses;
}

// The asynchronous run: robots as event loops, messages with latency.
template <int D>
class AsappRun {
 public:
  AsappRun(const PoseGraph<D>& graph,
           std::span<const RobotId> owner,
           std::vector<RobotProblem> problems,
           std::span<const Pose<D>> start,
           const AsappOptions& options,
           double step_size)
      : problems_(std::move(problems)), options_(options), step_size_(step_size) {
    for (const RobotProblem& p : problems_) {
      if (!p.own.empty()) robots_.emplace_back(graph, p, owner, options.weighting, start);
    }
    position_.assign(problems_.size(), -1);
    for (std::size_t k = 0; k < robots_.size(); ++k)
      position_[robots_[k].robot()] = static_cast<int>(k);
    links_.resize(robots_.size() * robots_.size());
    iterations_.assign(robots_.size(), 0);
    busy_s_.assign(robots_.size(), 0.0);
    step_time_s_.resize(robots_.size());
  }

  // Runs to the budget, calling `checkpoint(t)` at each checkpoint's simulated time t.
  template <typename Checkpoint>
  void Run(Checkpoint checkpoint) {
    // Scheduled first, a checkpoint sees the steps before its time and none at it.
    for (double t : options_.checkpoints_s) queue_.Schedule(t, [checkpoint, t] { checkpoint(t); });
    for (std::size_t k = 0; k < robots_.size(); ++k) {
      queue_.Schedule(0.0, [this, k] { StepRobot(k); });
    }
    const double until = options_.time_budget_s > 0.0 ? options_.time_budget_s
                                                      : std::numeric_limits<double>::infinity();
    while (queue_.RunNext(until)) {
    }
  }

  // The robots' current values of their own poses.
  void WriteOwn(std::vector<detail::Variable<D>>* values) const {
    for (const auto& robot : robots_) robot.WriteOwn(*values);
  }

  void Collect(std::vector<detail::Variable<D>>* values, DistributedStatistics* statistics) const {
    WriteOwn(values);
    statistics->robots = robots_.size();
    for (const auto& robot : robots_) {
      const RobotProblem& problem = problems_[robot.robot()];
      statistics->robot_ids.push_back(robot.robot());
      statistics->robot_poses.push_back(problem.own.size());
      statistics->robot_edge_ends.push_back(OwnEdgeEnds(problem));
    }
    statistics->robot_time_s = busy_s_;
    statistics->step_time_s = step_time_s_;
    statistics->robot_iterations = iterations_;
    statistics->critical_path_s = last_robot_event_s_;
    statistics->comm_bytes = bytes_;
  }

 private:
  void StepRobot(std::size_t k) {
    last_robot_event_s_ = queue_.now();
    if (options_.max_iterations > 0 && iterations_[k] >= options_.max_iterations) return;
    detail::AsappRobot<D>& robot = robots_[k];
    std::size_t terms = 0;
    const double measured = clock_.TimeOnCpu([&] { terms = robot.Step(step_size_); });
    const double duration =
        options_.timing == StepTiming::kMeasured
            ? measured
            : options_.modelled_step_s + options_.modelled_edge_s * static_cast<double>(terms);
    ++iterations_[k];
    busy_s_[k] += duration;
    step_time_s_[k].push_back(duration);
    const double done = queue_.now() + duration;
    for (auto& [to, message] : robot.Outbox()) {
      bytes_ += kBytesPerPose * message.size();
      Send(k,
           static_cast<std::size_t>(position_[to]),
           done + options_.latency_s,
           std::move(message));
    }
    queue_.Schedule(done, [this, k] { StepRobot(k); });
  }

  // Messages of one link arrive in the order they were sent (one latency for all), so only the
  // link's next arrival is an event: a step of a small part is a microsecond, and with every
  // message of 20 ms in flight an event, the queue held 10⁵ of them and its heap took a sixth of
  // the run.
  void Send(std::size_t from, std::size_t to, double arrival, detail::PoseMessage<D> message) {
    const std::size_t link = from * robots_.size() + to;
    links_[link].push_back({arrival, std::move(message)});
    if (links_[link].size() == 1) queue_.Schedule(arrival, [this, link] { Deliver(link); });
  }

  void Deliver(std::size_t link) {
    last_robot_event_s_ = queue_.now();
    std::deque<InFlight>& messages = links_[link];
    robots_[link % robots_.size()].Receive(messages.front().message);
    messages.pop_front();
    if (!messages.empty())
      queue_.Schedule(messages.front().arrival, [this, link] { Deliver(link); });
  }

  struct InFlight {
    double arrival;
    detail::PoseMessage<D> message;
  };

  std::vector<RobotProblem> problems_;
  AsappOptions options_;
  double step_size_;
  std::vector<detail::AsappRobot<D>> robots_;
  std::vector<int> position_;  // robots_ position by robot id
  std::vector<int> iterations_;
  std::vector<double> busy_s_;
  std::vector<std::vector<double>> step_time_s_;
  // The robots' steps on the wall clock, less any time off the CPU (core/split_cpu_timer.hpp):
  // the thread CPU clock read around each step padded every step alike, by about a third of a
  // step on Intel's protocol.
  SplitCpuTimer clock_;
  EventQueue queue_;
  std::vector<std::deque<InFlight>> links_;  // by sender · robots + receiver (positions)
  std::size_t bytes_ = 0;
  double last_robot_event_s_ = 0.0;  // a checkpoint's event is not the robots'
};

template <int D>
Result<std::vector<Pose<D>>> StartingPoses(const PoseGraph<D>& graph,
                                           std::span<const RobotId> owner,
                                           std::size_t num_robots,
                                           const AsappOptions& options,
                                           Summary* summary) {
  if (!options.initialize_with_dgs) return graph.Poses();
  Result<DgsResult<D>> dgs = SolveDgs(graph, owner, num_robots, options.dgs);
  if (!dgs.ok()) return dgs.status();
  summary->initialization = "dgs";
  summary->initialization_time_s = dgs->summary.time_s;
  summary->distributed.rotation_iterations = dgs->summary.distributed.rotation_iterations;
  summary->distributed.translation_iterations = dgs->summary.distributed.translation_iterations;
  summary->distributed.pose_iterations = dgs->summary.distributed.pose_iterations;
  return std::move(dgs->poses);
}

// The run's statistics into `statistics`, whose sweep counts of the DGS that initialized the run
// (StartingPoses) stay.
template <int D>
void CollectKeepingDgsSweeps(const AsappRun<D>& run,
                             std::vector<detail::Variable<D>>* values,
                             DistributedStatistics* statistics) {
  const int dgs_rotation = statistics->rotation_iterations;
  const int dgs_translation = statistics->translation_iterations;
  const int dgs_pose = statistics->pose_iterations;
  run.Collect(values, statistics);
  statistics->rotation_iterations = dgs_rotation;
  statistics->translation_iterations = dgs_translation;
  statistics->pose_iterations = dgs_pose;
}

}  // namespace

const char* ToString(StepTiming timing) { return NameOf(kTimingNames, timing); }
bool FromString(std::string_view name, StepTiming* timing) {
  return ValueOf(kTimingNames, name, timing);
}

Status AsappOptions::Validate() const {
  if (!(step_size >= 0.0) || !std::isfinite(step_size)) {
    return Status::InvalidArgument(
        fmt::format("asapp step_size = {:g} must be >= 0 (0 chooses 0.5/L, where L bounds the "
                    "gradient's Lipschitz constant)",
                    step_size));
  }
  if (!(step_scale > 0.0 && step_scale < 2.0)) {
    return Status::InvalidArgument(
        fmt::format("asapp step_scale = {:g} must be in (0, 2)", step_scale));
  }
  if (!(time_budget_s >= 0.0) || max_iterations < 0) {
    return Status::InvalidArgument("asapp budgets must be >= 0");
  }
  if (time_budget_s == 0.0 && max_iterations == 0) {
    return Status::InvalidArgument("asapp needs a time budget or an iteration budget");
  }
  for (std::size_t i = 0; i < checkpoints_s.size(); ++i) {
    const double t = checkpoints_s[i];
    if (!(t >= 0.0) || (time_budget_s > 0.0 && t > time_budget_s) ||
        (i > 0 && t < checkpoints_s[i - 1])) {
      return Status::InvalidArgument(fmt::format(
          "asapp checkpoint {} = {:g} s must be >= 0, within the time budget ({:g} s) and not "
          "before the one before it",
          i,
          t,
          time_budget_s));
    }
  }
  if (!(latency_s >= 0.0) || !(modelled_step_s >= 0.0) || !(modelled_edge_s >= 0.0)) {
    return Status::InvalidArgument("asapp latency and modelled times must be >= 0");
  }
  if (timing == StepTiming::kModelled && modelled_step_s == 0.0 && modelled_edge_s == 0.0) {
    return Status::InvalidArgument("modelled asapp steps must take some time");
  }
  return initialize_with_dgs ? dgs.Validate() : Status::Ok();
}

template <int D>
Result<AsappResult<D>> SolveAsapp(const PoseGraph<D>& graph,
                                  std::span<const RobotId> owner,
                                  std::size_t num_robots,
                                  const AsappOptions& options) {
  BDPGO_RETURN_IF_ERROR(options.Validate());
  Result<std::vector<RobotProblem>> problems = SplitIntoRobots(graph, owner, num_robots);
  if (!problems.ok()) return problems.status();
  AsappResult<D> result;
  Summary& summary = result.summary;
  summary.solver = "asapp";
  summary.cost = options.weighting == ChordalWeighting::kUnit ? "chordal_unit" : "chordal";
  summary.initialization = "file";
  const std::vector<Pose<D>> input = graph.Poses();
  summary.input = EvaluateCosts<D>(graph, input);
  Result<std::vector<Pose<D>>> start = StartingPoses(graph, owner, num_robots, options, &summary);
  if (!start.ok()) return start.status();
  summary.initial = EvaluateCosts<D>(graph, *start);
  result.step_size = options.step_size > 0.0
                         ? options.step_size
                         : AsappStepSize(graph, options.weighting, options.step_scale);
  AsappRun<D> run(graph, owner, std::move(*problems), *start, options, result.step_size);
  std::vector<detail::Variable<D>> start_values(graph.num_vertices());
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v)
    start_values[v] = {(*start)[v].rotation(), (*start)[v].translation()};
  const VertexIndex anchor = FirstGaugeAnchor(graph);
  // The robots' values rounded to SE(d) in the first anchor's frame (poses no robot owns keep
  // their start).
  const auto rounded = [&](const std::vector<detail::Variable<D>>& values) {
    return graph.num_vertices() == 0 ? std::vector<Pose<D>>{}
                                     : Round<D>(values, anchor, graph.vertex(anchor).pose);
  };
  const Stopwatch wall;
  run.Run([&](double t) {
    std::vector<detail::Variable<D>> values = start_values;
    run.WriteOwn(&values);
    result.checkpoints.push_back({t, rounded(values)});
  });
  std::vector<detail::Variable<D>> values = start_values;
  CollectKeepingDgsSweeps(run, &values, &summary.distributed);
  result.poses = rounded(values);
  summary.final = EvaluateCosts<D>(graph, result.poses);
  const auto& its = summary.distributed.robot_iterations;
  summary.iterations = its.empty() ? 0 : *std::max_element(its.begin(), its.end());
  summary.time_s = summary.distributed.critical_path_s;
  summary.termination = TerminationType::kNoConvergence;  // ASAPP stops on its budget only
  summary.message = fmt::format(
      "{:.3f} simulated s, step size {:.3g}, {} to {} iterations per robot; {:.3f} s of wall time "
      "in-process",
      summary.time_s,
      result.step_size,
      its.empty() ? 0 : *std::min_element(its.begin(), its.end()),
      summary.iterations,
      wall.ElapsedSeconds());
  return result;
}

template Result<AsappResult<2>> SolveAsapp<2>(const PoseGraph<2>&,
                                              std::span<const RobotId>,
                                              std::size_t,
                                              const AsappOptions&);
template Result<AsappResult<3>> SolveAsapp<3>(const PoseGraph<3>&,
                                              std::span<const RobotId>,
                                              std::size_t,
                                              const AsappOptions&);

}  // namespace bdpgo::solver

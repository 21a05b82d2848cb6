#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <fmt/format.h>

#include <bdpgo/core/assert.hpp>
#include <bdpgo/core/clock.hpp>
#include <bdpgo/core/enum_names.hpp>
#include <bdpgo/core/split_cpu_timer.hpp>
#include <bdpgo/core/turn_order.hpp>
#include <bdpgo/core/warm_heap.hpp>
#include <bdpgo/solver/chordal_initialization.hpp>
#include <bdpgo/solver/dgs.hpp>
#include <bdpgo/solver/robot_problem.hpp>
#include <bdpgo/solver/round_timer.hpp>

#include "solver/coarse_rotation.hpp"
#include "solver/coarse_translation.hpp"
#include "solver/dgs_robot.hpp"

namespace bdpgo::solver {
namespace {

constexpr EnumNames<DgsUpdate, 2> kUpdateNames = {{
    {DgsUpdate::kGaussSeidel, "gauss-seidel"},
    {DgsUpdate::kJacobi, "jacobi"},
}};

// What a run allocates, at most, per edge of the graph: 1.0–4.2 KB on the paper's datasets (the
// heap in use before and after a full-graph run; Grid the most), with room to spare.
constexpr std::size_t kWarmBytesPerEdge = 6 << 10;

// 32 bytes per pose value sent (an int32 id and 7 float32), as in the paper's scripts.
constexpr std::size_t kBytesPerPose = 32;
// The coarse correction's values (its matrix's rows, its right-hand sides) go out as doubles.
constexpr std::size_t kBytesPerCoarseValue = 8;

// The blocks in the order they take turns (core/turn_order.hpp): from the block of the first
// anchor, repeatedly every block with poses bordering the ordered ones, the most bordering first.
std::vector<std::uint32_t> TurnOrder(const std::vector<RobotProblem>& blocks,
                                     std::span<const std::uint32_t> block_of,
                                     const std::vector<bool>& anchors) {
  std::vector<bool> has_anchor(blocks.size(), false);
  for (VertexIndex v = 0; v < anchors.size(); ++v) {
    if (anchors[v]) has_anchor[block_of[v]] = true;
  }
  std::vector<std::vector<VertexIndex>> borrowed;
  borrowed.reserve(blocks.size());
  for (const RobotProblem& block : blocks) borrowed.push_back(block.borrowed);
  return BlockTurnOrder({.block_of = block_of, .borrowed = borrowed, .has_anchor = has_anchor});
}

// One DGS solve: the robots, the copies they share, and the clock of the rounds.
template <int D>
class DgsRun {
 public:
  DgsRun(const PoseGraph<D>& graph,
         std::span<const RobotId> owner,
         const std::vector<RobotProblem>& problems,
         const DgsOptions& options)
      : graph_(graph),
        anchors_(GaugeAnchors(graph)),
        options_(options),
        num_robots_(problems.size()),
        timer_(problems.size()),
        robot_poses_(problems.size(), 0),
        robot_edge_ends_(problems.size(), 0) {
    for (const RobotProblem& p : problems) {
      robot_poses_[p.robot] = p.own.size();
      robot_edge_ends_[p.robot] = OwnEdgeEnds(p);
      if (options.robot_blocks) {
        if (!p.own.empty()) blocks_.push_back(p);
      } else {
        for (RobotProblem& block : SplitIntoComponents(graph, p, owner))
          blocks_.push_back(std::move(block));
      }
      if (!p.own.empty()) ++robots_with_poses_;
      additional_edges_ += p.additional_edges;
    }
    index_ = detail::IndexBlocks(graph.num_vertices(), blocks_);
    WarmUpSetup();
    // A robot's setup (its fill-reducing order) is work of the solve too: the first round.
    robots_.reserve(blocks_.size());
    timer_.BeginRound();
    for (std::uint32_t b = 0; b < blocks_.size(); ++b) {
      timer_.Record(blocks_[b].robot, clock_.Time([&] {
        robots_.emplace_back(graph, blocks_[b], b, index_, anchors_, options.weighting);
      }));
    }
    timer_.EndRound();
    turns_ = TurnOrder(blocks_, index_.block_of, anchors_);
    poses_.reserve(graph.num_vertices());
    for (VertexIndex v = 0; v < graph.num_vertices(); ++v) poses_.push_back(graph.vertex(v).pose);
  }
  // The robots keep references to the run's members.
  DgsRun(const DgsRun&) = delete;
  DgsRun& operator=(const DgsRun&) = delete;

  Status Run(DistributedStatistics* statistics, bool* converged) {
    bool rotations_converged = false;
    bool poses_converged = false;
    BDPGO_RETURN_IF_ERROR(RunRotationStage(&statistics->rotation_iterations, &rotations_converged));
    ExchangeProjectedRotations();
    if (options_.translation_stage)
      BDPGO_RETURN_IF_ERROR(RunTranslationStage(&statistics->translation_iterations));
    BDPGO_RETURN_IF_ERROR(RunPoseStage(&statistics->pose_iterations, &poses_converged));
    *converged = rotations_converged && poses_converged;
    timer_.Scale(clock_.CpuShare());
    statistics->robots = robots_with_poses_;
    statistics->critical_path_s = timer_.critical_path_s();
    ReportRobots(statistics);
    statistics->comm_bytes = bytes_;
    statistics->additional_edges = additional_edges_;
    return Status::Ok();
  }

  [[nodiscard]] const std::vector<Pose<D>>& poses() const { return poses_; }
  [[nodiscard]] const std::vector<RotationMatrix<D>>& stage1_rotations() const {
    return stage1_rotations_;
  }

 private:
  // The per-robot statistics of the robots with poses: their times (each round's and the
  // total), their parts' loads, their factors and their sweeps.
  void ReportRobots(DistributedStatistics* statistics) const {
    std::vector<bool> has_poses(num_robots_, false);
    std::vector<double> factor_flops(num_robots_, 0.0);
    std::vector<int> factorizations(num_robots_, 0);
    std::vector<int> blocks(num_robots_, 0);
    std::vector<std::size_t> borrowed(num_robots_, 0);
    for (std::size_t b = 0; b < robots_.size(); ++b) {
      const RobotId robot = robots_[b].robot();
      has_poses[robot] = true;
      factor_flops[robot] += robots_[b].block_factor_flops();
      factorizations[robot] += robots_[b].factorizations();
      ++blocks[robot];
      borrowed[robot] += blocks_[b].borrowed.size();
    }
    for (RobotId r = 0; r < num_robots_; ++r) {
      if (!has_poses[r]) continue;
      statistics->robot_ids.push_back(r);
      statistics->robot_time_s.push_back(timer_.robot_time_s()[r]);
      statistics->robot_poses.push_back(robot_poses_[r]);
      statistics->robot_edge_ends.push_back(robot_edge_ends_[r]);
      statistics->robot_factor_flops.push_back(factor_flops[r]);
      statistics->robot_factorizations.push_back(factorizations[r]);
      statistics->robot_blocks.push_back(blocks[r]);
      statistics->robot_borrowed_poses.push_back(borrowed[r]);
      statistics->step_time_s.push_back(timer_.trace()[r]);
      // Every robot solves (each of its blocks) once per sweep.
      statistics->robot_iterations.push_back(statistics->DgsSweeps());
    }
  }

  // Each robot does `work` once, timed, in one round.
  template <typename Work>
  void Round(Work work) {
    timer_.BeginRound();
    RecordEach(work);
    timer_.EndRound();
  }
  // Each robot does `first`, then each does `work`, both timed in one round: what every robot
  // must have done before any robot's `work` reads it, without a round of its own.
  template <typename First, typename Work>
  void Round(First first, Work work) {
    timer_.BeginRound();
    RecordEach(first);
    RecordEach(work);
    timer_.EndRound();
  }
  // Each robot does `work` in turn, timed into the current round.
  template <typename Work>
  void RecordEach(Work& work) {
    for (std::size_t k : turns_)
      timer_.Record(robots_[k].robot(), clock_.Time([&] { work(robots_[k]); }));
  }

  // Sets up the first block's robot once, untimed, before the setup round. In this one process
  // the first robot set up after the untimed work between two solves (the swarm's partitioning,
  // the scenario) paid for the setup's cold code alone: Intel's full graph, robot 0's setup took
  // 131 µs against 48–74 µs for the others' (the least of three runs), every solve. Each robot of
  // a real swarm runs its solver in its own long-running process, all alike.
  void WarmUpSetup() const {
    if (blocks_.empty()) return;
    const detail::DgsRobot<D> warm(
        graph_, blocks_.front(), 0, index_, anchors_, options_.weighting);
  }

  // Sweeps of one stage: `correct(sweep)` runs before each and returns whether it left a coarse
  // move for every block, which `apply(robot)` then makes in the sweep's round before any robot
  // steps; `step(robot, updated)` solves a robot's block and returns its change,
  // `publish(robot)` makes its values visible to the others.
  template <typename Correct, typename Apply, typename Step, typename Publish>
  Status Sweeps(double threshold,
                bool flagged,
                int* iterations,
                bool* converged,
                Correct correct,
                Apply apply,
                Step step,
                Publish publish) {
    std::vector<bool> updated(blocks_.size(), !flagged);
    const bool gauss_seidel = options_.update == DgsUpdate::kGaussSeidel;
    Status failure = Status::Ok();
    for (int sweep = 0; sweep < options_.max_iterations; ++sweep) {
      const bool corrected = correct(sweep);
      // A robot's change is the norm over all its blocks.
      std::vector<double> squared_change(num_robots_, 0.0);
      const auto turn = [&](detail::DgsRobot<D>& robot) {
        if (!failure.ok()) return;
        bytes_ += kBytesPerPose * robot.ActiveBorrowed(updated);
        Result<double> change = step(robot, updated);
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
        squared_change[robot.robot()] += *change * *change;
        if (gauss_seidel) publish(robot);
        updated[robot.block()] = true;
      };
      if (corrected) {
        Round(apply, turn);
      } else {
        Round(turn);
      }
      BDPGO_RETURN_IF_ERROR(failure);
      if (!gauss_seidel) {
        for (const auto& robot : robots_) publish(robot);
      }
      *iterations = sweep + 1;
      const double largest_change =
          std::sqrt(*std::max_element(squared_change.begin(), squared_change.end()));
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
        options_.flagged_initialization,
        iterations,
        converged,
        [&](int sweep) {
          return CoarseCorrection(sweep,
                                  &rotation_level_,
                                  std::span<const detail::RotationBlock<D>>(rotations_),
                                  rotations_);
        },
        [&](detail::DgsRobot<D>& robot) {
          ApplyCoarseMove(rotation_level_, robot, rotations_);
          robot.ReadRotations(rotations_);
        },
        [&](detail::DgsRobot<D>& robot, const std::vector<bool>& updated) {
          return robot.RotationStep(updated, rotations_, options_.relaxation);
        },
        [&](const detail::DgsRobot<D>& robot) { robot.PublishRotations(rotations_); });
  }

  // Every block's coarse terms of a stage, the system they make, and the blocks' last moves.
  template <typename Terms>
  struct CoarseLevel {
    std::vector<Terms> terms;  // by block
    std::optional<detail::CoarseSystem<D>> system;
    std::vector<typename Terms::Move> moves;  // by block
  };

  // A stage's coarse correction (solver/coarse_rotation.hpp, solver/coarse_translation.hpp)
  // before its sweep `sweep`, with the option on and from the second sweep on (after the first,
  // every block has values of its own to move); false when there is none. At the stage's first
  // one every block sends its row of the coarse matrix, from the terms' BeginStage(source), to
  // every robot, and each factors the same matrix; then, every time, each block sends its
  // right-hand side from `shared` and each robot solves the same system for every block's move,
  // into level->moves. The identical solves are timed once and charged to every robot.
  template <typename Terms, typename Source, typename Value>
  bool CoarseCorrection(int sweep,
                        CoarseLevel<Terms>* level,
                        Source source,
                        const std::vector<Value>& shared) {
    using Move = typename Terms::Move;
    if (!options_.coarse_correction || sweep < 1) return false;
    if (sweep == 1) BeginCoarseLevel(level, source);
    std::vector<Move> rhs(blocks_.size());
    Round([&](detail::DgsRobot<D>& robot) {
      rhs[robot.block()] = level->terms[robot.block()].RightHandSide(shared);
    });
    bytes_ += CoarseBytes(Terms::ValuesPerRightHandSide()) * blocks_.size();
    ChargeEveryRobot(
        [&] { level->moves = level->system->template Solve<Move::ColsAtCompileTime>(rhs); });
    return true;
  }

  // The robot's block moved by its coarse move, in `shared`. Each robot knows every block's move
  // (it solved the same system), so it moves its copies of its neighbours' values too, which in
  // this one process are the same shared values: every robot applies before any robot steps.
  template <typename Terms, typename Value>
  void ApplyCoarseMove(const CoarseLevel<Terms>& level,
                       const detail::DgsRobot<D>& robot,
                       std::vector<Value>& shared) const {
    level.terms[robot.block()].Apply(level.moves[robot.block()], shared);
  }

  // Every block's row of a stage's coarse matrix, sent to every robot, and the factorization each
  // robot makes of the same matrix.
  template <typename Terms, typename Source>
  void BeginCoarseLevel(CoarseLevel<Terms>* level, Source source) {
    level->terms.clear();
    for (std::uint32_t b = 0; b < blocks_.size(); ++b) {
      level->terms.emplace_back(detail::CoarseBlockContext<D>{
          graph_, blocks_[b], b, index_.block_of, anchors_, options_.weighting});
    }
    level->system.emplace(blocks_.size());
    std::vector<detail::CoarseRow<D>> rows(blocks_.size());
    Round([&](detail::DgsRobot<D>& robot) {
      rows[robot.block()] = level->terms[robot.block()].BeginStage(source);
    });
    for (std::uint32_t b = 0; b < blocks_.size(); ++b) {
      level->system->AddRow(b, rows[b]);
      bytes_ += CoarseBytes(Terms::ValuesPerRowEntry()) * rows[b].size();
    }
    ChargeEveryRobot([&] { level->system->Factor(); });
  }

  // `values` doubles of the coarse system, sent to every other robot.
  [[nodiscard]] std::size_t CoarseBytes(std::size_t values) const {
    const std::size_t recipients = robots_with_poses_ > 0 ? robots_with_poses_ - 1 : 0;
    return kBytesPerCoarseValue * values * recipients;
  }

  // `work`, which every robot would do alike, done once and charged to every robot in a round.
  template <typename Work>
  void ChargeEveryRobot(Work work) {
    const double seconds = clock_.Time(work);
    timer_.BeginRound();
    std::vector<bool> charged(num_robots_, false);
    for (const auto& robot : robots_) {
      if (!charged[robot.robot()]) timer_.Record(robot.robot(), seconds);
      charged[robot.robot()] = true;
    }
    timer_.EndRound();
  }

  // Every robot projects its rotations, then reads its neighbours' projected ones, so both sides
  // of a separator linearize at the same point (solvers.md §6).
  void ExchangeProjectedRotations() {
    Round([&](detail::DgsRobot<D>& robot) { robot.ProjectRotations(poses_); });
    for (const Pose<D>& pose : poses_) stage1_rotations_.push_back(pose.rotation());
    CountExchangeOfEveryBorrowedPose();
  }

  // The traffic of every robot reading each pose it borrows once.
  void CountExchangeOfEveryBorrowedPose() {
    const std::vector<bool> everyone(blocks_.size(), true);
    for (const auto& robot : robots_) bytes_ += kBytesPerPose * robot.ActiveBorrowed(everyone);
  }

  // The translations at the projected rotations, by the same sweeps; every robot then writes
  // its own into the estimate and reads its neighbours' (one more exchange).
  Status RunTranslationStage(int* iterations) {
    translations_.clear();
    for (const Pose<D>& pose : poses_) translations_.push_back(pose.translation());
    Round([&](detail::DgsRobot<D>& robot) { robot.BeginTranslationStage(poses_); });
    bool converged = false;  // stage 2 goes on from wherever this stage stopped
    BDPGO_RETURN_IF_ERROR(Sweeps(
        options_.pose_threshold,
        options_.flagged_initialization,
        iterations,
        &converged,
        [&](int sweep) {
          return CoarseCorrection(
              sweep, &translation_stage_level_, std::span<const Pose<D>>(poses_), translations_);
        },
        [&](detail::DgsRobot<D>& robot) {
          ApplyCoarseMove(translation_stage_level_, robot, translations_);
          robot.ReadTranslations(translations_);
        },
        [&](detail::DgsRobot<D>& robot, const std::vector<bool>& updated) {
          return robot.TranslationStep(updated, translations_, options_.relaxation);
        },
        [&](const detail::DgsRobot<D>& robot) { robot.PublishTranslations(translations_); }));
    Round([&](detail::DgsRobot<D>& robot) { robot.WriteTranslations(poses_); });
    CountExchangeOfEveryBorrowedPose();
    return Status::Ok();
  }

  Status RunPoseStage(int* iterations, bool* converged) {
    increments_.assign(graph_.num_vertices(), Tangent<D>::Zero());
    Round([&](detail::DgsRobot<D>& robot) { robot.BeginPoseStage(poses_); });
    BDPGO_RETURN_IF_ERROR(Sweeps(
        options_.pose_threshold,
        // From the translation stage's translations every separator's copy is a fit one.
        options_.flagged_initialization && !options_.translation_stage,
        iterations,
        converged,
        [&](int sweep) {
          return CoarseCorrection(
              sweep, &translation_level_, std::span<const Pose<D>>(poses_), increments_);
        },
        [&](detail::DgsRobot<D>& robot) {
          ApplyCoarseMove(translation_level_, robot, increments_);
          robot.ReadIncrements(increments_);
        },
        [&](detail::DgsRobot<D>& robot, const std::vector<bool>& updated) {
          return robot.PoseStep(updated, increments_, options_.relaxation);
        },
        [&](const detail::DgsRobot<D>& robot) { robot.PublishIncrements(increments_); }));
    const std::vector<Pose<D>> linearization = poses_;
    Round([&](detail::DgsRobot<D>& robot) { robot.Retract(linearization, poses_); });
    return Status::Ok();
  }

  const PoseGraph<D>& graph_;
  std::vector<bool> anchors_;
  DgsOptions options_;
  std::size_t num_robots_;
  std::size_t robots_with_poses_ = 0;
  std::size_t additional_edges_ = 0;
  std::vector<RobotProblem> blocks_;  // the components of the robots' parts
  detail::BlockIndex index_;
  std::vector<detail::DgsRobot<D>> robots_;  // one per block
  std::vector<std::uint32_t> turns_;         // blocks, in turn order
  // The robots' steps on the wall clock, in the run's thread CPU time (core/split_cpu_timer.hpp).
  SplitCpuTimer clock_;
  RoundTimer timer_;
  std::vector<std::size_t> robot_poses_;      // by robot id
  std::vector<std::size_t> robot_edge_ends_;  // by robot id
  std::vector<Pose<D>> poses_;  // the estimate: stage 2's linearization point, then the result
  std::vector<detail::RotationBlock<D>> rotations_;  // stage 1 copies, transposed
  std::vector<Tangent<D>> increments_;               // stage 2 copies
  std::vector<Vector<D>> translations_;              // translation stage copies
  std::vector<RotationMatrix<D>> stage1_rotations_;
  std::size_t bytes_ = 0;
  // With the coarse correction.
  CoarseLevel<detail::CoarseRotationTerms<D>> rotation_level_;
  CoarseLevel<detail::CoarseTranslationTerms<D>> translation_level_;  // the pose stage's shifts
  CoarseLevel<detail::CoarseTranslationTerms<D, D>> translation_stage_level_;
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
  if (timing_repeats < 1) {
    return Status::InvalidArgument(
        fmt::format("dgs timing_repeats = {} must be at least 1", timing_repeats));
  }
  if (!(timing_budget_s >= 0.0) || !std::isfinite(timing_budget_s)) {
    return Status::InvalidArgument(
        fmt::format("dgs timing_budget_s = {:g} must be finite and >= 0", timing_budget_s));
  }
  return Status::Ok();
}

namespace {

// The runs to time a solve by whose first run took `first_run_s` of wall time:
// options.timing_repeats, or as many as fit in options.timing_budget_s, up to kMaxTimingRuns.
int TimingRuns(const DgsOptions& options, double first_run_s) {
  if (options.timing_budget_s <= 0.0 || first_run_s <= 0.0) return options.timing_repeats;
  const double fit = std::min(std::ceil(options.timing_budget_s / first_run_s),
                              static_cast<double>(DgsOptions::kMaxTimingRuns));
  return std::max(options.timing_repeats, static_cast<int>(fit));
}

// Runs the solve `timing_runs` − 1 more times and gives `statistics` (the first run's) the runs'
// median times (DgsOptions::timing_repeats, timing_budget_s).
template <int D>
Status TimeByTheMedianRun(const PoseGraph<D>& graph,
                          std::span<const RobotId> owner,
                          const std::vector<RobotProblem>& problems,
                          const DgsOptions& options,
                          int timing_runs,
                          DistributedStatistics* statistics) {
  std::vector<StepTimes> runs{statistics->step_time_s};
  for (int k = 1; k < timing_runs; ++k) {
    DgsRun<D> again(graph, owner, problems, options);
    DistributedStatistics repeat;
    bool converged = false;
    BDPGO_RETURN_IF_ERROR(again.Run(&repeat, &converged));
    BDPGO_ASSERT(repeat.DgsSweeps() == statistics->DgsSweeps(), "DGS is deterministic");
    runs.push_back(std::move(repeat.step_time_s));
  }
  TakeMedianStepTimes(runs, statistics);
  statistics->timing_runs = timing_runs;
  return Status::Ok();
}

// The Summary's message: the sweeps of each stage, the robots, how the run ended and the wall
// time it took in this process.
std::string DgsMessage(const DistributedStatistics& statistics,
                       const DgsOptions& options,
                       bool converged,
                       double wall_s) {
  return fmt::format(
      "{} rotation{} {} pose sweeps over {} robots ({}); {:.3f} s of wall time in-process{}",
      statistics.rotation_iterations,
      options.translation_stage
          ? fmt::format(", {} translation and", statistics.translation_iterations)
          : std::string(" and"),
      statistics.pose_iterations,
      statistics.robots,
      converged ? "both stages met their change thresholds" : "stopped at the sweep limit",
      wall_s,
      statistics.timing_runs > 1 ? fmt::format(" over {} timing runs", statistics.timing_runs)
                                 : std::string());
}

}  // namespace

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
  WarmHeap(kWarmBytesPerEdge * graph.num_edges());
  bool converged = false;
  const Stopwatch wall;
  {
    // Its robots' matrices go before the timing runs build theirs.
    DgsRun<D> run(graph, owner, *problems, options);
    BDPGO_RETURN_IF_ERROR(run.Run(&summary.distributed, &converged));
    result.poses = run.poses();
    result.stage1_rotations = run.stage1_rotations();
  }
  const int timing_runs = TimingRuns(options, wall.ElapsedSeconds());
  if (timing_runs > 1) {
    BDPGO_RETURN_IF_ERROR(
        TimeByTheMedianRun(graph, owner, *problems, options, timing_runs, &summary.distributed));
  }
  summary.final = EvaluateCosts<D>(graph, result.poses);
  summary.iterations = summary.distributed.DgsSweeps();
  summary.time_s = summary.distributed.critical_path_s;
  summary.termination = converged ? TerminationType::kConverged : TerminationType::kNoConvergence;
  summary.message = DgsMessage(summary.distributed, options, converged, wall.ElapsedSeconds());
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

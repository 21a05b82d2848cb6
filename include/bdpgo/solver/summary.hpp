// What every solve reports. The CLI and the benchmarks print or serialize this and nothing else.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <bdpgo/core/pose_graph.hpp>

namespace bdpgo::solver {

enum class TerminationType {
  kConverged,      // a convergence tolerance was met
  kNoConvergence,  // the iteration or time limit was reached first
  kFailure,        // the solver could not proceed (e.g. a singular system)
};
const char* ToString(TerminationType type);

// The cost units of a set of poses (see core/costs.hpp and docs/costs.md).
struct Costs {
  double chi2 = 0.0;     // g2o χ², Σ eᵀΩe
  double chordal = 0.0;  // chordal F with SE-Sync weights
  // ½ · the chordal F with unit weights: the "error" distributed-mapper's DGS prints, and so the
  // unit of the paper's Table II.
  double dgs = 0.0;
};

template <int D>
Costs EvaluateCosts(const PoseGraph<D>& graph, std::span<const Pose<D>> poses);

// A run's step times: step_times[robot][round], as DistributedStatistics::step_time_s.
using StepTimes = std::vector<std::vector<double>>;

// What a distributed solve adds to the Summary. Times are CPU seconds of the robots' own work.
struct DistributedStatistics {
  std::size_t robots = 0;
  std::vector<RobotId> robot_ids;     // the robots with poses, which the per-robot vectors follow
  std::vector<double> robot_time_s;   // per robot, summed over the run
  std::vector<int> robot_iterations;  // per robot: local steps taken
  // Per robot, its part's load: the poses it owns and their edge ends (two per internal edge,
  // one per separator), what its step and factorization times follow.
  std::vector<std::size_t> robot_poses;
  std::vector<std::size_t> robot_edge_ends;
  // DGS, per robot: the flops Σ c_j² of its factors over its blocks (pose blocks as the units, in
  // the fill-reducing orders it chose), which its factorizations' times follow; empty for ASAPP.
  std::vector<double> robot_factor_flops;
  // DGS, per robot: the factorizations of its blocks' local matrices over all stages (with
  // flagged initialization two per block and stage, or one where every neighbouring block takes
  // its turn before it: core/turn_order.hpp); empty for ASAPP.
  std::vector<int> robot_factorizations;
  // DGS, per robot: its blocks (the connected pieces of its part, each solved on its own) and the
  // neighbour poses they borrow, summed over them: each costs its own set-up, steps and reads
  // every round, whatever its size; empty for ASAPP.
  std::vector<int> robot_blocks;
  std::vector<std::size_t> robot_borrowed_poses;
  // Per robot (as robot_time_s), the time of each of its steps: DGS rounds (each stage's set-up,
  // the sweeps, the exchange and the retraction), ASAPP gradient steps.
  StepTimes step_time_s;
  // DGS: Σ over sweeps of the slowest robot's time in that sweep, the time a swarm whose robots
  // compute in parallel would take. ASAPP: the simulated time the run lasted.
  double critical_path_s = 0.0;
  int rotation_iterations = 0;       // DGS sweeps of stage 1
  int translation_iterations = 0;    // DGS sweeps of the translation stage (an option)
  int pose_iterations = 0;           // DGS sweeps of stage 2
  std::size_t comm_bytes = 0;        // 32 bytes per pose sent, as in the paper's scripts
  std::size_t additional_edges = 0;  // of the connectivity fix the graph went through
  int timing_runs = 1;               // DGS: the runs whose median times these are

  // DGS's sweeps over all its stages.
  [[nodiscard]] int DgsSweeps() const {
    return rotation_iterations + translation_iterations + pose_iterations;
  }
  // Σ_i t_i / (n · max_i t_i): 1 when every robot works as long as the busiest.
  [[nodiscard]] double Utilization() const;
  // min_i / max_i of the robots' iterations (ASAPP); 1 when all took as many steps.
  [[nodiscard]] double IterationImbalance() const;
};

// Gives `statistics` the median of `runs` (runs of one deterministic synchronous solve, the same
// robots and rounds, statistics' own among them): each robot's time in each round is the median
// of its times there, and the robots' totals and the critical path (Σ over rounds of the slowest
// robot) are those of the median times.
void TakeMedianStepTimes(std::span<const StepTimes> runs, DistributedStatistics* statistics);

struct Summary {
  std::string solver;          // "central", …
  std::string cost;            // the cost minimized: "chi2" or "chordal"
  std::string initialization;  // where the iterations started: "chordal" or "file"
  TerminationType termination = TerminationType::kFailure;
  std::string message;  // the solver's own words on why it stopped
  int iterations = 0;
  double initialization_time_s = 0.0;
  double time_s = 0.0;  // the iterations alone, without the initialization
  Costs input;          // at the values the caller passed in
  Costs initial;        // where the iterations started (after the initialization)
  Costs final;
  DistributedStatistics distributed;  // empty for the central solver

  [[nodiscard]] bool IsSolutionUsable() const { return termination != TerminationType::kFailure; }
  // One line for logs.
  [[nodiscard]] std::string BriefReport() const;
};

}  // namespace bdpgo::solver

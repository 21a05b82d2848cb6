// ASAPP, asynchronous parallel Riemannian gradient descent (Tian et al., solvers.md §3), in the
// rank-d case: every pose is (Y_i ∈ O(d), p_i ∈ ℝ^d) and the cost is the chordal
// f = Σ κ‖Y_j − Y_i R̃_ij‖²_F + τ‖p_j − p_i − Y_i t̃_ij‖². Each robot repeatedly takes one gradient
// step on its own poses, using the copies of its neighbours' poses it last received (possibly
// stale), and sends its updated boundary poses without waiting.
//
// The robots run in a discrete-event simulation (core/event_queue.hpp): a step takes the CPU
// time it really took in-process (or a modelled time, for deterministic runs), and a message
// arrives `latency_s` after it was sent. The run ends at a budget of simulated seconds (the
// paper: 5 s) or of iterations per robot. By default the start is DGS's solution, as in the paper.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include <bdpgo/core/costs.hpp>
#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/solver/dgs.hpp>
#include <bdpgo/solver/summary.hpp>

namespace bdpgo::solver {

enum class StepTiming {
  kMeasured,  // the step's CPU time in-process
  kModelled,  // modelled_step_s + modelled_edge_s · (edge terms): reproducible to the bit
};
const char* ToString(StepTiming timing);
bool FromString(std::string_view name, StepTiming* timing);

struct AsappOptions {
  bool initialize_with_dgs = true;  // else start from the graph's poses
  DgsOptions dgs;                   // for the initialization
  // Step size γ. 0 chooses step_scale / L, with L a Gershgorin bound on the Lipschitz constant of
  // the gradient (it scales with the edge weights, so a fixed γ does not carry across datasets).
  double step_size = 0.0;
  double step_scale = 0.5;     // in (0, 2)
  double time_budget_s = 5.0;  // simulated seconds; 0: no limit (then max_iterations must be set)
  int max_iterations = 0;      // per robot; 0: no limit
  double latency_s = 0.02;     // of every message, ≥ 0 (the paper's scripts: 20 ms)
  StepTiming timing = StepTiming::kMeasured;
  double modelled_step_s = 2e-6;  // fixed cost of a modelled step
  double modelled_edge_s = 1e-7;  // and per edge term it evaluates
  ChordalWeighting weighting = ChordalWeighting::kSeSync;
  // Simulated times, ascending and within the time budget, at which to record the rounded
  // estimate: a cost-against-time curve from one run.
  std::vector<double> checkpoints_s;
  [[nodiscard]] Status Validate() const;
};

template <int D>
struct AsappCheckpoint {
  double time_s = 0.0;         // simulated
  std::vector<Pose<D>> poses;  // as AsappResult::poses, at that time
};

template <int D>
struct AsappResult {
  std::vector<Pose<D>> poses;  // rounded to SE(d), in the frame of the first gauge anchor
  double step_size = 0.0;      // the γ used
  Summary summary;             // solver "asapp": initial costs are those ASAPP started from
  std::vector<AsappCheckpoint<D>> checkpoints;  // one per AsappOptions::checkpoints_s
};

// Solves `graph` from its current poses, vertices distributed as `owner` says. Fails on invalid
// options or partitions, or when the DGS initialization fails.
template <int D>
Result<AsappResult<D>> SolveAsapp(const PoseGraph<D>& graph,
                                  std::span<const RobotId> owner,
                                  std::size_t num_robots,
                                  const AsappOptions& options = {});

}  // namespace bdpgo::solver

#include "distributed_solve.hpp"

#include <algorithm>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/core/costs.hpp>
#include <bdpgo/partition/connectivity_fixer.hpp>
#include <bdpgo/solver/central.hpp>

#include "cli_common.hpp"
#include "table.hpp"

namespace bdpgo::cli {
namespace {

template <int D>
PoseGraph<D> WithAdditionalEdges(const PoseGraph<D>& graph,
                                 std::span<const RobotId> owner,
                                 std::size_t robots,
                                 std::size_t* count) {
  PoseGraph<D> connected = graph;
  const std::vector<partition::PartId> labels(owner.begin(), owner.end());
  const std::vector<Edge<D>> additional =
      partition::ConnectParts(graph, partition::Partition(robots, labels));
  for (const Edge<D>& e : additional) {
    [[maybe_unused]] const auto added = connected.AddEdge(e);
    BDPGO_ASSERT(added.ok(), "additional edges join existing poses");
  }
  *count = additional.size();
  return connected;
}

// Solves `solved` (`graph`, with the additional edges when asked for); checkpoint costs are on
// `graph`.
template <int D>
Result<DistributedRun<D>> Solve(const PoseGraph<D>& graph,
                                const PoseGraph<D>& solved,
                                std::span<const RobotId> owner,
                                std::size_t robots,
                                const DistributedOptions& options) {
  if (options.solver == "asapp") {
    solver::AsappOptions asapp = options.asapp;
    asapp.dgs = options.dgs;
    Result<solver::AsappResult<D>> r = solver::SolveAsapp(solved, owner, robots, asapp);
    if (!r.ok()) return r.status();
    DistributedRun<D> run{std::move(r->summary), std::move(r->poses), {}};
    // The additional edges repeat information the graph already has: measure on the graph itself.
    for (const solver::AsappCheckpoint<D>& c : r->checkpoints)
      run.checkpoints.emplace_back(c.time_s, solver::EvaluateCosts<D>(graph, c.poses));
    return run;
  }
  Result<solver::DgsResult<D>> r = solver::SolveDgs(solved, owner, robots, options.dgs);
  if (!r.ok()) return r.status();
  return DistributedRun<D>{std::move(r->summary), std::move(r->poses), {}};
}

}  // namespace

template <int D>
Result<DistributedRun<D>> SolveDistributed(const PoseGraph<D>& graph,
                                           std::span<const RobotId> owner,
                                           std::size_t robots,
                                           const DistributedOptions& options) {
  if (owner.size() != graph.num_vertices()) {
    return Status::InvalidArgument(fmt::format(
        "the partition has {} owners for {} poses", owner.size(), graph.num_vertices()));
  }
  for (RobotId r : owner) {
    if (r >= robots) {
      return Status::InvalidArgument(
          fmt::format("the partition names robot {}, beyond the swarm's {} robots", r, robots));
    }
  }
  std::size_t additional = 0;
  std::optional<PoseGraph<D>> connected;
  if (options.connect_parts || options.dgs.robot_blocks)
    connected = WithAdditionalEdges(graph, owner, robots, &additional);
  Result<DistributedRun<D>> run =
      Solve(graph, connected ? *connected : graph, owner, robots, options);
  if (!run.ok()) return run.status();
  run->summary.distributed.additional_edges = additional;
  // The additional edges repeat information the graph already has: measure on the graph itself.
  const std::vector<Pose<D>> input = graph.Poses();
  run->summary.input = solver::EvaluateCosts<D>(graph, input);
  run->summary.final = solver::EvaluateCosts<D>(graph, run->poses);
  if (options.solver == "dgs") run->summary.initial = run->summary.input;
  return run;
}

void AddConnectPartsFlag(CLI::App* command, DistributedOptions* options) {
  command->add_flag("--connect-parts",
                    options->connect_parts,
                    "dgs/asapp: solve with the connectivity fix's composed edges, as the paper's "
                    "DGS does (bdpgo's needs none)");
}

void AddTimingRunsOptions(CLI::App* command, DistributedOptions* options) {
  command
      ->add_option("--timing-repeats",
                   options->dgs.timing_repeats,
                   "DGS: runs of each solve (the same work and result); each robot's time in "
                   "each round is the median of the runs'")
      ->check(AtLeast(1))
      ->capture_default_str();
  command
      ->add_option("--timing-budget",
                   options->dgs.timing_budget_s,
                   fmt::format("DGS: more runs for a short solve, as many as fit in this many "
                               "seconds of wall time at its first run's, up to {} (0: "
                               "--timing-repeats alone)",
                               solver::DgsOptions::kMaxTimingRuns))
      ->check(AtLeast(0))
      ->capture_default_str();
}

void AddDgsVariantFlags(CLI::App* command, DistributedOptions* options) {
  command->add_flag_callback(
      "--no-flagged-init",
      [options] { options->dgs.flagged_initialization = false; },
      "DGS: use every separator from the first sweep (the paper's DGS starts each stage flagged)");
  command->add_flag("--coarse-correction",
                    options->dgs.coarse_correction,
                    "DGS: before each sweep, move every block's rotations (stage 1) or "
                    "translations (the translation stage, stage 2) by what lowers the stage's "
                    "cost most (a coarse correction; not the paper's DGS)");
  command->add_flag("--translation-stage",
                    options->dgs.translation_stage,
                    "DGS: solve for the translations between the two stages and start stage 2 "
                    "from them with every separator (one factorization; not the paper's DGS)");
}

namespace {

// The chordal cost of residuals of 100 round-off errors of the graph's largest coordinate on
// every edge, weighted as F* weighs them. A noise-free graph's optimum lies far below it (a tree
// of Intel's 149 odometry edges: residuals of a tenth of one, rms); noise lies above it unless it
// is itself within a hundred round-off errors.
template <int D>
double RoundOffFloor(const PoseGraph<D>& graph) {
  double extent = 1.0;  // metres; a rotation's entries are at most 1
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v)
    extent =
        std::max(extent, graph.vertex(v).pose.translation().template lpNorm<Eigen::Infinity>());
  const double residual = 100.0 * std::numeric_limits<double>::epsilon() * extent;
  double weight = 0.0;
  for (EdgeIndex e = 0; e < graph.num_edges(); ++e) {
    const ChordalWeight w = EdgeWeight(graph.edge(e), ChordalWeighting::kSeSync);
    weight += w.kappa + w.tau;
  }
  return weight * residual * residual;
}

}  // namespace

std::optional<double> CentralReference::Gap(double cost) const {
  if (optimum_chordal <= round_off_floor) return std::nullopt;
  return (cost - optimum_chordal) / optimum_chordal;
}

template <int D>
Result<CentralReference> SolveCentralReference(const PoseGraph<D>& graph) {
  PoseGraph<D> copy = graph;
  solver::CentralOptions central;
  central.cost = solver::CostType::kChordal;
  Result<solver::Summary> summary = solver::SolveCentral(&copy, central);
  if (!summary.ok()) return summary.status();
  return CentralReference{summary->final.chordal,
                          summary->time_s + summary->initialization_time_s,
                          RoundOffFloor(graph)};
}

nlohmann::json DistributedJson(const solver::Summary& summary,
                               const std::optional<CentralReference>& reference) {
  const solver::DistributedStatistics& d = summary.distributed;
  // DGS minimizes (and the paper reports) the unit-weight chordal cost, ASAPP the weighted one.
  const bool dgs = summary.solver == "dgs";
  std::vector<double> robot_time_ms;
  for (double t : d.robot_time_s) robot_time_ms.push_back(1e3 * t);
  nlohmann::json j = {
      {"solver", summary.solver},
      {"robots", d.robots},
      {"termination", solver::ToString(summary.termination)},
      {"time_ms", 1e3 * summary.time_s},
      {"utilization", d.Utilization()},
      {"iterations", summary.iterations},
      {"rotation_iterations", d.rotation_iterations},
      {"translation_iterations", d.translation_iterations},
      {"pose_iterations", d.pose_iterations},
      {"robot_time_ms", robot_time_ms},
      {"robot_iterations", d.robot_iterations},
      {"robot_poses", d.robot_poses},
      {"robot_edge_ends", d.robot_edge_ends},
      {"robot_factor_flops", d.robot_factor_flops},
      {"robot_factorizations", d.robot_factorizations},
      {"robot_blocks", d.robot_blocks},
      {"robot_borrowed_poses", d.robot_borrowed_poses},
      {"iteration_imbalance", d.IterationImbalance()},
      {"initial_cost", dgs ? summary.initial.dgs : summary.initial.chordal},
      {"final_cost", dgs ? summary.final.dgs : summary.final.chordal},
      {"input_cost_chordal", summary.input.chordal},
      {"initial_cost_chordal", summary.initial.chordal},
      {"final_cost_chordal", summary.final.chordal},
      {"input_cost_chi2", summary.input.chi2},
      {"final_cost_chi2", summary.final.chi2},
      {"final_cost_dgs", summary.final.dgs},
      {"comm_bytes", d.comm_bytes},
      {"additional_edges", d.additional_edges},
      {"timing_runs", d.timing_runs},
      {"message", summary.message},
  };
  if (reference) {
    j["optimum_chordal"] = reference->optimum_chordal;
    j["central_time_ms"] = 1e3 * reference->time_s;
    // null where F* is zero but for round-off (PrintDistributedSummary says so).
    const std::optional<double> gap = reference->Gap(summary.final.chordal);
    j["chordal_gap"] = gap ? nlohmann::json(*gap) : nlohmann::json(nullptr);
  }
  return j;
}

Status WriteStepTimes(const solver::DistributedStatistics& statistics, const std::string& path) {
  Table table({{"robot", "robot"}, {"step", "step"}, {"ms", "ms"}});
  for (std::size_t r = 0; r < statistics.step_time_s.size(); ++r) {
    const std::vector<double>& steps = statistics.step_time_s[r];
    for (std::size_t k = 0; k < steps.size(); ++k)
      table.AddRow({statistics.robot_ids[r], k, 1e3 * steps[k]});
  }
  return table.WriteCsv(path);
}

void PrintDistributedSummary(const nlohmann::json& j) {
  fmt::print("{}: {}D, {} vertices, {} edges; {} over {} robots ({} partition)\n",
             j["path"].get<std::string>(),
             j["dimension"].get<int>(),
             j["vertices"].get<std::size_t>(),
             j["edges"].get<std::size_t>(),
             j["solver"].get<std::string>(),
             j["robots"].get<std::size_t>(),
             j["partition"].get<std::string>());
  fmt::print(
      "  {}: {} iterations, {:.2f} ms (critical path), utilization {:.1f} %, iteration "
      "imbalance {:.1f} %\n",
      j["termination"].get<std::string>(),
      j["iterations"].get<int>(),
      j["time_ms"].get<double>(),
      100.0 * j["utilization"].get<double>(),
      100.0 * j["iteration_imbalance"].get<double>());
  fmt::print("  cost {:.6g} -> {:.6g}; chordal F {:.6g} -> {:.6g}; chi2 {:.6g} -> {:.6g}\n",
             j["initial_cost"].get<double>(),
             j["final_cost"].get<double>(),
             j["input_cost_chordal"].get<double>(),
             j["final_cost_chordal"].get<double>(),
             j["input_cost_chi2"].get<double>(),
             j["final_cost_chi2"].get<double>());
  fmt::print("  {} bytes exchanged, {} additional edges\n",
             j["comm_bytes"].get<std::size_t>(),
             j["additional_edges"].get<std::size_t>());
  if (j.contains("optimum_chordal")) {
    const nlohmann::json& gap = j["chordal_gap"];
    fmt::print("  central optimum F* {:.6g} in {:.1f} ms; {}\n",
               j["optimum_chordal"].get<double>(),
               j["central_time_ms"].get<double>(),
               gap.is_null() ? std::string("F* is zero but for round-off (the edges agree), so "
                                           "there is no relative gap")
                             : fmt::format("gap {:.3g} %", 100.0 * gap.get<double>()));
  }
}

template Result<DistributedRun<2>> SolveDistributed<2>(const PoseGraph<2>&,
                                                       std::span<const RobotId>,
                                                       std::size_t,
                                                       const DistributedOptions&);
template Result<DistributedRun<3>> SolveDistributed<3>(const PoseGraph<3>&,
                                                       std::span<const RobotId>,
                                                       std::size_t,
                                                       const DistributedOptions&);
template Result<CentralReference> SolveCentralReference<2>(const PoseGraph<2>&);
template Result<CentralReference> SolveCentralReference<3>(const PoseGraph<3>&);

}  // namespace bdpgo::cli

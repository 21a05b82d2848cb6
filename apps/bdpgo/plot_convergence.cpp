// `bdpgo plot --kind convergence`: cost against time for DGS and ASAPP on a scenario's final
// graph.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "distributed_solve.hpp"
#include "plot_layout.hpp"
#include "plots.hpp"
#include "scenario_replay.hpp"
#include "svg.hpp"

namespace bdpgo::cli {
namespace {

// A point of a convergence curve: the swarm's time and the cost it reached.
struct Budgeted {
  double time_s = 0.0;
  double cost = 0.0;
};

// The two curves of a convergence plot, DGS's and ASAPP's, and the central solve they approach.
struct ConvergenceCurves {
  std::vector<std::vector<Budgeted>> curves;  // DGS's, then ASAPP's
  CentralReference central;
};

// Cost against time for DGS and ASAPP on the scenario's final graph and Proposed partition: each
// DGS point is a run of its own with more sweeps per stage, the ASAPP points are one run's
// checkpoints in simulated seconds; the time is what the swarm would take (DGS: the critical
// path; ASAPP: its DGS start plus the simulated time), the cost the chordal one with SE-Sync
// weights.
template <int D>
Result<ConvergenceCurves> MeasureConvergence(const sim::Scenario<D>& scenario,
                                             const PlotOptions& options) {
  const partition::IncrementalOptions& incremental = options.partitioner.incremental;
  const ReplayedGraph<D> replayed =
      ReplayAll(scenario, incremental, partition::PartitionMethod::kProposed);
  const PoseGraph<D>& graph = replayed.graph;
  const std::vector<RobotId>& owners = replayed.owners;
  Result<CentralReference> central = SolveCentralReference(graph);
  if (!central.ok()) return central.status();
  ConvergenceCurves result{.curves = std::vector<std::vector<Budgeted>>(2), .central = *central};
  for (int sweeps : {1, 2, 3, 5, 8, 13, 21, 34, 55, 100}) {
    DistributedOptions o;
    o.dgs.weighting = ChordalWeighting::kSeSync;
    o.dgs.max_iterations = sweeps;
    o.dgs.rotation_threshold = o.dgs.pose_threshold = 1e-12;  // spend the whole budget
    Result<DistributedRun<D>> r = SolveDistributed(graph, owners, incremental.num_parts, o);
    if (!r.ok()) return r.status();
    result.curves[0].push_back({r->summary.time_s, r->summary.final.chordal});
  }
  // One ASAPP run, its cost recorded along the way; the time adds its DGS start.
  DistributedOptions o;
  o.solver = "asapp";
  // SolveDistributed starts ASAPP with o.dgs, not o.asapp.dgs.
  o.dgs.weighting = ChordalWeighting::kSeSync;
  o.asapp.time_budget_s = options.time_budget_s;
  for (double fraction : {0.02, 0.04, 0.1, 0.2, 0.4})
    o.asapp.checkpoints_s.push_back(fraction * options.time_budget_s);
  Result<DistributedRun<D>> r = SolveDistributed(graph, owners, incremental.num_parts, o);
  if (!r.ok()) return r.status();
  const double start_s = r->summary.initialization_time_s;
  for (const auto& [time_s, costs] : r->checkpoints)
    result.curves[1].push_back({start_s + time_s, costs.chordal});
  result.curves[1].push_back({start_s + r->summary.time_s, r->summary.final.chordal});
  return result;
}

// The curves as gaps to the central F*, on log–log axes, with the central solve's point.
Status DrawConvergence(const ConvergenceCurves& measured, const PlotOptions& options) {
  const CentralReference& central = measured.central;
  if (!central.Gap(central.optimum_chordal)) {
    return Status::InvalidArgument(fmt::format(
        "{}: the central optimum F* = {:g} is zero but for round-off (the edges agree), so there "
        "is no gap to F* to draw",
        options.path,
        central.optimum_chordal));
  }
  const auto gap = [&](double cost) { return std::log10(std::max(*central.Gap(cost), 1e-6)); };
  double min_x = std::log10(central.time_s), max_x = min_x, min_y = -6.0, max_y = -6.0;
  for (const auto& curve : measured.curves) {
    for (const Budgeted& p : curve) {
      min_x = std::min(min_x, std::log10(p.time_s));
      max_x = std::max(max_x, std::log10(p.time_s));
      min_y = std::min(min_y, gap(p.cost));
      max_y = std::max(max_y, gap(p.cost));
    }
  }
  constexpr double kChart = 420.0;
  constexpr double kMargin = 70.0;
  Svg svg(kChart + 2 * kMargin + 140, kChart + 140);
  DrawTitle(&svg,
            (kChart + 2 * kMargin + 140) / 2,
            options.path,
            fmt::format("cost against time, {} robots (Proposed partition)",
                        options.partitioner.incremental.num_parts));
  const Panel panel(kMargin,
                    50,
                    kChart,
                    kChart,
                    min_x - 0.1,
                    max_x + 0.1,
                    min_y - 0.2,
                    max_y + 0.2,
                    Panel::Aspect::kFill);
  const char* names[] = {"DGS (sweeps per stage)", "ASAPP (simulated s)"};
  for (std::size_t c = 0; c < measured.curves.size(); ++c) {
    std::vector<std::pair<double, double>> line;
    for (const Budgeted& p : measured.curves[c]) {
      line.emplace_back(panel.X(std::log10(p.time_s)), panel.Y(gap(p.cost)));
      svg.Circle(line.back().first, line.back().second, 3, PartColour(c));
    }
    svg.Polyline(line, PartColour(c), 1.5);
    svg.Rect(kMargin + kChart + 20, 70 + 20.0 * static_cast<double>(c), 14, 4, PartColour(c));
    svg.Text(kMargin + kChart + 38, 76 + 20.0 * static_cast<double>(c), names[c], 11);
  }
  svg.Circle(panel.X(std::log10(central.time_s)), panel.Y(-6.0), 4, "#000000");
  svg.Circle(kMargin + kChart + 27, 112, 4, "#000000");
  svg.Text(kMargin + kChart + 38, 116, "central (Ceres; reaches F*)", 11);
  panel.Axes(&svg, "log10 time (s)", "log10 (F - F*) / F*");
  return svg.Write(options.output);
}

}  // namespace

template <int D>
Status PlotConvergence(const sim::Scenario<D>& scenario, const PlotOptions& options) {
  Result<ConvergenceCurves> measured = MeasureConvergence(scenario, options);
  if (!measured.ok()) return measured.status();
  return DrawConvergence(*measured, options);
}

template Status PlotConvergence<2>(const sim::Scenario<2>&, const PlotOptions&);
template Status PlotConvergence<3>(const sim::Scenario<3>&, const PlotOptions&);

}  // namespace bdpgo::cli

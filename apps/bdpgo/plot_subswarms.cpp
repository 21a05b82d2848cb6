// `bdpgo plot --kind subswarms`: the paper's Fig. 4, the sub-swarms of a split over an ad hoc
// network.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <bdpgo/sim/swarm_simulation.hpp>

#include "plot_layout.hpp"
#include "plots.hpp"
#include "svg.hpp"

namespace bdpgo::cli {
namespace {

// The scenario's swarm run over an ad hoc network of the options' range, once per method.
template <int D>
Result<std::vector<sim::SimulationReport>> SimulateSplits(
    const sim::Scenario<D>& scenario,
    const PlotOptions& options,
    const std::vector<swarm::AgentMethod>& methods) {
  std::vector<sim::SimulationReport> reports;
  for (swarm::AgentMethod method : methods) {
    sim::SimulationOptions simulation;
    simulation.agent.method = method;
    simulation.network.mode = sim::NetworkMode::kAdhoc;
    simulation.network.range_m = options.range_m;
    simulation.network.seed = options.partitioner.scenario.seed;
    simulation.central_reference = false;
    Result<sim::SimulationReport> report = sim::SimulateSwarm(scenario, simulation, {});
    if (!report.ok()) return report.status();
    reports.push_back(std::move(*report));
  }
  return reports;
}

// One sub-swarm's panel: the graph it holds, its keyframes coloured by the robot that made them,
// the rest faint.
template <int D>
void DrawSubswarm(const sim::Scenario<D>& scenario,
                  const Layout& layout,
                  const sim::SubswarmReport& sub,
                  const Panel& panel,
                  Svg* svg) {
  const std::size_t total = scenario.graph.num_vertices();
  std::vector<bool> held(total, false);
  for (KeyframeId id : sub.keyframe_ids) {
    if (const std::optional<VertexIndex> v = scenario.graph.FindVertex(id)) held[*v] = true;
  }
  for (const Edge<D>& e : scenario.graph.edges()) {
    const bool in = held[e.from] && held[e.to];
    svg->Line(panel.X(layout.points[e.from].x),
              panel.Y(layout.points[e.from].y),
              panel.X(layout.points[e.to].x),
              panel.Y(layout.points[e.to].y),
              in ? "#555555" : "#dddddd",
              in ? 0.5 : 0.4,
              in ? 0.6 : 0.5);
  }
  for (VertexIndex v = 0; v < total; ++v) {
    if (held[v])
      svg->Circle(panel.X(layout.points[v].x),
                  panel.Y(layout.points[v].y),
                  1.6,
                  PartColour(scenario.graph.vertex(v).id.robot()));
  }
  panel.Axes(svg, "x (m)", "y (m)");
}

}  // namespace

// The paper's Fig. 4: the swarm splits over an ad hoc network; each sub-swarm's graph at the end,
// a row per method.
template <int D>
Status PlotSubswarms(const sim::Scenario<D>& scenario, const PlotOptions& options) {
  const Layout layout = LayOut(scenario);
  const std::vector<swarm::AgentMethod> methods = {swarm::AgentMethod::kBaseline,
                                                   swarm::AgentMethod::kProposed};
  Result<std::vector<sim::SimulationReport>> reports = SimulateSplits(scenario, options, methods);
  if (!reports.ok()) return reports.status();
  std::size_t columns = 1;
  for (const sim::SimulationReport& report : *reports)
    columns = std::max(columns, report.subswarms.size());
  constexpr double kPanel = 300.0;
  constexpr double kMargin = 60.0;
  const double width = kMargin + static_cast<double>(columns) * (kPanel + kMargin);
  const std::size_t robots = options.partitioner.incremental.num_parts;
  Svg svg(std::max(width, kMargin + 900.0),
          60 + 2 * (kPanel + 90) + 20 * std::ceil(static_cast<double>(robots) / 10.0));
  DrawTitle(&svg,
            width / 2,
            options.path,
            fmt::format("sub-swarms at the end, ad hoc network, range {:g} m", options.range_m));
  for (std::size_t m = 0; m < reports->size(); ++m) {
    const double top = 70 + static_cast<double>(m) * (kPanel + 90);
    for (std::size_t c = 0; c < (*reports)[m].subswarms.size(); ++c) {
      const sim::SubswarmReport& sub = (*reports)[m].subswarms[c];
      const double left = kMargin + static_cast<double>(c) * (kPanel + kMargin);
      std::string members;
      for (RobotId r : sub.members) members += (members.empty() ? "" : ",") + std::to_string(r);
      svg.Text(left + kPanel / 2,
               top - 10,
               fmt::format("{}: robots {{{}}}, {} of {} keyframes",
                           swarm::ToString(methods[m]),
                           members,
                           sub.keyframes,
                           scenario.graph.num_vertices()),
               11,
               "middle",
               true);
      DrawSubswarm(
          scenario,
          layout,
          sub,
          Panel(left, top, kPanel, kPanel, layout.lo.x, layout.hi.x, layout.lo.y, layout.hi.y),
          &svg);
    }
  }
  DrawRobotLegend(
      &svg, kMargin, 70 + 2 * (kPanel + 90) - 40, robots, "keyframes by the robot that made them");
  return svg.Write(options.output);
}

template Status PlotSubswarms<2>(const sim::Scenario<2>&, const PlotOptions&);
template Status PlotSubswarms<3>(const sim::Scenario<3>&, const PlotOptions&);

}  // namespace bdpgo::cli

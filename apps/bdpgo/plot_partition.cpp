// `bdpgo plot --kind partition`: the final partition of a swarm scenario, drawn as the pose graph
// coloured by part in the style of the paper's Fig. 3, with Baseline and Proposed side by side by
// default.
#include <cmath>

#include <fmt/format.h>

#include <bdpgo/core/assert.hpp>
#include <bdpgo/partition/metrics.hpp>

#include "plot_layout.hpp"
#include "plots.hpp"
#include "scenario_replay.hpp"
#include "svg.hpp"

namespace bdpgo::cli {
namespace {

struct PanelData {
  std::string title;
  std::vector<partition::PartId> labels;  // by scenario vertex
  partition::PartitionMetrics metrics;
};

template <int D>
PanelData PartitionWith(const sim::Scenario<D>& scenario,
                        partition::IncrementalOptions options,
                        partition::PartitionMethod method) {
  options.method = method;
  ScenarioReplay<D> replay(scenario, options);
  while (!replay.Done()) replay.Step();
  PanelData panel;
  panel.title = partition::ToString(method);
  panel.labels = replay.LabelsByScenarioVertex();
  panel.metrics = replay.Metrics();
  return panel;
}

template <int D>
void DrawPanel(Svg* svg,
               const Panel& panel,
               const sim::Scenario<D>& scenario,
               const std::vector<Point>& points,
               const PanelData& data) {
  for (const Edge<D>& e : scenario.graph.edges()) {
    const bool cut = data.labels[e.from] != data.labels[e.to];
    svg->Line(panel.X(points[e.from].x),
              panel.Y(points[e.from].y),
              panel.X(points[e.to].x),
              panel.Y(points[e.to].y),
              cut ? "#000000" : "#999999",
              cut ? 0.6 : 0.4,
              cut ? 0.5 : 0.35);
  }
  for (std::size_t v = 0; v < points.size(); ++v) {
    svg->Circle(panel.X(points[v].x), panel.Y(points[v].y), 1.8, PartColour(data.labels[v]));
  }
}

}  // namespace

template <int D>
Status PlotPartition(const sim::Scenario<D>& scenario, const PlotOptions& options) {
  const Layout layout = LayOut(scenario);
  const std::vector<Point>& points = layout.points;
  const Point lo = layout.lo;
  const Point hi = layout.hi;
  std::vector<partition::PartitionMethod> methods;
  if (options.method == "both") {
    methods = {partition::PartitionMethod::kBaseline, partition::PartitionMethod::kProposed};
  } else {
    partition::PartitionMethod method{};
    const bool known = partition::FromString(options.method, &method);
    BDPGO_ASSERT(known, "the parser checks the choices");
    methods = {method};
  }
  constexpr double kPanel = 420.0;
  constexpr double kMargin = 60.0;
  const std::size_t robots = options.partitioner.incremental.num_parts;
  const double legend_rows = std::ceil(static_cast<double>(robots) / 10.0);
  const double width = kMargin + static_cast<double>(methods.size()) * (kPanel + kMargin);
  Svg svg(width, 110.0 + kPanel + 40.0 + 18.0 * legend_rows);
  DrawTitle(
      &svg,
      width / 2,
      options.path,
      fmt::format(
          "{} keyframes, {} robots — final partition", scenario.graph.num_vertices(), robots));
  for (std::size_t m = 0; m < methods.size(); ++m) {
    const PanelData data = PartitionWith(scenario, options.partitioner.incremental, methods[m]);
    const double left = kMargin + static_cast<double>(m) * (kPanel + kMargin);
    const Panel panel(left, 80, kPanel, kPanel, lo.x, hi.x, lo.y, hi.y);
    svg.Text(left + kPanel / 2, 50, data.title, 13, "middle", true);
    svg.Text(left + kPanel / 2,
             68,
             fmt::format("imbalance {:.2f}, cut {:.3f}, volume {:.3f}",
                         data.metrics.imbalance,
                         data.metrics.cut,
                         data.metrics.volume),
             11,
             "middle");
    DrawPanel(&svg, panel, scenario, points, data);
    panel.Axes(&svg, D == 2 ? "x (m)" : "projected x (m)", D == 2 ? "y (m)" : "projected z (m)");
  }
  DrawRobotLegend(&svg, kMargin, 80 + kPanel + 52, robots, "black: cut edges");
  return svg.Write(options.output);
}

template Status PlotPartition<2>(const sim::Scenario<2>&, const PlotOptions&);
template Status PlotPartition<3>(const sim::Scenario<3>&, const PlotOptions&);

}  // namespace bdpgo::cli

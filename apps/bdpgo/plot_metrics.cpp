// `bdpgo plot --kind metrics`: the partition metrics over a scenario's run, a line per method.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "partition_run.hpp"
#include "plot_layout.hpp"
#include "plots.hpp"
#include "svg.hpp"

namespace bdpgo::cli {
namespace {

// One chart of a partition metric over the run, a line per method.
struct MetricChart {
  const char* title;
  double (*value)(const partition::PartitionMetrics&);
};

}  // namespace

template <int D>
Status PlotMetrics(const sim::Scenario<D>& scenario, const PlotOptions& options) {
  const std::vector<partition::PartitionMethod> methods = {partition::PartitionMethod::kBaseline,
                                                           partition::PartitionMethod::kNoFennel,
                                                           partition::PartitionMethod::kProposed};
  std::vector<RunSummary> runs;
  for (partition::PartitionMethod method : methods) {
    partition::IncrementalOptions incremental = options.partitioner.incremental;
    incremental.method = method;
    runs.push_back(RunPartitionScenario(scenario, incremental));
  }
  const MetricChart charts[] = {
      {"log10 imbalance",
       [](const partition::PartitionMetrics& m) { return std::log10(std::max(m.imbalance, 1.0)); }},
      {"cut", [](const partition::PartitionMetrics& m) { return m.cut; }},
      {"volume", [](const partition::PartitionMetrics& m) { return m.volume; }}};
  constexpr double kChart = 300.0;
  constexpr double kMargin = 70.0;
  const double width = kMargin + 3 * (kChart + kMargin);
  Svg svg(width, 70 + kChart + 75);
  DrawTitle(&svg,
            width / 2,
            options.path,
            fmt::format("partition metrics over the run, {} robots",
                        options.partitioner.incremental.num_parts));
  const double keyframes = static_cast<double>(scenario.graph.num_vertices());
  for (std::size_t c = 0; c < 3; ++c) {
    double top = 0.0;
    for (const RunSummary& run : runs)
      for (const TraceStep& step : run.trace) top = std::max(top, charts[c].value(step.metrics));
    const double left = kMargin + static_cast<double>(c) * (kChart + kMargin);
    const Panel panel(
        left, 70, kChart, kChart, 0.0, keyframes, 0.0, top * 1.05 + 1e-9, Panel::Aspect::kFill);
    svg.Text(left + kChart / 2, 60, charts[c].title, 13, "middle", true);
    for (std::size_t m = 0; m < runs.size(); ++m) {
      std::vector<std::pair<double, double>> line;
      for (const TraceStep& step : runs[m].trace) {
        line.emplace_back(panel.X(static_cast<double>(step.keyframes)),
                          panel.Y(charts[c].value(step.metrics)));
      }
      svg.Polyline(line, PartColour(m), 1.5);
    }
    panel.Axes(&svg, "keyframes", charts[c].title);
  }
  for (std::size_t m = 0; m < methods.size(); ++m) {
    const double x = kMargin + static_cast<double>(m) * 120.0;
    svg.Rect(x, 70 + kChart + 50, 14, 4, PartColour(m));
    svg.Text(x + 18, 70 + kChart + 56, partition::ToString(methods[m]), 11);
  }
  return svg.Write(options.output);
}

template Status PlotMetrics<2>(const sim::Scenario<2>&, const PlotOptions&);
template Status PlotMetrics<3>(const sim::Scenario<3>&, const PlotOptions&);

}  // namespace bdpgo::cli

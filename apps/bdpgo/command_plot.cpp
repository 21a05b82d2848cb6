// `bdpgo plot`: the final partition of a swarm scenario, drawn as the pose graph coloured by part
// in the style of the paper's Fig. 3, with Baseline and Proposed side by side by default. 2D
// graphs are drawn top-down; 3D ones in an axonometric projection. Positions are the chordal
// initialization of the graph (close to its optimum), so the shape is readable even when the
// dataset's initial values drift.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <fmt/format.h>

#include <bdpgo/partition/metrics.hpp>
#include <bdpgo/sim/swarm_simulation.hpp>
#include <bdpgo/solver/chordal_initialization.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "distributed_solve.hpp"
#include "partition_run.hpp"
#include "partitioner_options.hpp"
#include "scenario_replay.hpp"
#include "svg.hpp"

namespace bdpgo::cli {
namespace {

struct PlotOptions {
  std::string path;
  std::string kind = "partition";
  std::string method = "both";
  double range_m = 10.0;       // subswarms: the ad hoc radio range
  double time_budget_s = 0.5;  // convergence: ASAPP's simulated seconds
  std::string output;
  PartitionerOptions partitioner;
  io::ReadOptions read;
};

struct Point {
  double x = 0.0;
  double y = 0.0;
};

// Top-down for 2D; for 3D, turned 30° about z and tilted 30° towards the viewer.
template <int D>
Point Project(const Pose<D>& pose) {
  const auto& t = pose.translation();
  if constexpr (D == 2) {
    return {t.x(), t.y()};
  } else {
    const double a = M_PI / 6.0;
    const double e = M_PI / 6.0;
    const double u = t.x() * std::cos(a) - t.y() * std::sin(a);
    const double depth = t.x() * std::sin(a) + t.y() * std::cos(a);
    return {u, depth * std::sin(e) + t.z() * std::cos(e)};
  }
}

// Positions of the scenario's vertices in the plot's plane, and their bounding box.
struct Layout {
  std::vector<Point> points;
  Point lo, hi;
};

template <int D>
Layout LayOut(const sim::Scenario<D>& scenario) {
  Result<std::vector<Pose<D>>> chordal = solver::ChordalInitialization(scenario.graph);
  const std::vector<Pose<D>> poses = chordal.ok() ? *chordal : scenario.graph.Poses();
  Layout layout;
  layout.lo = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  layout.hi = {-layout.lo.x, -layout.lo.y};
  for (const Pose<D>& pose : poses) {
    const Point p = Project(pose);
    layout.points.push_back(p);
    layout.lo = {std::min(layout.lo.x, p.x), std::min(layout.lo.y, p.y)};
    layout.hi = {std::max(layout.hi.x, p.x), std::max(layout.hi.y, p.y)};
  }
  return layout;
}

// A colour swatch per robot, ten to a row, and a note after the first row.
void DrawRobotLegend(Svg* svg, double left, double top, std::size_t robots, const char* note) {
  for (std::size_t r = 0; r < robots; ++r) {
    const double x = left + static_cast<double>(r % 10) * 70.0;
    const double y = top + 18.0 * static_cast<double>(r / 10);
    svg->Rect(x, y - 9, 10, 10, PartColour(r));
    svg->Text(x + 14, y, fmt::format("robot {}", r), 11);
  }
  svg->Text(left + 10 * 70.0, top, note, 11);
}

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

template <int D>
Status Plot(const sim::Scenario<D>& scenario, const PlotOptions& options) {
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
  svg.Text(width / 2,
           24,
           fmt::format("{}: {} keyframes, {} robots — final partition",
                       std::filesystem::path(options.path).filename().string(),
                       scenario.graph.num_vertices(),
                       robots),
           15,
           "middle",
           true);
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

// One chart of a partition metric over the run, a line per method.
struct MetricChart {
  const char* title;
  double (*value)(const partition::PartitionMetrics&);
};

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
  svg.Text(width / 2,
           24,
           fmt::format("{}: partition metrics over the run, {} robots",
                       std::filesystem::path(options.path).filename().string(),
                       options.partitioner.incremental.num_parts),
           15,
           "middle",
           true);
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
  svg.Text(width / 2,
           24,
           fmt::format("{}: sub-swarms at the end, ad hoc network, range {:g} m",
                       std::filesystem::path(options.path).filename().string(),
                       options.range_m),
           15,
           "middle",
           true);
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
  const double optimum = central.optimum_chordal;
  const auto gap = [&](double cost) {
    return std::log10(std::max((cost - optimum) / optimum, 1e-6));
  };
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
  svg.Text((kChart + 2 * kMargin + 140) / 2,
           24,
           fmt::format("{}: cost against time, {} robots (Proposed partition)",
                       std::filesystem::path(options.path).filename().string(),
                       options.partitioner.incremental.num_parts),
           15,
           "middle",
           true);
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

template <int D>
Status PlotConvergence(const sim::Scenario<D>& scenario, const PlotOptions& options) {
  Result<ConvergenceCurves> measured = MeasureConvergence(scenario, options);
  if (!measured.ok()) return measured.status();
  return DrawConvergence(*measured, options);
}

int RunPlot(PlotOptions options) {
  if (options.method != "both") {
    partition::PartitionMethod method{};
    if (!partition::FromString(options.method, &method)) {
      return ReportError(Status::InvalidArgument(fmt::format("--method {}", options.method)));
    }
    options.partitioner.incremental.method = method;
  }
  if (const Status s = FinishPartitionerOptions(&options.partitioner); !s.ok())
    return ReportError(s);
  Result<sim::AnyScenario> scenario =
      LoadScenario(options.path, options.read, &options.partitioner);
  if (!scenario.ok()) return ReportError(scenario.status());
  const Status s = std::visit(
      [&](const auto& sc) {
        if (options.kind == "metrics") return PlotMetrics(sc, options);
        if (options.kind == "subswarms") return PlotSubswarms(sc, options);
        if (options.kind == "convergence") return PlotConvergence(sc, options);
        return Plot(sc, options);
      },
      *scenario);
  if (!s.ok()) return ReportError(s);
  fmt::print("wrote {}\n", options.output);
  return kExitOk;
}

}  // namespace

void AddPlotCommand(CLI::App* app, int* exit_code) {
  auto options = std::make_shared<PlotOptions>();
  CLI::App* command = app->add_subcommand(
      "plot",
      "Draw the final partition of a swarm scenario, coloured by robot (the paper's Fig. 3)\n"
      "  e.g. bdpgo plot ../shared/datasets/torus3D.g2o --robots 10 -o torus.svg\n"
      "       bdpgo plot intel.g2o --method proposed -o intel.png\n"
      "       bdpgo plot intel.g2o --kind metrics -o intel_metrics.svg\n"
      "       bdpgo plot intel.g2o --kind subswarms --seed 2 -o intel_split.png");
  command->add_option("path", options->path, "g2o file, multi-robot folder, or scenario file")
      ->required();
  command
      ->add_option("--kind",
                   options->kind,
                   "partition: the final parts on the graph; metrics: imbalance, cut and volume "
                   "after every keyframe, Baseline, NoFennel and Proposed; subswarms: each "
                   "sub-swarm's graph after a simulation over an ad hoc network (Fig. 4); "
                   "convergence: cost against time for DGS and ASAPP")
      ->check(CLI::IsMember({"partition", "metrics", "subswarms", "convergence"}))
      ->capture_default_str();
  std::vector<std::string> methods = partition::PartitionMethodNames();
  methods.push_back("both");
  command
      ->add_option("--method", options->method, "A partition method, or both (Baseline, Proposed)")
      ->check(CLI::IsMember(methods))
      ->capture_default_str();
  command->add_option("--range", options->range_m, "subswarms: the ad hoc radio range, m")
      ->capture_default_str();
  command
      ->add_option("--time-budget", options->time_budget_s, "convergence: ASAPP simulated seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("-o,--output", options->output, "OUT.svg, or OUT.png (rsvg-convert)")
      ->required();
  AddPartitionerOptions(command, &options->partitioner);
  command->callback([options, exit_code] { *exit_code = RunPlot(*options); });
}

}  // namespace bdpgo::cli

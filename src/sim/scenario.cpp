#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include <bdpgo/core/enum_names.hpp>
#include <bdpgo/core/rng.hpp>
#include <bdpgo/sim/scenario.hpp>
#include <bdpgo/solver/chordal_initialization.hpp>

#include "sim/delivery.hpp"
#include "sim/path_cover.hpp"

namespace bdpgo::sim {
namespace {

constexpr EnumNames<OdometrySource, 2> kOdometrySourceNames = {{
    {OdometrySource::kChordal, "chordal"},
    {OdometrySource::kInitial, "initial"},
}};

constexpr EnumNames<PathCover, 2> kPathCoverNames = {{
    {PathCover::kWalk, "walk"},
    {PathCover::kDepthFirst, "depth-first"},
}};

// Path lengths summing to n: log-uniform weights in [1, ratio] with both ends present, each at
// least min_length, assigned to robots in a seeded random order.
std::vector<std::size_t> PathLengths(std::size_t n, const ScenarioOptions& options, Rng* rng) {
  const auto robots = static_cast<std::size_t>(options.robots);
  std::vector<double> weights(robots);
  for (std::size_t r = 0; r < robots; ++r) {
    const double u = r == 0 ? 0.0 : (r == 1 ? 1.0 : rng->Uniform());
    weights[r] = std::pow(options.length_ratio, u);
  }
  for (std::size_t i = robots; i > 1; --i) std::swap(weights[i - 1], weights[rng->UniformIndex(i)]);
  const auto min_length = static_cast<std::size_t>(options.min_path_length);
  const std::size_t spare = n - robots * min_length;
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  std::vector<std::size_t> lengths(robots);
  std::size_t assigned = 0;
  for (std::size_t r = 0; r < robots; ++r) {
    lengths[r] = min_length + static_cast<std::size_t>(std::floor(spare * weights[r] / total));
    assigned += lengths[r];
  }
  // The rounding remainder goes to the longest path.
  lengths[std::max_element(weights.begin(), weights.end()) - weights.begin()] += n - assigned;
  return lengths;
}

template <int D>
Information<D> MeanOdometryInformation(const PoseGraph<D>& dataset) {
  Information<D> sum = Information<D>::Zero();
  std::size_t count = 0;
  for (const Edge<D>& e : dataset.edges()) {
    if (e.kind != EdgeKind::kOdometry) continue;
    sum += e.information;
    ++count;
  }
  return count == 0 ? Information<D>::Identity() : Information<D>(sum / static_cast<double>(count));
}

}  // namespace

const char* ToString(OdometrySource source) { return NameOf(kOdometrySourceNames, source); }
bool FromString(std::string_view name, OdometrySource* source) {
  return ValueOf(kOdometrySourceNames, name, source);
}
const char* ToString(PathCover cover) { return NameOf(kPathCoverNames, cover); }
bool FromString(std::string_view name, PathCover* cover) {
  return ValueOf(kPathCoverNames, name, cover);
}

Status ScenarioOptions::Validate() const {
  if (robots < 1 || robots > static_cast<int>(KeyframeId::kMaxRobot) + 1) {
    return Status::InvalidArgument(fmt::format("robots = {} must be in [1, 256]", robots));
  }
  if (!(rate > 0.0) || !std::isfinite(rate))
    return Status::InvalidArgument(fmt::format("rate = {:g} must be > 0", rate));
  if (!(length_ratio >= 1.0) || !std::isfinite(length_ratio)) {
    return Status::InvalidArgument(fmt::format("length_ratio = {:g} must be >= 1", length_ratio));
  }
  if (min_path_length < 1) {
    return Status::InvalidArgument(
        fmt::format("min_path_length = {} must be >= 1", min_path_length));
  }
  return Status::Ok();
}

namespace {

template <int D>
Result<std::vector<Pose<D>>> OdometryPoses(const PoseGraph<D>& dataset,
                                           const ScenarioOptions& options,
                                           const PoseGraph<D>* ground_truth) {
  if (ground_truth != nullptr) return ground_truth->Poses();
  if (options.odometry_source == OdometrySource::kInitial) return dataset.Poses();
  return solver::ChordalInitialization(dataset, ChordalWeighting::kSeSync);
}

// Whether the dataset (and the ground truth, if given) can make the scenario `options` ask for.
template <int D>
Status CheckScenarioInputs(const PoseGraph<D>& dataset,
                           const ScenarioOptions& options,
                           const PoseGraph<D>* ground_truth) {
  BDPGO_RETURN_IF_ERROR(options.Validate());
  const std::size_t n = dataset.num_vertices();
  const std::size_t needed = static_cast<std::size_t>(options.robots) * options.min_path_length;
  if (n < needed) {
    return Status::InvalidArgument(
        fmt::format("the dataset has {} vertices; {} robots with paths of at least {} need {}",
                    n,
                    options.robots,
                    options.min_path_length,
                    needed));
  }
  if (ground_truth != nullptr && ground_truth->num_vertices() != n) {
    return Status::InvalidArgument(fmt::format(
        "the ground truth has {} vertices, the dataset {}", ground_truth->num_vertices(), n));
  }
  return Status::Ok();
}

// Where each dataset vertex went in the scenario's graph, and when each keyframe comes.
struct PathPlacement {
  std::vector<VertexIndex> scenario_index;  // by dataset vertex
  std::vector<double> time;                 // by scenario vertex, seconds
};

// The vertices, robot by robot along the traversal order, each path's keyframes evenly spaced
// over the time the longest path takes.
template <int D>
PathPlacement AddPathVertices(const PoseGraph<D>& dataset,
                              const std::vector<VertexIndex>& order,
                              Scenario<D>* scenario) {
  const std::size_t n = dataset.num_vertices();
  PathPlacement placement{std::vector<VertexIndex>(n), std::vector<double>(n)};
  const double span = static_cast<double>(*std::max_element(scenario->path_lengths.begin(),
                                                            scenario->path_lengths.end())) /
                      scenario->options.rate;
  std::size_t position = 0;
  for (RobotId robot = 0; robot < scenario->path_lengths.size(); ++robot) {
    const std::size_t length = scenario->path_lengths[robot];
    for (std::size_t k = 0; k < length; ++k, ++position) {
      const VertexIndex source = order[position];
      const VertexIndex v =
          *scenario->graph.AddVertex(KeyframeId(robot, k), dataset.vertex(source).pose);
      placement.scenario_index[source] = v;
      scenario->source_vertex.push_back(source);
      placement.time[v] = static_cast<double>(k + 1) * span / static_cast<double>(length);
    }
  }
  return placement;
}

template <int D>
Status AddDatasetEdges(const PoseGraph<D>& dataset,
                       const std::vector<VertexIndex>& scenario_index,
                       Scenario<D>* scenario) {
  for (const Edge<D>& e : dataset.edges()) {
    Edge<D> renamed = e;
    renamed.from = scenario_index[e.from];
    renamed.to = scenario_index[e.to];
    renamed.kind = ClassifyEdge(scenario->graph.vertex(renamed.from).id,
                                scenario->graph.vertex(renamed.to).id);
    BDPGO_RETURN_IF_ERROR(scenario->graph.AddEdge(renamed).status());
  }
  return Status::Ok();
}

// An odometry edge for each step of a path between dataset vertices that share no edge, measured
// between their `poses`.
template <int D>
Status AddStepOdometry(const PoseGraph<D>& dataset,
                       const Adjacency& adjacency,
                       const std::vector<VertexIndex>& order,
                       const std::vector<VertexIndex>& scenario_index,
                       const std::vector<Pose<D>>& poses,
                       Scenario<D>* scenario) {
  const Information<D> odometry_information = MeanOdometryInformation(dataset);
  std::size_t position = 0;
  for (std::size_t length : scenario->path_lengths) {
    for (std::size_t k = 0; k + 1 < length; ++k, ++position) {
      const VertexIndex a = order[position];
      const VertexIndex b = order[position + 1];
      if (std::binary_search(adjacency.targets.begin() + adjacency.offsets[a],
                             adjacency.targets.begin() + adjacency.offsets[a + 1],
                             b)) {
        continue;
      }
      Edge<D> step;
      step.from = scenario_index[a];
      step.to = scenario_index[b];
      step.measurement = poses[a].Between(poses[b]);
      step.information = odometry_information;
      step.kind = EdgeKind::kOdometry;
      BDPGO_RETURN_IF_ERROR(scenario->graph.AddEdge(step).status());
      ++scenario->added_odometry_edges;
    }
    ++position;  // the step from one robot's last keyframe to the next robot's first is no step
  }
  return Status::Ok();
}

// The keyframes merged by time (ties by keyframe id), each edge with the later of its keyframes.
template <int D>
void MergeStream(const std::vector<double>& time, Scenario<D>* scenario) {
  const std::size_t n = time.size();
  std::vector<VertexIndex> by_time(n);
  std::iota(by_time.begin(), by_time.end(), VertexIndex{0});
  std::stable_sort(by_time.begin(), by_time.end(), [&](VertexIndex a, VertexIndex b) {
    if (time[a] != time[b]) return time[a] < time[b];
    return scenario->graph.vertex(a).id < scenario->graph.vertex(b).id;
  });
  scenario->stream.resize(n);
  for (std::size_t i = 0; i < n; ++i) scenario->stream[i] = {time[by_time[i]], by_time[i], {}};
  detail::DeliverEdges(scenario);
}

}  // namespace

template <int D>
Result<Scenario<D>> MakeScenario(const PoseGraph<D>& dataset,
                                 const ScenarioOptions& options,
                                 const PoseGraph<D>* ground_truth) {
  BDPGO_RETURN_IF_ERROR(CheckScenarioInputs(dataset, options, ground_truth));
  Rng rng(options.seed);
  const Adjacency adjacency = BuildAdjacency(dataset);
  const std::vector<VertexIndex> order = detail::PathCoverOrder(adjacency, options.paths, &rng);
  Scenario<D> scenario;
  scenario.options = options;
  scenario.path_lengths = PathLengths(dataset.num_vertices(), options, &rng);
  const PathPlacement placement = AddPathVertices(dataset, order, &scenario);
  BDPGO_RETURN_IF_ERROR(AddDatasetEdges(dataset, placement.scenario_index, &scenario));
  Result<std::vector<Pose<D>>> poses = OdometryPoses(dataset, options, ground_truth);
  if (!poses.ok()) return poses.status();
  BDPGO_RETURN_IF_ERROR(
      AddStepOdometry(dataset, adjacency, order, placement.scenario_index, *poses, &scenario));
  MergeStream(placement.time, &scenario);
  return scenario;
}

namespace detail {

template <int D>
void DeliverEdges(Scenario<D>* scenario) {
  std::vector<std::size_t> stream_position(scenario->graph.num_vertices());
  for (std::size_t i = 0; i < scenario->stream.size(); ++i) {
    stream_position[scenario->stream[i].vertex] = i;
    scenario->stream[i].edges.clear();
  }
  for (EdgeIndex e = 0; e < scenario->graph.num_edges(); ++e) {
    const Edge<D>& edge = scenario->graph.edge(e);
    scenario->stream[std::max(stream_position[edge.from], stream_position[edge.to])]
        .edges.push_back(e);
  }
}

template void DeliverEdges<2>(Scenario<2>*);
template void DeliverEdges<3>(Scenario<3>*);

}  // namespace detail

Result<AnyScenario> MakeAnyScenario(const AnyPoseGraph& dataset, const ScenarioOptions& options) {
  return std::visit(
      [&](const auto& graph) -> Result<AnyScenario> {
        auto scenario = MakeScenario(graph, options);
        if (!scenario.ok()) return scenario.status();
        return AnyScenario(std::move(scenario).value());
      },
      dataset);
}

template Result<Scenario<2>> MakeScenario<2>(const PoseGraph<2>&,
                                             const ScenarioOptions&,
                                             const PoseGraph<2>*);
template Result<Scenario<3>> MakeScenario<3>(const PoseGraph<3>&,
                                             const ScenarioOptions&,
                                             const PoseGraph<3>*);

}  // namespace bdpgo::sim

#include <algorithm>

#include <fmt/format.h>

#include <bdpgo/solver/robot_problem.hpp>

namespace bdpgo::solver {
namespace {

Status CheckOwners(std::size_t num_vertices,
                   std::span<const RobotId> owner,
                   std::size_t num_robots) {
  if (num_robots == 0) return Status::InvalidArgument("a distributed solve needs at least 1 robot");
  if (owner.size() != num_vertices) {
    return Status::InvalidArgument(fmt::format(
        "the partition has {} labels for a graph of {} poses", owner.size(), num_vertices));
  }
  for (std::size_t v = 0; v < owner.size(); ++v) {
    if (owner[v] >= num_robots) {
      return Status::InvalidArgument(fmt::format(
          "pose {} belongs to robot {}, but there are only {} robots", v, owner[v], num_robots));
    }
  }
  return Status::Ok();
}

void SortUnique(std::vector<std::uint32_t>* values) {
  std::sort(values->begin(), values->end());
  values->erase(std::unique(values->begin(), values->end()), values->end());
}

}  // namespace

template <int D>
Result<std::vector<RobotProblem>> SplitIntoRobots(const PoseGraph<D>& graph,
                                                  std::span<const RobotId> owner,
                                                  std::size_t num_robots) {
  BDPGO_RETURN_IF_ERROR(CheckOwners(graph.num_vertices(), owner, num_robots));
  std::vector<RobotProblem> problems(num_robots);
  for (std::size_t r = 0; r < num_robots; ++r) problems[r].robot = static_cast<RobotId>(r);
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v) problems[owner[v]].own.push_back(v);
  for (EdgeIndex e = 0; e < graph.num_edges(); ++e) {
    const Edge<D>& edge = graph.edge(e);
    const RobotId a = owner[edge.from];
    const RobotId b = owner[edge.to];
    if (a == b) {
      problems[a].internal.push_back(e);
      if (edge.kind == EdgeKind::kAdditional) ++problems[a].additional_edges;
      continue;
    }
    problems[a].separators.push_back(e);
    problems[a].borrowed.push_back(edge.to);
    problems[a].neighbours.push_back(b);
    problems[b].separators.push_back(e);
    problems[b].borrowed.push_back(edge.from);
    problems[b].neighbours.push_back(a);
  }
  for (RobotProblem& p : problems) {
    SortUnique(&p.borrowed);
    SortUnique(&p.neighbours);
  }
  return problems;
}

namespace {

// The position of own pose v in problem.own (ascending).
std::size_t PositionInOwn(const RobotProblem& problem, VertexIndex v) {
  return static_cast<std::size_t>(std::lower_bound(problem.own.begin(), problem.own.end(), v) -
                                  problem.own.begin());
}

// The connected components of a problem's own poses over its internal edges.
struct OwnComponents {
  std::vector<int> of;                        // by position in problem.own
  std::vector<std::vector<VertexIndex>> own;  // each component's poses, ascending
};

template <int D>
OwnComponents ComponentsOfOwn(const PoseGraph<D>& graph, const RobotProblem& problem) {
  std::vector<std::vector<std::size_t>> adjacent(problem.own.size());
  for (EdgeIndex e : problem.internal) {
    const std::size_t a = PositionInOwn(problem, graph.edge(e).from);
    const std::size_t b = PositionInOwn(problem, graph.edge(e).to);
    adjacent[a].push_back(b);
    adjacent[b].push_back(a);
  }
  OwnComponents components{std::vector<int>(problem.own.size(), -1), {}};
  for (std::size_t start = 0; start < problem.own.size(); ++start) {
    if (components.of[start] >= 0) continue;
    const int c = static_cast<int>(components.own.size());
    std::vector<VertexIndex>& own = components.own.emplace_back();
    std::vector<std::size_t> frontier = {start};
    components.of[start] = c;
    while (!frontier.empty()) {
      const std::size_t k = frontier.back();
      frontier.pop_back();
      own.push_back(problem.own[k]);
      for (std::size_t next : adjacent[k]) {
        if (components.of[next] < 0) {
          components.of[next] = c;
          frontier.push_back(next);
        }
      }
    }
    std::sort(own.begin(), own.end());
  }
  return components;
}

}  // namespace

template <int D>
std::vector<RobotProblem> SplitIntoComponents(const PoseGraph<D>& graph,
                                              const RobotProblem& problem,
                                              std::span<const RobotId> owner) {
  OwnComponents components = ComponentsOfOwn(graph, problem);
  std::vector<RobotProblem> parts(components.own.size());
  for (std::size_t c = 0; c < parts.size(); ++c) {
    parts[c].robot = problem.robot;
    parts[c].own = std::move(components.own[c]);
  }
  const auto part_of = [&](VertexIndex own_vertex) -> RobotProblem& {
    return parts[static_cast<std::size_t>(components.of[PositionInOwn(problem, own_vertex)])];
  };
  for (EdgeIndex e : problem.internal) {
    RobotProblem& part = part_of(graph.edge(e).from);
    part.internal.push_back(e);
    if (graph.edge(e).kind == EdgeKind::kAdditional) ++part.additional_edges;
  }
  for (EdgeIndex e : problem.separators) {
    const Edge<D>& edge = graph.edge(e);
    const bool own_from = std::binary_search(problem.own.begin(), problem.own.end(), edge.from);
    RobotProblem& part = part_of(own_from ? edge.from : edge.to);
    part.separators.push_back(e);
    part.borrowed.push_back(own_from ? edge.to : edge.from);
    part.neighbours.push_back(owner[own_from ? edge.to : edge.from]);
  }
  for (RobotProblem& part : parts) {
    std::sort(part.internal.begin(), part.internal.end());
    SortUnique(&part.borrowed);
    SortUnique(&part.neighbours);
  }
  return parts;
}

template Result<std::vector<RobotProblem>> SplitIntoRobots<2>(const PoseGraph<2>&,
                                                              std::span<const RobotId>,
                                                              std::size_t);
template Result<std::vector<RobotProblem>> SplitIntoRobots<3>(const PoseGraph<3>&,
                                                              std::span<const RobotId>,
                                                              std::size_t);
template std::vector<RobotProblem> SplitIntoComponents<2>(const PoseGraph<2>&,
                                                          const RobotProblem&,
                                                          std::span<const RobotId>);
template std::vector<RobotProblem> SplitIntoComponents<3>(const PoseGraph<3>&,
                                                          const RobotProblem&,
                                                          std::span<const RobotId>);

}  // namespace bdpgo::solver

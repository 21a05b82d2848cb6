#include <algorithm>

#include <fmt/format.h>

#include <bdpgo/solver/robot_problem.hpp>

#include "solver/disjoint_sets.hpp"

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
  // Disjoint sets rather than an adjacency list per pose: every solve splits every robot's part,
  // and the lists' allocations were most of that split's time.
  detail::DisjointSets sets(problem.own.size());
  for (EdgeIndex e : problem.internal)
    sets.Join(PositionInOwn(problem, graph.edge(e).from), PositionInOwn(problem, graph.edge(e).to));
  // Components numbered by their first position; problem.own is ascending, so each one's poses
  // are too.
  OwnComponents components{std::vector<int>(problem.own.size(), -1), {}};
  std::vector<int> of_root(problem.own.size(), -1);
  for (std::size_t k = 0; k < problem.own.size(); ++k) {
    int& c = of_root[sets.Find(k)];
    if (c < 0) {
      c = static_cast<int>(components.own.size());
      components.own.emplace_back();
    }
    components.of[k] = c;
    components.own[static_cast<std::size_t>(c)].push_back(problem.own[k]);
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

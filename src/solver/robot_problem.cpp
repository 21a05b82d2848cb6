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

template Result<std::vector<RobotProblem>> SplitIntoRobots<2>(const PoseGraph<2>&,
                                                              std::span<const RobotId>,
                                                              std::size_t);
template Result<std::vector<RobotProblem>> SplitIntoRobots<3>(const PoseGraph<3>&,
                                                              std::span<const RobotId>,
                                                              std::size_t);

}  // namespace bdpgo::solver

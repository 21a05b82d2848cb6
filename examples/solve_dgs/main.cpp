// Solves a g2o file with distributed Gauss–Seidel (DGS) over N robots, each owning a contiguous
// run of the vertices (as robots own stretches of their trajectories), and prints the costs.
//   example_solve_dgs FILE.g2o [ROBOTS]
#include <cstdlib>
#include <iostream>
#include <variant>

#include <bdpgo/io/g2o.hpp>
#include <bdpgo/solver/dgs.hpp>

template <int D>
int Solve(const bdpgo::PoseGraph<D>& graph, std::size_t robots) {
  std::vector<bdpgo::RobotId> owner(graph.num_vertices());
  for (std::size_t v = 0; v < owner.size(); ++v) {
    owner[v] = static_cast<bdpgo::RobotId>(v * robots / owner.size());
  }
  bdpgo::solver::DgsOptions options;
  options.weighting = bdpgo::ChordalWeighting::kSeSync;  // information weights
  options.rotation_threshold = options.pose_threshold = 0.01;
  bdpgo::Result<bdpgo::solver::DgsResult<D>> result =
      bdpgo::solver::SolveDgs(graph, owner, robots, options);
  if (!result.ok()) {
    std::cerr << result.status().ToString() << '\n';
    return 1;
  }
  const bdpgo::solver::Summary& s = result->summary;
  // DGS minimizes the chordal cost (docs/costs.md); bdpgo solve --solver central refines χ².
  std::cout << robots << " robots, " << s.iterations << " DGS sweeps: chordal cost "
            << s.input.chordal << " -> " << s.final.chordal << ", critical path " << 1e3 * s.time_s
            << " ms\n";
  return 0;
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: example_solve_dgs FILE.g2o [ROBOTS]\n";
    return 2;
  }
  const std::size_t robots = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 4;
  bdpgo::Result<bdpgo::AnyPoseGraph> graph = bdpgo::io::ReadG2oFile(argv[1]);
  if (!graph.ok()) {
    std::cerr << graph.status().ToString() << '\n';
    return 2;
  }
  return std::visit([&](const auto& g) { return Solve(g, robots); }, *graph);
}

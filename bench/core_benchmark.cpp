// Cost evaluation over a whole graph: what every solver iteration and every report pays.
#include <benchmark/benchmark.h>

#include <bdpgo/core/costs.hpp>
#include <bdpgo/io/generators.hpp>

namespace bdpgo {
namespace {

PoseGraph<3> Torus(int rings) {
  io::TorusOptions options;
  options.rings = rings;
  return std::move(io::GenerateTorus(options).value().noisy);
}

void BM_Chi2Cost(benchmark::State& state) {
  const PoseGraph<3> graph = Torus(static_cast<int>(state.range(0)));
  const std::vector<Pose<3>> poses = graph.Poses();
  for (auto _ : state) benchmark::DoNotOptimize(Chi2Cost<3>(graph, poses));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(graph.num_edges()));
}
BENCHMARK(BM_Chi2Cost)->Arg(10)->Arg(50);

void BM_ChordalCost(benchmark::State& state) {
  const PoseGraph<3> graph = Torus(static_cast<int>(state.range(0)));
  const std::vector<Pose<3>> poses = graph.Poses();
  for (auto _ : state)
    benchmark::DoNotOptimize(ChordalCost<3>(graph, poses, ChordalWeighting::kSeSync));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(graph.num_edges()));
}
BENCHMARK(BM_ChordalCost)->Arg(10)->Arg(50);

}  // namespace
}  // namespace bdpgo

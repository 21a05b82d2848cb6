// The chordal initialization, which every central solve and (later) every DGS run starts with.
#include <benchmark/benchmark.h>

#include <bdpgo/io/generators.hpp>
#include <bdpgo/solver/chordal_initialization.hpp>

namespace bdpgo {
namespace {

void BM_ChordalInitializationGrid(benchmark::State& state) {
  io::Grid3dOptions options;
  options.side = static_cast<int>(state.range(0));
  const PoseGraph<3> graph = io::GenerateGrid3d(options).value().noisy;
  for (auto _ : state) benchmark::DoNotOptimize(solver::ChordalInitialization(graph).ok());
  state.counters["poses"] = static_cast<double>(graph.num_vertices());
}
BENCHMARK(BM_ChordalInitializationGrid)->Arg(8)->Arg(12)->Unit(benchmark::kMillisecond);

void BM_ChordalInitializationTorus(benchmark::State& state) {
  const PoseGraph<3> graph = io::GenerateTorus({}).value().noisy;
  for (auto _ : state) benchmark::DoNotOptimize(solver::ChordalInitialization(graph).ok());
}
BENCHMARK(BM_ChordalInitializationTorus)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bdpgo

// The two stages of the partitioner on their own: FENNEL's choice for one keyframe, and one
// repartition of a whole graph by each backend.
#include <benchmark/benchmark.h>

#include <bdpgo/io/generators.hpp>
#include <bdpgo/partition/fennel.hpp>
#include <bdpgo/partition/repartitioner.hpp>

namespace bdpgo {
namespace {

Adjacency TorusAdjacency() { return BuildAdjacency(io::GenerateTorus({}).value().noisy); }

void BM_FennelChoose(benchmark::State& state) {
  partition::Fennel fennel(10, partition::FennelOptions{});
  fennel.SetExpectedSize(5000, 9000);
  const std::vector<std::size_t> sizes = {480, 510, 495, 500, 505, 490, 499, 501, 470, 450};
  const std::vector<partition::PartId> neighbours = {3, 3, 7};
  for (auto _ : state) benchmark::DoNotOptimize(fennel.Choose(neighbours, sizes));
}
BENCHMARK(BM_FennelChoose);

void BM_Repartition(benchmark::State& state) {
  const Adjacency graph = TorusAdjacency();
  const std::size_t n = graph.offsets.size() - 1;
  // A stale input: blocks of the trajectory, the last tenth piled into part 0.
  std::vector<partition::PartId> old(n);
  for (std::size_t v = 0; v < n; ++v)
    old[v] = v >= n - n / 10 ? 0 : static_cast<partition::PartId>(10 * v / n);
  partition::RepartitionOptions options;
  options.backend = static_cast<partition::RepartitionBackend>(state.range(0));
  auto repartitioner = partition::CreateRepartitioner(options);
  for (auto _ : state)
    benchmark::DoNotOptimize(repartitioner->Repartition(graph, old, 10).cut_pairs);
  state.SetLabel(partition::ToString(options.backend));
}
BENCHMARK(BM_Repartition)
    ->Arg(static_cast<int>(partition::RepartitionBackend::kScotch))
    ->Arg(static_cast<int>(partition::RepartitionBackend::kMetis))
    ->Arg(static_cast<int>(partition::RepartitionBackend::kUraPick))
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bdpgo

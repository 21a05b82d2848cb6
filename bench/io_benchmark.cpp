// Parsing and writing g2o text.
#include <sstream>

#include <benchmark/benchmark.h>

#include <bdpgo/io/g2o.hpp>
#include <bdpgo/io/generators.hpp>

namespace bdpgo {
namespace {

std::string TorusText() {
  io::TorusOptions options;
  std::ostringstream out;
  io::WriteG2o(io::GenerateTorus(options).value().noisy, out);
  return out.str();
}

void BM_ParseG2o(benchmark::State& state) {
  const std::string text = TorusText();
  for (auto _ : state) benchmark::DoNotOptimize(io::ParseG2o(text, "torus").ok());
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_ParseG2o)->Unit(benchmark::kMillisecond);

void BM_WriteG2o(benchmark::State& state) {
  const PoseGraph<3> graph = io::GenerateTorus({}).value().noisy;
  for (auto _ : state) {
    std::ostringstream out;
    io::WriteG2o(graph, out);
    benchmark::DoNotOptimize(out.str().size());
  }
}
BENCHMARK(BM_WriteG2o)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bdpgo

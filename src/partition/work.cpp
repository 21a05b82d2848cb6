#include <bdpgo/partition/work.hpp>

namespace bdpgo::partition {

std::vector<std::uint32_t> WorkWeights(const Adjacency& graph) {
  const std::size_t n = graph.offsets.empty() ? 0 : graph.offsets.size() - 1;
  std::vector<std::uint32_t> work(n);
  for (std::size_t v = 0; v < n; ++v) work[v] = VertexWork(graph.offsets[v + 1] - graph.offsets[v]);
  return work;
}

}  // namespace bdpgo::partition

#include <amd.h>
#include <numeric>

#include <bdpgo/core/elimination.hpp>

namespace bdpgo {
EliminationOrder ApproximateMinimumDegreeOrder(const Adjacency& adjacency) {
  // SuiteSparse's AMD straight on the graph's compressed pattern (symmetric already), instead of
  // a matrix built from triplets for Eigen's port of it: the order is the robots' set-up work.
  const std::size_t n = adjacency.num_vertices();
  EliminationOrder order(n);
  std::iota(order.begin(), order.end(), VertexIndex{0});
  if (n < 2) return order;
  const std::vector<int> offsets(adjacency.offsets.begin(), adjacency.offsets.end());
  const std::vector<int> targets(adjacency.targets.begin(), adjacency.targets.end());
  std::vector<int> permutation(n);
  double control[AMD_CONTROL];
  amd_defaults(control);
  double info[AMD_INFO];
  const int status = amd_order(
      static_cast<int>(n), offsets.data(), targets.data(), permutation.data(), control, info);
  if (status == AMD_OK || status == AMD_OK_BUT_JUMBLED) {
    for (std::size_t k = 0; k < n; ++k) order[k] = static_cast<VertexIndex>(permutation[k]);
  }
  return order;
}

std::vector<double> FactorColumnCounts(const Adjacency& adjacency, const EliminationOrder& order) {
  const std::size_t n = adjacency.num_vertices();
  std::vector<int> position(n);
  for (std::size_t k = 0; k < n; ++k) position[order[k]] = static_cast<int>(k);
  LowerRowPattern lower;
  for (std::size_t i = 0; i < n; ++i) {
    const VertexIndex v = order[i];
    for (std::uint32_t e = adjacency.offsets[v]; e < adjacency.offsets[v + 1]; ++e) {
      const int k = position[adjacency.targets[e]];
      if (k < static_cast<int>(i)) lower.columns.push_back(k);
    }
    lower.EndRow();
  }
  std::vector<double> count(n, 1.0);  // the diagonal, by position in the order
  ForEachFactorEntry(lower, [&](int column, int) { count[column] += 1.0; });
  std::vector<double> by_vertex(n);
  for (std::size_t k = 0; k < n; ++k) by_vertex[order[k]] = count[k];
  return by_vertex;
}

double FactorizationFlops(const Adjacency& adjacency, const EliminationOrder& order) {
  double flops = 0.0;
  for (double c : FactorColumnCounts(adjacency, order)) flops += c * c;
  return flops;
}

}  // namespace bdpgo

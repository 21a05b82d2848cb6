#include "solver/fill_reducing_ordering.hpp"

#include <metis.h>
#include <numeric>
#include <utility>

namespace bdpgo::solver::detail {

EliminationOrder NestedDissectionOrder(const Adjacency& adjacency) {
  const auto n = static_cast<idx_t>(adjacency.num_vertices());
  EliminationOrder order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), VertexIndex{0});
  if (n < 2) return order;
  std::vector<idx_t> xadj(adjacency.offsets.begin(), adjacency.offsets.end());
  std::vector<idx_t> adjncy(adjacency.targets.begin(), adjacency.targets.end());
  std::vector<idx_t> permutation(static_cast<std::size_t>(n));
  std::vector<idx_t> inverse(static_cast<std::size_t>(n));
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1;  // deterministic
  idx_t vertices = n;
  // METIS fails only when it cannot allocate; the identity is then a valid, if slower, order.
  if (METIS_NodeND(&vertices,
                   xadj.data(),
                   adjncy.data(),
                   nullptr,
                   options,
                   permutation.data(),
                   inverse.data()) == METIS_OK) {
    // permutation[k] is the vertex placed at position k.
    for (std::size_t k = 0; k < order.size(); ++k)
      order[k] = static_cast<VertexIndex>(permutation[k]);
  }
  return order;
}

bool NestedDissectionMayWin(std::size_t vertices, double amd_flops) {
  constexpr std::size_t kMinVertices = 300;
  constexpr double kMinFlopsPerVertex = 500.0;
  return vertices >= kMinVertices &&
         amd_flops >= kMinFlopsPerVertex * static_cast<double>(vertices);
}

ScoredOrder ScoreEliminationOrders(const Adjacency& adjacency) {
  ScoredOrder amd{ApproximateMinimumDegreeOrder(adjacency), 0.0, false, false};
  amd.flops = FactorizationFlops(adjacency, amd.order);
  if (!NestedDissectionMayWin(amd.order.size(), amd.flops)) return amd;
  amd.nested_dissection_scored = true;
  ScoredOrder nested{NestedDissectionOrder(adjacency), 0.0, true, true};
  nested.flops = FactorizationFlops(adjacency, nested.order);
  return nested.flops < 0.8 * amd.flops ? nested : amd;
}

std::optional<EliminationOrder> ChooseEliminationOrder(const Adjacency& adjacency) {
  ScoredOrder scored = ScoreEliminationOrders(adjacency);
  if (!scored.nested_dissection) return std::nullopt;
  return std::move(scored.order);
}

}  // namespace bdpgo::solver::detail

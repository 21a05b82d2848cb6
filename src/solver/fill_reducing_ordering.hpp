// Private to solver: the elimination order for sparse Cholesky on a pose graph.
//
// Ceres 2.1 orders SPARSE_NORMAL_CHOLESKY with approximate minimum degree (AMD). That is right
// for long trajectories, but poor for graphs with volume: on the paper's 3D Grid, METIS' nested
// dissection makes the factorization 1.7x faster, while on Cubicle it is 1.3x slower. So both
// orders are scored on the vertex graph (the block structure of the normal equations) by the
// flops of its symbolic Cholesky factor, and nested dissection is used only where it wins.
#pragma once

#include <optional>
#include <vector>

#include <bdpgo/core/pose_graph.hpp>

namespace bdpgo::solver::detail {

// A permutation of the vertices: order[k] is the vertex eliminated k-th.
using EliminationOrder = std::vector<VertexIndex>;

EliminationOrder NestedDissectionOrder(const Adjacency& adjacency);
EliminationOrder ApproximateMinimumDegreeOrder(const Adjacency& adjacency);

// Σ_j c_j², with c_j the non-zeros of column j of the Cholesky factor of the vertex graph's
// pattern eliminated in `order`: proportional to the flops of the block factorization.
double FactorizationFlops(const Adjacency& adjacency, const EliminationOrder& order);

struct ScoredOrder {
  EliminationOrder order;
  double flops = 0.0;  // FactorizationFlops of the order
  bool nested_dissection = false;
};

// Nested dissection when its factorization needs under 80% of AMD's flops (tried only if
// `try_nested_dissection`), else AMD; each order's flops are counted once.
ScoredOrder ScoreEliminationOrders(const Adjacency& adjacency, bool try_nested_dissection);

// Nested dissection when ScoreEliminationOrders picks it; nullopt otherwise (leave the choice to
// Ceres).
std::optional<EliminationOrder> ChooseEliminationOrder(const Adjacency& adjacency);

}  // namespace bdpgo::solver::detail

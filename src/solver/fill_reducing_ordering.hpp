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

#include <bdpgo/core/elimination.hpp>

namespace bdpgo::solver::detail {

EliminationOrder NestedDissectionOrder(const Adjacency& adjacency);

struct ScoredOrder {
  EliminationOrder order;
  double flops = 0.0;  // FactorizationFlops of the order
  bool nested_dissection = false;
  bool nested_dissection_scored = false;  // whether nested dissection was computed and scored
};

// AMD, or nested dissection when its factorization needs under 80% of AMD's flops. Nested
// dissection is computed only where it can win (NestedDissectionMayWin); each order's flops are
// counted once.
ScoredOrder ScoreEliminationOrders(const Adjacency& adjacency);

// Whether nested dissection is worth computing beside an AMD order of `vertices` vertices with
// `amd_flops` flops: the graph has at least 300 vertices and AMD's factor at least 500 flops per
// vertex. Over the protocol runs of the six datasets nested dissection won 3 times below that
// (Cubicle, 343–500 flops per vertex, by little) and never on the factor-balanced partitions
// (Grid: 123 parts of 300–500 scored, no win; its wins from 633); computing it cost up to 10 %
// of a DGS solve for nothing, and only the robots over the gate paid it (solvers.md).
bool NestedDissectionMayWin(std::size_t vertices, double amd_flops);

// Nested dissection when ScoreEliminationOrders picks it; nullopt otherwise (leave the choice to
// Ceres).
std::optional<EliminationOrder> ChooseEliminationOrder(const Adjacency& adjacency);

}  // namespace bdpgo::solver::detail

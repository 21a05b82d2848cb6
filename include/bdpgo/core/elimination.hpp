// The symbolic side of sparse Cholesky on a pose graph's vertex graph (the block structure of its
// normal equations): a fill-reducing elimination order, the pattern of the factor it gives, and
// that factor's flops. The solvers order and lay out their factorizations with it; the
// partitioner predicts from it how much factorization work a part gives its robot.
#pragma once

#include <vector>

#include <bdpgo/core/pose_graph.hpp>

namespace bdpgo {

// A permutation of the vertices: order[k] is the vertex eliminated k-th.
using EliminationOrder = std::vector<VertexIndex>;

// SuiteSparse's approximate minimum degree order of the graph (the identity if AMD cannot
// allocate, a valid if slower order).
EliminationOrder ApproximateMinimumDegreeOrder(const Adjacency& adjacency);

// Per vertex, the non-zeros c of its column in the Cholesky factor of the vertex graph's pattern
// eliminated in `order` (the diagonal included).
std::vector<double> FactorColumnCounts(const Adjacency& adjacency, const EliminationOrder& order);

// Σ_j c_j² over FactorColumnCounts: proportional to the flops of a block factorization.
double FactorizationFlops(const Adjacency& adjacency, const EliminationOrder& order);

// The strict lower triangle of a symmetric matrix's pattern, by rows, in the elimination order:
// row i has entries in the columns columns[offsets[i] .. offsets[i + 1]), each below i, in any
// order. Flat, so that building one allocates twice and not once per row.
struct LowerRowPattern {
  std::vector<int> offsets{0};  // one more than the rows
  std::vector<int> columns;
  [[nodiscard]] int rows() const { return static_cast<int>(offsets.size()) - 1; }
  // Ends row rows() - 1, whose columns were appended since the last call.
  void EndRow() { offsets.push_back(static_cast<int>(columns.size())); }
};

// The pattern of a Cholesky factor from that of its matrix, by the elimination tree's row
// subtrees (the symbolic step of an up-looking factorization): row i of L holds every column on
// the tree paths from the entries of row i of A up to i. O(non-zeros of L), no numeric work.
// Calls visit(column, row) once for every entry of L below its diagonal, row by row in ascending
// order, so each column's rows come ascending.
template <typename Visit>
void ForEachFactorEntry(const LowerRowPattern& lower, Visit visit) {
  const int n = lower.rows();
  std::vector<int> parent(static_cast<std::size_t>(n), -1);
  std::vector<int> visited(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    visited[i] = i;
    for (int p = lower.offsets[i]; p < lower.offsets[i + 1]; ++p) {
      for (int c = lower.columns[p]; visited[c] != i; c = parent[c]) {
        if (parent[c] == -1) parent[c] = i;
        visit(c, i);
        visited[c] = i;
      }
    }
  }
}

}  // namespace bdpgo

// Private to solver: the pattern of a Cholesky factor from that of its matrix, by the elimination
// tree's row subtrees (the symbolic step of an up-looking factorization). Row i of L holds every
// column on the tree paths from the entries of row i of A up to i. O(non-zeros of L), no numeric
// work. Used to count a factor's flops (fill_reducing_ordering.hpp) and to lay out the block
// factorization (block_cholesky.hpp).
#pragma once

#include <vector>

namespace bdpgo::solver::detail {

// `lower_columns[i]` lists the columns k < i where row i of the (symmetric) matrix has an entry,
// in the elimination order. Calls visit(column, row) once for every entry of L below its
// diagonal, row by row in ascending order, so each column's rows come ascending.
template <typename Visit>
void ForEachFactorEntry(const std::vector<std::vector<int>>& lower_columns, Visit visit) {
  const int n = static_cast<int>(lower_columns.size());
  std::vector<int> parent(lower_columns.size(), -1);
  std::vector<int> visited(lower_columns.size(), -1);
  for (int i = 0; i < n; ++i) {
    visited[i] = i;
    for (int k : lower_columns[i]) {
      for (int c = k; visited[c] != i; c = parent[c]) {
        if (parent[c] == -1) parent[c] = i;
        visit(c, i);
        visited[c] = i;
      }
    }
  }
}

}  // namespace bdpgo::solver::detail

// Private to solver: assembling block-sparse normal equations from dense blocks.
#pragma once

#include <vector>

#include <Eigen/SparseCore>

namespace bdpgo::solver::detail {

using SparseMatrix = Eigen::SparseMatrix<double>;
using Triplets = std::vector<Eigen::Triplet<double>>;

// Appends the non-zero entries of `block` at (row, col).
template <typename Block>
void AddBlock(Triplets* triplets, int row, int col, const Block& block) {
  for (int r = 0; r < block.rows(); ++r) {
    for (int c = 0; c < block.cols(); ++c) {
      if (block(r, c) != 0.0) triplets->emplace_back(row + r, col + c, block(r, c));
    }
  }
}

// Appends scale · block at the non-zero entries of `block`, even when scale is 0, so that matrices
// assembled with different scales share one sparsity pattern (and one symbolic factorization).
template <typename Block>
void AddScaledBlock(Triplets* triplets, int row, int col, const Block& block, double scale) {
  for (int r = 0; r < block.rows(); ++r) {
    for (int c = 0; c < block.cols(); ++c) {
      if (block(r, c) != 0.0) triplets->emplace_back(row + r, col + c, scale * block(r, c));
    }
  }
}

}  // namespace bdpgo::solver::detail

// Private to solver: a sparse Cholesky factorization LLᵀ over the dense B×B blocks of a pose
// graph's matrix (B = 2 or 3 for the rotations, 3 or 6 for the poses, 1 for the translation
// stage's scalar Laplacian, whose D coordinates are right-hand sides). Every update is a
// fixed-size block product, so the factorization runs at the speed of small dense kernels with
// one index operation per block instead of one per entry, which is what makes it faster than a
// scalar simplicial factorization on pose graphs (docs/solvers.md). The unknowns must be in a
// fill-reducing order already.
#pragma once

#include <memory>

#include <Eigen/Core>

#include "solver/block_sparse_matrix.hpp"

namespace bdpgo::solver::detail {

class BlockCholesky {
 public:
  // The block pattern of L for matrices of `a`'s pattern (its block size 1, 2, 3 or 6).
  static std::unique_ptr<BlockCholesky> Analyze(const BlockSparseMatrix& a);

  virtual ~BlockCholesky() = default;
  // Factors `a` (of the analyzed pattern); false if it is not positive definite.
  [[nodiscard]] virtual bool Factorize(const BlockSparseMatrix& a) = 0;
  // Solves A·X = rhs with the last factorization, for rhs of as many rows as A, into `x`
  // (resized to rhs's shape; a sweep's x keeps its storage from the last one).
  virtual void Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd* x) const = 0;
};

}  // namespace bdpgo::solver::detail

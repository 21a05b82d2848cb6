// Private to solver: the sparse Cholesky factorization of a robot's local matrix, whose unknowns
// are numbered in a fill-reducing order already: the factorization over the matrix's pose blocks
// (block_cholesky.hpp), or CHOLMOD's supernodal LLᵀ for the largest factors, where its dense
// BLAS-3 fronts pay off (docs/solvers.md has the measurements).
#pragma once

#include <memory>

#include <Eigen/CholmodSupport>

#include <bdpgo/core/status.hpp>

#include "solver/block_cholesky.hpp"
#include "solver/block_sparse_matrix.hpp"

namespace bdpgo::solver::detail {

enum class CholeskyMethod { kBlock, kSupernodal };

// The method for a factorization of about `flops` floating-point operations.
CholeskyMethod CholeskyMethodFor(double flops);

class LocalCholesky {
 public:
  explicit LocalCholesky(CholeskyMethod method);
  LocalCholesky(const LocalCholesky&) = delete;
  LocalCholesky& operator=(const LocalCholesky&) = delete;

  // The symbolic analysis of `h`'s pattern, kept for every matrix of that pattern.
  void Analyze(const BlockSparseMatrix& h);
  // Fails if `h` (the analyzed pattern) is not positive definite.
  [[nodiscard]] bool Factorize(const BlockSparseMatrix& h);
  // Solves with the last factorization into `x` (BlockCholesky::Solve).
  void Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd* x) const;

 private:
  using SparseMatrix = Eigen::SparseMatrix<double>;
  using Supernodal = Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower>;

  // CHOLMOD's factorization (which does not move) when that is the method; otherwise the block
  // one, once analyzed.
  std::unique_ptr<Supernodal> supernodal_;
  std::unique_ptr<BlockCholesky> block_;
};

}  // namespace bdpgo::solver::detail

// Private to solver: the sparse Cholesky factorization of a robot's local matrix, whose unknowns
// are numbered in a fill-reducing order already. Small or thin factors go to Eigen's simplicial
// LDLᵀ; factors with dense fronts (the parts of 3D graphs with volume) to CHOLMOD's supernodal
// LLᵀ, whose dense BLAS kernels are faster there and slower on small fronts (docs/solvers.md).
#pragma once

#include <memory>

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCholesky>

#include <bdpgo/core/status.hpp>

namespace bdpgo::solver::detail {

enum class CholeskyMethod { kSimplicial, kSupernodal };

// The method for a factorization of about `flops` floating-point operations.
CholeskyMethod CholeskyMethodFor(double flops);

class LocalCholesky {
 public:
  using SparseMatrix = Eigen::SparseMatrix<double>;

  explicit LocalCholesky(CholeskyMethod method);
  LocalCholesky(const LocalCholesky&) = delete;
  LocalCholesky& operator=(const LocalCholesky&) = delete;

  // The symbolic analysis of the lower triangle of `h`, kept for every matrix of its pattern.
  void Analyze(const SparseMatrix& h);
  // Fails if `h` (the analyzed pattern) is not positive definite.
  [[nodiscard]] bool Factorize(const SparseMatrix& h);
  [[nodiscard]] Eigen::MatrixXd Solve(const Eigen::MatrixXd& rhs) const;

 private:
  using Simplicial = Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>>;
  using Supernodal = Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower>;

  // Eigen's factorizations do not move; one of the two is set.
  std::unique_ptr<Simplicial> simplicial_;
  std::unique_ptr<Supernodal> supernodal_;
};

}  // namespace bdpgo::solver::detail

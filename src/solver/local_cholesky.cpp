#include "solver/local_cholesky.hpp"

namespace bdpgo::solver::detail {

CholeskyMethod CholeskyMethodFor(double flops) {
  // Measured on the full graphs of Grid and Cubicle (10 robots, Proposed): supernodal from 1e7
  // flops took Grid's DGS from 245 to 147 ms and Cubicle's from 78 to 75 ms; from 1e6, Cubicle's
  // small stage-1 factors made it 83 ms.
  constexpr double kSupernodalFromFlops = 1e7;
  return flops >= kSupernodalFromFlops ? CholeskyMethod::kSupernodal : CholeskyMethod::kSimplicial;
}

LocalCholesky::LocalCholesky(CholeskyMethod method) {
  if (method == CholeskyMethod::kSimplicial) {
    simplicial_ = std::make_unique<Simplicial>();
    return;
  }
  supernodal_ = std::make_unique<Supernodal>();
  // The unknowns are in a fill-reducing order already.
  supernodal_->cholmod().nmethods = 1;
  supernodal_->cholmod().method[0].ordering = CHOLMOD_NATURAL;
  supernodal_->cholmod().print = 0;  // failures are reported by Factorize, not on stderr
}

void LocalCholesky::Analyze(const SparseMatrix& h) {
  if (simplicial_) {
    simplicial_->analyzePattern(h);
  } else {
    supernodal_->analyzePattern(h);
  }
}

bool LocalCholesky::Factorize(const SparseMatrix& h) {
  if (simplicial_) {
    simplicial_->factorize(h);
    return simplicial_->info() == Eigen::Success;
  }
  supernodal_->factorize(h);
  return supernodal_->info() == Eigen::Success;
}

Eigen::MatrixXd LocalCholesky::Solve(const Eigen::MatrixXd& rhs) const {
  if (simplicial_) return simplicial_->solve(rhs);
  return supernodal_->solve(rhs);
}

}  // namespace bdpgo::solver::detail

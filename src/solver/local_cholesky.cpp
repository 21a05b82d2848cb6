#include "solver/local_cholesky.hpp"

namespace bdpgo::solver::detail {

CholeskyMethod CholeskyMethodFor(double flops) {
  // Measured on DGS's factorizations of the paper's Grid (block flops × block³ as estimated by
  // FactorizationFlops): the block factorization took 22–34 ms at 2–3·10⁸ where CHOLMOD took
  // 36–41, the two were even at 1.6–2·10⁹, and CHOLMOD's BLAS-3 fronts won from there (7.5·10⁹:
  // 630–770 against 650–860 ms; 4.2·10¹⁰, one robot: 4.5 against 5.9 s).
  constexpr double kSupernodalFromFlops = 2e9;
  return flops >= kSupernodalFromFlops ? CholeskyMethod::kSupernodal : CholeskyMethod::kBlock;
}

LocalCholesky::LocalCholesky(CholeskyMethod method) {
  if (method == CholeskyMethod::kSupernodal) {
    supernodal_ = std::make_unique<Supernodal>();
    // The unknowns are in a fill-reducing order already.
    supernodal_->cholmod().nmethods = 1;
    supernodal_->cholmod().method[0].ordering = CHOLMOD_NATURAL;
    supernodal_->cholmod().print = 0;  // failures are reported by Factorize, not on stderr
  }
}

void LocalCholesky::Analyze(const BlockSparseMatrix& h) {
  if (supernodal_) {
    supernodal_->analyzePattern(h.ToSparse());
  } else {
    block_ = BlockCholesky::Analyze(h);
  }
}

bool LocalCholesky::Factorize(const BlockSparseMatrix& h) {
  if (!supernodal_) {
    BDPGO_ASSERT(block_ != nullptr, "Analyze before Factorize");
    return block_->Factorize(h);
  }
  supernodal_->factorize(h.ToSparse());
  return supernodal_->info() == Eigen::Success;
}

void LocalCholesky::Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd* x) const {
  if (!supernodal_) {
    block_->Solve(rhs, x);
    return;
  }
  *x = supernodal_->solve(rhs);
}

}  // namespace bdpgo::solver::detail

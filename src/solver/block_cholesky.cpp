#include "solver/block_cholesky.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace bdpgo::solver::detail {
namespace {

// Replaces the symmetric positive definite block `a` (its lower triangle read) by L⁻ᵀ, where
// L is its Cholesky factor; false, with `a` undefined, where a pivot is not positive (or not a
// number). In fixed-size loops: Eigen's LLT and its triangular solve of the inverse go through
// general kernels, and on Intel's protocol they took a third of the factorizations of its parts.
template <int B>
bool InvertCholeskyFactorTransposed(Eigen::Matrix<double, B, B>* a) {
  Eigen::Matrix<double, B, B> l = Eigen::Matrix<double, B, B>::Zero();
  Eigen::Matrix<double, B, 1> inverse_diagonal;
  for (int j = 0; j < B; ++j) {
    double pivot = (*a)(j, j);
    for (int k = 0; k < j; ++k) pivot -= l(j, k) * l(j, k);
    if (!(pivot > 0.0)) return false;
    l(j, j) = std::sqrt(pivot);
    inverse_diagonal(j) = 1.0 / l(j, j);
    for (int i = j + 1; i < B; ++i) {
      double entry = (*a)(i, j);
      for (int k = 0; k < j; ++k) entry -= l(i, k) * l(j, k);
      l(i, j) = entry * inverse_diagonal(j);
    }
  }
  // L⁻¹ by forward substitution, column by column, written transposed.
  a->setZero();
  for (int j = 0; j < B; ++j) {
    (*a)(j, j) = inverse_diagonal(j);
    for (int i = j + 1; i < B; ++i) {
      double entry = 0.0;
      for (int k = j; k < i; ++k) entry -= l(i, k) * (*a)(j, k);
      (*a)(j, i) = entry * inverse_diagonal(i);
    }
  }
  return true;
}

template <int B>
class BlockCholeskyOf final : public BlockCholesky {
 public:
  using Block = Eigen::Matrix<double, B, B>;

  // On the pattern of L (BlockPattern::Factor) for matrices of `a`'s pattern.
  explicit BlockCholeskyOf(const BlockSparseMatrix& a);
  bool Factorize(const BlockSparseMatrix& a) override;
  void Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd* x) const override;

 private:
  // Solves for the R columns of `rhs` from `first` into the same columns of `x`.
  template <int R>
  void SolveColumns(const Eigen::MatrixXd& rhs, Eigen::Index first, Eigen::MatrixXd* x) const;

  std::shared_ptr<const BlockPattern> pattern_;  // the matrices'; it owns L's
  // L's (FactorPattern): block column j's blocks are those of rows_[offsets_[j] ..
  // offsets_[j + 1]), ascending, the diagonal first; slot_of_stored_ places the matrix's blocks.
  const std::vector<int>& offsets_;
  const std::vector<int>& rows_;
  const std::vector<int>& slot_of_stored_;
  // One block per entry of rows_: L_ij below the diagonal, and L_jj⁻ᵀ in place of L_jj (the
  // solves need only its inverse, which turns their triangular solves into products).
  std::vector<Block> factor_;
  // The solves' B×R blocks of y, one per unknown, contiguous; kept so a sweep allocates nothing.
  mutable std::vector<double> solve_scratch_;
};

template <int B>
BlockCholeskyOf<B>::BlockCholeskyOf(const BlockSparseMatrix& a)
    : pattern_(a.shared_pattern()),
      offsets_(pattern_->Factor().offsets),
      rows_(pattern_->Factor().rows),
      slot_of_stored_(pattern_->Factor().slot_of_stored),
      factor_(rows_.size()) {
  BDPGO_ASSERT(a.block() == B, "a matrix of the factorization's block size");
}

template <int B>
bool BlockCholeskyOf<B>::Factorize(const BlockSparseMatrix& a) {
  BDPGO_ASSERT(a.pattern().SameAs(*pattern_), "a matrix of the analyzed pattern");
  for (Block& block : factor_) block.setZero();
  const std::vector<int>& stored_offsets = a.pattern().column_offsets();
  const int n = static_cast<int>(offsets_.size()) - 1;
  for (int j = 0; j < n; ++j) {
    for (int p = stored_offsets[j]; p < stored_offsets[j + 1]; ++p)
      factor_[slot_of_stored_[p]] = a.template StoredBlock<B>(j, p);
  }
  // Right-looking: column j is finished, then its outer product updates the columns it reaches.
  for (int j = 0; j < n; ++j) {
    const int diagonal = offsets_[j];
    Block& inverse_transpose = factor_[diagonal];
    if (!InvertCholeskyFactorTransposed(&inverse_transpose)) return false;
    // L_ij = A_ij·L_jj⁻ᵀ, by a fixed-size product (a triangular solve per block goes through
    // Eigen's general solver, several times slower at these sizes).
    for (int p = diagonal + 1; p < offsets_[j + 1]; ++p)
      factor_[p] = factor_[p] * inverse_transpose;
    for (int p = diagonal + 1; p < offsets_[j + 1]; ++p) {
      // Column k = rows_[p] holds every row of column j below it (the fill): one merge walk.
      const int k = rows_[p];
      const Block transposed = factor_[p].transpose();
      int t = offsets_[k];
      for (int q = p; q < offsets_[j + 1]; ++q) {
        while (rows_[t] != rows_[q]) ++t;
        factor_[t].noalias() -= factor_[q] * transposed;
      }
    }
  }
  return true;
}

template <int B>
void BlockCholeskyOf<B>::Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd* x) const {
  BDPGO_ASSERT(rhs.rows() == static_cast<Eigen::Index>(B) * (std::ssize(offsets_) - 1),
               "one block of rows per unknown");
  x->resize(rhs.rows(), rhs.cols());
  // The rotation stage has D right-hand sides, the pose stage one: fixed sizes for those.
  if (rhs.cols() == 2) {
    SolveColumns<2>(rhs, 0, x);
  } else if (rhs.cols() == 3) {
    SolveColumns<3>(rhs, 0, x);
  } else {
    for (Eigen::Index c = 0; c < rhs.cols(); ++c) SolveColumns<1>(rhs, c, x);
  }
}

template <int B>
template <int R>
void BlockCholeskyOf<B>::SolveColumns(const Eigen::MatrixXd& rhs,
                                      Eigen::Index first,
                                      Eigen::MatrixXd* x) const {
  const int n = static_cast<int>(offsets_.size()) - 1;
  solve_scratch_.resize(static_cast<std::size_t>(B * R * n));
  const auto y = [&](int j) {
    return Eigen::Map<Eigen::Matrix<double, B, R>>(solve_scratch_.data() + B * R * j);
  };
  for (int j = 0; j < n; ++j) y(j) = rhs.template block<B, R>(B * j, first);
  for (int j = 0; j < n; ++j) {  // L·y = rhs
    const Eigen::Matrix<double, B, R> yj = factor_[offsets_[j]].transpose() * y(j);
    y(j) = yj;
    for (int p = offsets_[j] + 1; p < offsets_[j + 1]; ++p)
      y(rows_[p]).noalias() -= factor_[p] * yj;
  }
  for (int j = n - 1; j >= 0; --j) {  // Lᵀ·x = y
    Eigen::Matrix<double, B, R> yj = y(j);
    for (int p = offsets_[j] + 1; p < offsets_[j + 1]; ++p)
      yj.noalias() -= factor_[p].transpose() * y(rows_[p]);
    y(j) = factor_[offsets_[j]] * yj;
  }
  for (int j = 0; j < n; ++j) x->template block<B, R>(B * j, first) = y(j);
}

}  // namespace

std::unique_ptr<BlockCholesky> BlockCholesky::Analyze(const BlockSparseMatrix& a) {
  switch (a.block()) {
    case 1:
      return std::make_unique<BlockCholeskyOf<1>>(a);
    case 2:
      return std::make_unique<BlockCholeskyOf<2>>(a);
    case 3:
      return std::make_unique<BlockCholeskyOf<3>>(a);
    case 6:
      return std::make_unique<BlockCholeskyOf<6>>(a);
  }
  BDPGO_ASSERT(false, "blocks are 1 (the translation stage's scalar Laplacian), 2, 3 or 6 wide");
  return nullptr;
}

}  // namespace bdpgo::solver::detail

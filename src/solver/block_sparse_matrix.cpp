#include "solver/block_sparse_matrix.hpp"

#include <algorithm>

namespace bdpgo::solver::detail {

BlockSparseMatrix::BlockSparseMatrix(int block, std::shared_ptr<const BlockPattern> pattern)
    : block_(block), pattern_(std::move(pattern)) {
  BDPGO_ASSERT(block > 0 && pattern_ != nullptr, "a positive block size, on a pattern");
  const int n = pattern_->num_blocks();
  const int off_diagonal = static_cast<int>(pattern_->rows_of_column().size()) - n;
  values_.assign(
      static_cast<std::size_t>(n * (block * (block + 1) / 2) + block * block * off_diagonal), 0.0);
}

BlockSparseMatrix::BlockSparseMatrix(int block,
                                     int num_blocks,
                                     const std::vector<std::pair<int, int>>& off_diagonal)
    : BlockSparseMatrix(block, std::make_shared<const BlockPattern>(num_blocks, off_diagonal)) {}

BlockSparseMatrix::Matrix BlockSparseMatrix::ToSparse() const {
  const int n = pattern_->num_blocks();
  const int size = block_ * n;
  Matrix matrix(size, size);
  matrix.resizeNonZeros(static_cast<Eigen::Index>(values_.size()));
  // The values are in the compressed layout already: only the indices are written.
  int* outer = matrix.outerIndexPtr();
  int* inner = matrix.innerIndexPtr();
  const std::vector<int>& offsets = pattern_->column_offsets();
  const std::vector<int>& rows = pattern_->rows_of_column();
  int next = 0;
  for (int j = 0; j < n; ++j) {
    for (int k = 0; k < block_; ++k) {
      outer[j * block_ + k] = next;
      for (int r = k; r < block_; ++r) inner[next++] = j * block_ + r;
      for (int p = offsets[j] + 1; p < offsets[j + 1]; ++p) {
        for (int r = 0; r < block_; ++r) inner[next++] = rows[p] * block_ + r;
      }
    }
  }
  outer[size] = next;
  std::copy(values_.begin(), values_.end(), matrix.valuePtr());
  return matrix;
}

void BlockSparseMatrix::CopyValuesFrom(const BlockSparseMatrix& other) {
  BDPGO_ASSERT(other.pattern_->SameAs(*pattern_) && other.block_ == block_,
               "values copied between matrices of one pattern and block size");
  std::copy(other.values_.begin(), other.values_.end(), values_.begin());
}

}  // namespace bdpgo::solver::detail

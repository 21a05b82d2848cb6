// Private to solver: the lower triangle of a symmetric matrix made of dense square blocks, on a
// shared block pattern (block_pattern.hpp). The values are one array in the column-major layout
// of Eigen's compressed storage, addressed in closed form from the pattern, so a matrix of a
// robot's next stage costs one allocation and a matrix refilled for a factorization a copy.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <bdpgo/core/assert.hpp>

#include "solver/block_pattern.hpp"

namespace bdpgo::solver::detail {

class BlockSparseMatrix {
 public:
  using Matrix = Eigen::SparseMatrix<double>;

  // Zero, with blocks of block × block entries on `pattern`. The diagonal blocks store their
  // lower triangle only.
  BlockSparseMatrix(int block, std::shared_ptr<const BlockPattern> pattern);
  // The same on a pattern of its own (BlockPattern's constructor).
  BlockSparseMatrix(int block,
                    int num_blocks,
                    const std::vector<std::pair<int, int>>& off_diagonal);

  [[nodiscard]] int block() const { return block_; }
  [[nodiscard]] const BlockPattern& pattern() const { return *pattern_; }
  [[nodiscard]] const std::shared_ptr<const BlockPattern>& shared_pattern() const {
    return pattern_;
  }
  [[nodiscard]] int num_blocks() const { return pattern_->num_blocks(); }
  // The lower triangle as Eigen's compressed matrix, built on each call (for CHOLMOD).
  [[nodiscard]] Matrix ToSparse() const;

  // Adds m (block × block) at block (i, j) of the symmetric matrix; for i < j its transpose is
  // stored at (j, i). (i, j) must be in the pattern.
  template <typename Dense>
  void Add(int i, int j, const Dense& m);
  // Sets every value to that of `other`, a matrix on the same pattern at the same block size.
  void CopyValuesFrom(const BlockSparseMatrix& other);

  // The values of stored block p (an index into pattern().rows_of_column()) of block column j; a
  // diagonal block comes whole, its upper triangle mirrored from the lower. B must be block().
  template <int B>
  [[nodiscard]] Eigen::Matrix<double, B, B> StoredBlock(int j, int p) const;

 private:
  // The index in the value array of the entry (block row i, column k of block column j): the
  // block columns before j, then the columns k' < k of j, each with rows k'.. of the diagonal
  // block and whole off-diagonal blocks.
  [[nodiscard]] int ColumnStart(int j, int k) const {
    const int before = pattern_->column_offsets()[j];
    const int off_diagonal = pattern_->StoredBlocks(j) - 1;
    return j * (block_ * (block_ + 1) / 2) + block_ * block_ * (before - j) + k * block_ -
           k * (k - 1) / 2 + k * block_ * off_diagonal;
  }
  // Adds entry(r, k) at row r, column k of the stored block (i, j), i ≥ j.
  template <typename Entry>
  void AddStored(int i, int j, Entry entry);

  int block_;
  std::shared_ptr<const BlockPattern> pattern_;
  std::vector<double> values_;
};

template <typename Dense>
void BlockSparseMatrix::Add(int i, int j, const Dense& block_values) {
  BDPGO_ASSERT(block_values.rows() == block_ && block_values.cols() == block_,
               "a block of the matrix's block size");
  const auto& m = block_values.eval();  // a product is evaluated once, not per entry
  if (i >= j) {
    AddStored(i, j, [&](int r, int k) { return m(r, k); });
  } else {
    AddStored(j, i, [&](int r, int k) { return m(k, r); });
  }
}

template <int B>
Eigen::Matrix<double, B, B> BlockSparseMatrix::StoredBlock(int j, int p) const {
  BDPGO_ASSERT(
      B == block_ && p >= pattern_->column_offsets()[j] && p < pattern_->column_offsets()[j + 1],
      "a stored block of the column, at the matrix's block size");
  Eigen::Matrix<double, B, B> m;
  const int position = p - pattern_->column_offsets()[j];
  for (int k = 0; k < B; ++k) {
    const double* column = values_.data() + ColumnStart(j, k);
    if (position == 0) {
      for (int r = k; r < B; ++r) m(r, k) = m(k, r) = column[r - k];
    } else {
      for (int r = 0; r < B; ++r) m(r, k) = column[(B - k) + B * (position - 1) + r];
    }
  }
  return m;
}

template <typename Entry>
void BlockSparseMatrix::AddStored(int i, int j, Entry entry) {
  if (i == j) {
    for (int k = 0; k < block_; ++k) {
      double* column = values_.data() + ColumnStart(j, k);
      for (int r = k; r < block_; ++r) column[r - k] += entry(r, k);
    }
    return;
  }
  const int position = pattern_->PositionInColumn(i, j);
  for (int k = 0; k < block_; ++k) {
    // Column k of block column j: the rows k.. of the diagonal block, then whole blocks.
    double* column = values_.data() + ColumnStart(j, k) + (block_ - k) + block_ * (position - 1);
    for (int r = 0; r < block_; ++r) column[r] += entry(r, k);
  }
}

}  // namespace bdpgo::solver::detail

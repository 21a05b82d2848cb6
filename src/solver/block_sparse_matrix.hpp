// Private to solver: the lower triangle of a symmetric matrix made of dense square blocks, on a
// block pattern fixed at construction. Values are added straight into the compressed storage,
// so a matrix refilled every stage or every factorization costs a copy, not a sort of triplets.
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <bdpgo/core/assert.hpp>

namespace bdpgo::solver::detail {

class BlockSparseMatrix {
 public:
  using Matrix = Eigen::SparseMatrix<double>;

  // num_blocks × num_blocks blocks of block × block entries. `off_diagonal` lists the blocks
  // (i, j), i ≠ j, that may hold values (either triangle, repeats allowed); every diagonal block
  // is always there. The diagonal blocks store their lower triangle only.
  BlockSparseMatrix(int block,
                    int num_blocks,
                    const std::vector<std::pair<int, int>>& off_diagonal);

  [[nodiscard]] int block() const { return block_; }
  [[nodiscard]] const Matrix& matrix() const { return matrix_; }

  // Adds m (block × block) at block (i, j) of the symmetric matrix; for i < j its transpose is
  // stored at (j, i). (i, j) must be in the pattern.
  template <typename Dense>
  void Add(int i, int j, const Dense& m);
  // Sets every value to that of `other`, a matrix with the same pattern.
  void CopyValuesFrom(const BlockSparseMatrix& other);

  // The block pattern of the lower triangle: block column j stores the block rows
  // rows_of_column()[column_offsets()[j] .. column_offsets()[j + 1]), ascending, the diagonal
  // first.
  [[nodiscard]] int num_blocks() const { return static_cast<int>(column_offsets_.size()) - 1; }
  [[nodiscard]] const std::vector<int>& column_offsets() const { return column_offsets_; }
  [[nodiscard]] const std::vector<int>& rows_of_column() const { return rows_of_column_; }
  // The values of stored block p (an index into rows_of_column()) of block column j; a diagonal
  // block comes whole, its upper triangle mirrored from the lower. B must be block().
  template <int B>
  [[nodiscard]] Eigen::Matrix<double, B, B> StoredBlock(int j, int p) const;

 private:
  // The index in the value array of the entry (block row i, column k of block column j).
  [[nodiscard]] int ColumnStart(int j, int k) const {
    return matrix_.outerIndexPtr()[j * block_ + k];
  }
  // Adds entry(r, k) at row r, column k of the stored block (i, j), i ≥ j.
  template <typename Entry>
  void AddStored(int i, int j, Entry entry);
  // The position of block row i among the stored blocks of block column j (0 is the diagonal).
  [[nodiscard]] int PositionInColumn(int i, int j) const;

  int block_;
  std::vector<int> column_offsets_;  // CSC over blocks: rows_of_column_[offsets[j] .. offsets[j+1])
  std::vector<int> rows_of_column_;  // sorted, the diagonal first
  Matrix matrix_;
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
  BDPGO_ASSERT(B == block_ && p >= column_offsets_[j] && p < column_offsets_[j + 1],
               "a stored block of the column, at the matrix's block size");
  const double* values = matrix_.valuePtr();
  Eigen::Matrix<double, B, B> m;
  const int position = p - column_offsets_[j];
  for (int k = 0; k < B; ++k) {
    const double* column = values + ColumnStart(j, k);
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
  double* values = matrix_.valuePtr();
  if (i == j) {
    for (int k = 0; k < block_; ++k) {
      double* column = values + ColumnStart(j, k);
      for (int r = k; r < block_; ++r) column[r - k] += entry(r, k);
    }
    return;
  }
  const int position = PositionInColumn(i, j);
  for (int k = 0; k < block_; ++k) {
    // Column k of block column j: the rows k.. of the diagonal block, then whole blocks.
    double* column = values + ColumnStart(j, k) + (block_ - k) + block_ * (position - 1);
    for (int r = 0; r < block_; ++r) column[r] += entry(r, k);
  }
}

}  // namespace bdpgo::solver::detail

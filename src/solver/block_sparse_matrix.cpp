#include "solver/block_sparse_matrix.hpp"

#include <algorithm>

namespace bdpgo::solver::detail {

BlockSparseMatrix::BlockSparseMatrix(int block,
                                     int num_blocks,
                                     const std::vector<std::pair<int, int>>& off_diagonal)
    : block_(block) {
  BDPGO_ASSERT(block > 0 && num_blocks >= 0, "a positive block size");
  std::vector<std::vector<int>> rows(static_cast<std::size_t>(num_blocks));
  for (int j = 0; j < num_blocks; ++j) rows[static_cast<std::size_t>(j)].push_back(j);
  for (auto [i, j] : off_diagonal) {
    BDPGO_ASSERT(i != j && std::max(i, j) < num_blocks && std::min(i, j) >= 0,
                 "an off-diagonal block inside the matrix");
    rows[static_cast<std::size_t>(std::min(i, j))].push_back(std::max(i, j));
  }
  column_offsets_.push_back(0);
  for (auto& list : rows) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    rows_of_column_.insert(rows_of_column_.end(), list.begin(), list.end());
    column_offsets_.push_back(static_cast<int>(rows_of_column_.size()));
  }
  const int size = block * num_blocks;
  matrix_.resize(size, size);
  if (size == 0) return;  // a robot with anchors only; Eigen cannot reserve an empty matrix
  Eigen::VectorXi entries(size);
  for (int j = 0; j < num_blocks; ++j) {
    const int stored_blocks = column_offsets_[j + 1] - column_offsets_[j];
    for (int k = 0; k < block; ++k)
      entries[j * block + k] = (block - k) + block * (stored_blocks - 1);
  }
  matrix_.reserve(entries);
  // In column order and ascending rows, as the value layout of Add assumes.
  for (int j = 0; j < num_blocks; ++j) {
    for (int k = 0; k < block; ++k) {
      const int column = j * block + k;
      for (int r = k; r < block; ++r) matrix_.insert(j * block + r, column) = 0.0;
      for (int p = column_offsets_[j] + 1; p < column_offsets_[j + 1]; ++p) {
        for (int r = 0; r < block; ++r)
          matrix_.insert(rows_of_column_[p] * block + r, column) = 0.0;
      }
    }
  }
  matrix_.makeCompressed();
}

int BlockSparseMatrix::PositionInColumn(int i, int j) const {
  const auto first = rows_of_column_.begin() + column_offsets_[j];
  const auto last = rows_of_column_.begin() + column_offsets_[j + 1];
  const auto it = std::lower_bound(first, last, i);
  BDPGO_ASSERT(it != last && *it == i, "a block in the matrix's pattern");
  return static_cast<int>(it - first);
}

void BlockSparseMatrix::CopyValuesFrom(const BlockSparseMatrix& other) {
  BDPGO_ASSERT(other.matrix_.nonZeros() == matrix_.nonZeros() && other.block_ == block_,
               "values copied between matrices of one pattern");
  std::copy_n(other.matrix_.valuePtr(), matrix_.nonZeros(), matrix_.valuePtr());
}

}  // namespace bdpgo::solver::detail

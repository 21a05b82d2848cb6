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
  // The compressed arrays are written directly, in column order and ascending rows, as the value
  // layout of Add assumes (an insert per entry searched and shifted its column every time).
  int entries = 0;
  for (int j = 0; j < num_blocks; ++j) {
    const int stored_blocks = column_offsets_[j + 1] - column_offsets_[j];
    entries += block * (block + 1) / 2 + block * block * (stored_blocks - 1);
  }
  matrix_.resizeNonZeros(entries);
  int* outer = matrix_.outerIndexPtr();
  int* inner = matrix_.innerIndexPtr();
  int next = 0;
  for (int j = 0; j < num_blocks; ++j) {
    for (int k = 0; k < block; ++k) {
      outer[j * block + k] = next;
      for (int r = k; r < block; ++r) inner[next++] = j * block + r;
      for (int p = column_offsets_[j] + 1; p < column_offsets_[j + 1]; ++p) {
        for (int r = 0; r < block; ++r) inner[next++] = rows_of_column_[p] * block + r;
      }
    }
  }
  outer[size] = next;
  std::fill_n(matrix_.valuePtr(), entries, 0.0);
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

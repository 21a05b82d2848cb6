#include "solver/block_pattern.hpp"

#include <algorithm>

#include <bdpgo/core/assert.hpp>
#include <bdpgo/core/elimination.hpp>

namespace bdpgo::solver::detail {
namespace {

// Offsets of a compressed layout with count[j] entries in row or column j.
std::vector<int> OffsetsOf(const std::vector<int>& count) {
  std::vector<int> offsets(count.size() + 1, 0);
  for (std::size_t j = 0; j < count.size(); ++j) offsets[j + 1] = offsets[j] + count[j];
  return offsets;
}

}  // namespace

BlockPattern::BlockPattern(int num_blocks, const std::vector<std::pair<int, int>>& off_diagonal) {
  BDPGO_ASSERT(num_blocks >= 0, "a matrix of no or more blocks");
  // (column, row) of every stored block, the diagonal included, sorted and without repeats: the
  // column-major order of the lower triangle.
  std::vector<std::pair<int, int>> stored;
  stored.reserve(static_cast<std::size_t>(num_blocks) + off_diagonal.size());
  for (int j = 0; j < num_blocks; ++j) stored.emplace_back(j, j);
  for (auto [i, j] : off_diagonal) {
    BDPGO_ASSERT(i != j && std::max(i, j) < num_blocks && std::min(i, j) >= 0,
                 "an off-diagonal block inside the matrix");
    stored.emplace_back(std::min(i, j), std::max(i, j));
  }
  std::sort(stored.begin(), stored.end());
  stored.erase(std::unique(stored.begin(), stored.end()), stored.end());
  std::vector<int> count(static_cast<std::size_t>(num_blocks), 0);
  rows_of_column_.reserve(stored.size());
  for (auto [column, row] : stored) {
    ++count[column];
    rows_of_column_.push_back(row);
  }
  column_offsets_ = OffsetsOf(count);
}

int BlockPattern::PositionInColumn(int i, int j) const {
  const auto first = rows_of_column_.begin() + column_offsets_[j];
  const auto last = rows_of_column_.begin() + column_offsets_[j + 1];
  const auto it = std::lower_bound(first, last, i);
  BDPGO_ASSERT(it != last && *it == i, "a block in the matrix's pattern");
  return static_cast<int>(it - first);
}

LowerRowPattern BlockPattern::StrictLowerRows() const {
  // Column j's rows below the diagonal, transposed: walking the columns in order appends each
  // row's columns ascending.
  const int n = num_blocks();
  std::vector<int> row_count(static_cast<std::size_t>(n), 0);
  for (int row : rows_of_column_) ++row_count[row];
  LowerRowPattern lower;
  lower.offsets = OffsetsOf(row_count);
  for (int i = 0; i < n; ++i) lower.offsets[i + 1] -= i + 1;  // less the diagonals
  lower.columns.resize(static_cast<std::size_t>(lower.offsets[n]));
  std::vector<int> next(lower.offsets.begin(), lower.offsets.end() - 1);
  for (int j = 0; j < n; ++j) {
    for (int p = column_offsets_[j] + 1; p < column_offsets_[j + 1]; ++p)
      lower.columns[next[rows_of_column_[p]]++] = j;
  }
  return lower;
}

const FactorPattern& BlockPattern::Factor() const {
  if (factor_) return *factor_;
  const int n = num_blocks();
  // L's entries come row by row; a counting pass lays them out by column, rows ascending.
  std::vector<std::pair<int, int>> entries;  // (column, row)
  ForEachFactorEntry(StrictLowerRows(),
                     [&](int column, int row) { entries.emplace_back(column, row); });
  std::vector<int> column_count(static_cast<std::size_t>(n), 1);  // the diagonal
  for (const auto& entry : entries) ++column_count[entry.first];
  auto factor = std::make_unique<FactorPattern>();
  factor->offsets = OffsetsOf(column_count);
  factor->rows.resize(static_cast<std::size_t>(factor->offsets[n]));
  std::vector<int> fill(factor->offsets.begin(), factor->offsets.end() - 1);
  for (int j = 0; j < n; ++j) factor->rows[fill[j]++] = j;
  for (auto [column, row] : entries) factor->rows[fill[column]++] = row;
  factor->slot_of_stored = SlotsInFactor(*factor);
  factor_ = std::move(factor);
  return *factor_;
}

std::vector<int> BlockPattern::SlotsInFactor(const FactorPattern& factor) const {
  // L's pattern contains the matrix's: each stored block is found in its column of L.
  std::vector<int> slots;
  slots.reserve(rows_of_column_.size());
  for (int j = 0; j < num_blocks(); ++j) {
    const auto first = factor.rows.begin() + factor.offsets[j];
    const auto last = factor.rows.begin() + factor.offsets[j + 1];
    for (int p = column_offsets_[j]; p < column_offsets_[j + 1]; ++p) {
      const auto it = std::lower_bound(first, last, rows_of_column_[p]);
      slots.push_back(static_cast<int>(it - factor.rows.begin()));
    }
  }
  return slots;
}

}  // namespace bdpgo::solver::detail

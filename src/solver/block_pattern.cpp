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
  const auto n = static_cast<std::size_t>(num_blocks);
  // Each stored block (row, column) of the lower triangle is laid out by two counting passes
  // (by row, then by column, so each column's rows come ascending) rather than by sorting the
  // pairs: a robot builds its pattern at every solve's set-up, and the sort was a fifth of the
  // set-up on Intel's small parts.
  std::vector<int> row_count(n, 0);
  std::vector<int> column_count(n, 1);  // the diagonal
  for (auto [i, j] : off_diagonal) {
    BDPGO_ASSERT(i != j && std::max(i, j) < num_blocks && std::min(i, j) >= 0,
                 "an off-diagonal block inside the matrix");
    ++row_count[static_cast<std::size_t>(std::max(i, j))];
    ++column_count[static_cast<std::size_t>(std::min(i, j))];
  }
  const std::vector<int> row_offsets = OffsetsOf(row_count);
  std::vector<int> columns_by_row(off_diagonal.size());
  std::vector<int> next(row_offsets.begin(), row_offsets.end() - 1);
  for (auto [i, j] : off_diagonal)
    columns_by_row[static_cast<std::size_t>(next[std::max(i, j)]++)] = std::min(i, j);
  // With repeats: every column's diagonal first, then its rows in ascending order.
  const std::vector<int> with_repeats = OffsetsOf(column_count);
  std::vector<int> rows(static_cast<std::size_t>(with_repeats[n]));
  next.assign(with_repeats.begin(), with_repeats.end() - 1);
  for (int j = 0; j < num_blocks; ++j) rows[static_cast<std::size_t>(next[j]++)] = j;
  for (int row = 0; row < num_blocks; ++row) {
    for (int p = row_offsets[row]; p < row_offsets[row + 1]; ++p)
      rows[static_cast<std::size_t>(next[columns_by_row[p]]++)] = row;
  }
  // A repeated block follows itself in its column.
  column_offsets_.assign(n + 1, 0);
  rows_of_column_.reserve(rows.size());
  for (int j = 0; j < num_blocks; ++j) {
    for (int p = with_repeats[j]; p < with_repeats[j + 1]; ++p) {
      if (p == with_repeats[j] || rows[p] != rows[p - 1]) rows_of_column_.push_back(rows[p]);
    }
    column_offsets_[j + 1] = static_cast<int>(rows_of_column_.size());
  }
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

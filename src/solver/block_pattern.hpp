// Private to solver: the block pattern of a symmetric matrix's lower triangle, and of its Cholesky
// factor in the matrix's own order (fill-reducing already). A DGS robot's stages factor matrices
// of one block pattern at three block sizes (D, 1 and the tangent dimension), so the robot builds
// the pattern once, at set-up, and every stage's matrices and factorizations share it: on the
// protocol's small parts, building the patterns and the symbolic factor again in every stage
// was about a fifth of the robots' timed work in a profile of Intel's runs (docs/solvers.md).
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include <bdpgo/core/elimination.hpp>

namespace bdpgo::solver::detail {

// The pattern of a factor L: block column j holds the block rows
// rows[offsets[j] .. offsets[j + 1]), ascending, the diagonal first; stored block p of the
// matrix (an index into BlockPattern::rows_of_column()) is factor block slot_of_stored[p].
struct FactorPattern {
  std::vector<int> offsets;
  std::vector<int> rows;
  std::vector<int> slot_of_stored;
};

class BlockPattern {
 public:
  // num_blocks × num_blocks blocks; `off_diagonal` lists the blocks (i, j), i ≠ j, that may hold
  // values (either triangle, repeats allowed); every diagonal block is always there.
  BlockPattern(int num_blocks, const std::vector<std::pair<int, int>>& off_diagonal);

  [[nodiscard]] int num_blocks() const { return static_cast<int>(column_offsets_.size()) - 1; }
  // Block column j stores the block rows rows_of_column()[column_offsets()[j] ..
  // column_offsets()[j + 1]), ascending, the diagonal first.
  [[nodiscard]] const std::vector<int>& column_offsets() const { return column_offsets_; }
  [[nodiscard]] const std::vector<int>& rows_of_column() const { return rows_of_column_; }
  [[nodiscard]] int StoredBlocks(int j) const {
    return column_offsets_[j + 1] - column_offsets_[j];
  }
  // Whether `other` stores the same blocks: the same pattern object at once, another by value.
  [[nodiscard]] bool SameAs(const BlockPattern& other) const {
    return this == &other ||
           (column_offsets_ == other.column_offsets_ && rows_of_column_ == other.rows_of_column_);
  }
  // The position of block row i among the stored blocks of block column j (0 is the diagonal).
  [[nodiscard]] int PositionInColumn(int i, int j) const;

  // The factor's pattern, computed on the first call (only the block factorization needs it). A
  // pattern belongs to one robot: the call is not thread-safe.
  [[nodiscard]] const FactorPattern& Factor() const;

 private:
  // The strict lower triangle by rows, the symbolic factorization's input.
  [[nodiscard]] LowerRowPattern StrictLowerRows() const;
  // Where each stored block of the matrix lies among `factor`'s rows.
  [[nodiscard]] std::vector<int> SlotsInFactor(const FactorPattern& factor) const;

  std::vector<int> column_offsets_;
  std::vector<int> rows_of_column_;
  mutable std::unique_ptr<const FactorPattern> factor_;
};

}  // namespace bdpgo::solver::detail

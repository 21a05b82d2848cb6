// White-box tests of the solver's private block matrix and local Cholesky factorization.
#include <algorithm>
#include <limits>
#include <memory>
#include <random>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "solver/block_cholesky.hpp"
#include "solver/block_sparse_matrix.hpp"
#include "solver/local_cholesky.hpp"

namespace bdpgo::solver::detail {
namespace {

Eigen::MatrixXd RandomBlock(int size, std::mt19937* rng) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::MatrixXd m(size, size);
  for (int r = 0; r < size; ++r) {
    for (int c = 0; c < size; ++c) m(r, c) = uniform(*rng);
  }
  return m;
}

// A factorization's solution, as a fresh matrix.
template <typename Factorization>
Eigen::MatrixXd SolveWith(const Factorization& factorization, const Eigen::MatrixXd& rhs) {
  Eigen::MatrixXd x;
  factorization.Solve(rhs, &x);
  return x;
}

// A chain of `block`×`block` blocks with a few long-range couplings (which make fill), assembled
// both in the block matrix and densely; diagonally dominant, so positive definite. Every system
// is on one shared pattern, as a DGS robot's stages are.
struct TestSystem {
  static constexpr int kBlocks = 40;
  int block;
  BlockSparseMatrix sparse;
  Eigen::MatrixXd dense;

  static std::vector<std::pair<int, int>> Couplings() {
    std::vector<std::pair<int, int>> pairs;
    for (int i = 0; i + 1 < kBlocks; ++i) pairs.emplace_back(i + 1, i);
    pairs.emplace_back(3, 30);  // the upper triangle, and a repeat below
    pairs.emplace_back(30, 3);
    pairs.emplace_back(39, 0);
    return pairs;
  }

  static const std::shared_ptr<const BlockPattern>& SharedPattern() {
    static const auto pattern = std::make_shared<const BlockPattern>(kBlocks, Couplings());
    return pattern;
  }

  explicit TestSystem(unsigned seed, int block_size = 6)
      : block(block_size),
        sparse(block_size, SharedPattern()),
        dense(Eigen::MatrixXd::Zero(block_size * kBlocks, block_size * kBlocks)) {
    std::mt19937 rng(seed);
    for (auto [i, j] : Couplings()) {
      const Eigen::MatrixXd m = RandomBlock(block, &rng);
      sparse.Add(i, j, m);
      dense.block(block * i, block * j, block, block) += m;
      dense.block(block * j, block * i, block, block) += m.transpose();
    }
    for (int i = 0; i < kBlocks; ++i) {
      const Eigen::MatrixXd a = RandomBlock(block, &rng);
      const Eigen::MatrixXd diagonal =
          a * a.transpose() + 4.0 * block * Eigen::MatrixXd::Identity(block, block);
      sparse.Add(i, i, diagonal);
      dense.block(block * i, block * i, block, block) += diagonal;
    }
  }
};

TEST(BlockPatternTest, StoresEachBlockOnceInTheLowerTriangle) {
  // (0, 2) given in both triangles and twice: one block of column 0.
  const BlockPattern pattern(3, {{2, 0}, {0, 2}, {1, 2}, {2, 0}});
  EXPECT_EQ(pattern.column_offsets(), (std::vector<int>{0, 2, 4, 5}));
  EXPECT_EQ(pattern.rows_of_column(), (std::vector<int>{0, 2, 1, 2, 2}));
  EXPECT_EQ(pattern.PositionInColumn(2, 1), 1);
}

TEST(BlockPatternTest, TheFactorsPatternIsTheFillOfGaussianElimination) {
  // The fill by definition: eliminating column k joins every pair of its rows below k.
  constexpr int n = TestSystem::kBlocks;
  std::vector<std::vector<bool>> filled(n, std::vector<bool>(n, false));
  for (int i = 0; i < n; ++i) filled[i][i] = true;
  for (auto [i, j] : TestSystem::Couplings()) filled[std::max(i, j)][std::min(i, j)] = true;
  for (int k = 0; k < n; ++k) {
    for (int i = k + 1; i < n; ++i) {
      for (int j = k + 1; j <= i; ++j) {
        if (filled[i][k] && filled[j][k]) filled[i][j] = true;
      }
    }
  }
  const FactorPattern& factor = TestSystem::SharedPattern()->Factor();
  for (int j = 0; j < n; ++j) {
    std::vector<int> rows;
    for (int i = j; i < n; ++i) {
      if (filled[i][j]) rows.push_back(i);
    }
    const std::vector<int> stored(factor.rows.begin() + factor.offsets[j],
                                  factor.rows.begin() + factor.offsets[j + 1]);
    EXPECT_EQ(stored, rows) << "column " << j;
  }
  // Every stored block of the matrix sits at its own row in its column of L.
  const BlockPattern& pattern = *TestSystem::SharedPattern();
  for (int j = 0; j < pattern.num_blocks(); ++j) {
    for (int p = pattern.column_offsets()[j]; p < pattern.column_offsets()[j + 1]; ++p)
      EXPECT_EQ(factor.rows[factor.slot_of_stored[p]], pattern.rows_of_column()[p]);
  }
}

TEST(BlockSparseMatrixTest, HoldsTheLowerTriangleOfTheAssembledMatrix) {
  const TestSystem system(1);
  const Eigen::MatrixXd lower = system.dense.triangularView<Eigen::Lower>();
  const Eigen::MatrixXd stored = Eigen::MatrixXd(system.sparse.ToSparse());
  EXPECT_LT((stored - lower).norm(), 1e-12 * lower.norm());
}

TEST(BlockSparseMatrixTest, MayBeEmpty) {
  const BlockSparseMatrix empty(6, 0, {});
  EXPECT_EQ(empty.ToSparse().rows(), 0);
  EXPECT_EQ(empty.ToSparse().nonZeros(), 0);
}

TEST(BlockSparseMatrixTest, CopiesValuesBetweenMatricesOfOnePattern) {
  const TestSystem a(1);
  TestSystem b(2);
  b.sparse.CopyValuesFrom(a.sparse);
  EXPECT_EQ(Eigen::MatrixXd(b.sparse.ToSparse()), Eigen::MatrixXd(a.sparse.ToSparse()));
  // An equal pattern of its own will do too.
  BlockSparseMatrix c(6, TestSystem::kBlocks, TestSystem::Couplings());
  c.CopyValuesFrom(a.sparse);
  EXPECT_EQ(Eigen::MatrixXd(c.ToSparse()), Eigen::MatrixXd(a.sparse.ToSparse()));
}

TEST(LocalCholeskyTest, EveryMethodSolvesTheSystem) {
  const TestSystem system(3);
  std::mt19937 rng(4);
  const Eigen::MatrixXd rhs = RandomBlock(system.block * TestSystem::kBlocks, &rng);
  const Eigen::MatrixXd expected = system.dense.ldlt().solve(rhs);
  for (CholeskyMethod method : {CholeskyMethod::kBlock, CholeskyMethod::kSupernodal}) {
    LocalCholesky cholesky(method);
    cholesky.Analyze(system.sparse);
    ASSERT_TRUE(cholesky.Factorize(system.sparse));
    EXPECT_LT((SolveWith(cholesky, rhs) - expected).norm(), 1e-10 * expected.norm());
  }
}

TEST(BlockSparseMatrixTest, ReadsBackEachStoredBlock) {
  const TestSystem system(5, 3);
  const std::vector<int>& offsets = system.sparse.pattern().column_offsets();
  const std::vector<int>& rows = system.sparse.pattern().rows_of_column();
  for (int j = 0; j < system.sparse.num_blocks(); ++j) {
    for (int p = offsets[j]; p < offsets[j + 1]; ++p) {
      const Eigen::Matrix3d expected = system.dense.block<3, 3>(3 * rows[p], 3 * j);
      EXPECT_EQ(system.sparse.StoredBlock<3>(j, p), expected) << rows[p] << ", " << j;
    }
  }
}

TEST(BlockCholeskyTest, SolvesEveryBlockSizeWithFill) {
  // Three right-hand sides, as the rotation stage has (and the translation stage, on its scalar
  // matrix); the couplings 3–30 and 0–39 fill the chain's factor. Every size is on one pattern.
  for (int block : {1, 2, 3, 6}) {
    const TestSystem system(6, block);
    std::mt19937 rng(7);
    const Eigen::MatrixXd rhs = RandomBlock(block * TestSystem::kBlocks, &rng).leftCols(3);
    const auto factor = BlockCholesky::Analyze(system.sparse);
    ASSERT_TRUE(factor->Factorize(system.sparse));
    const Eigen::MatrixXd expected = system.dense.llt().solve(rhs);
    EXPECT_LT((SolveWith(*factor, rhs) - expected).norm(), 1e-10 * expected.norm()) << block;
  }
}

TEST(BlockCholeskyTest, RefactorsNewValuesOfThePattern) {
  const TestSystem first(8, 3);
  const TestSystem second(9, 3);
  const auto factor = BlockCholesky::Analyze(first.sparse);
  ASSERT_TRUE(factor->Factorize(first.sparse));
  ASSERT_TRUE(factor->Factorize(second.sparse));
  const Eigen::VectorXd rhs = Eigen::VectorXd::Ones(3 * TestSystem::kBlocks);
  const Eigen::VectorXd expected = second.dense.llt().solve(rhs);
  EXPECT_LT((SolveWith(*factor, rhs) - expected).norm(), 1e-10 * expected.norm());
}

TEST(BlockCholeskyTest, ReusesOneSolutionForRightHandSidesOfAnyShape) {
  // A sweep solves into last sweep's storage; the stages differ in their number of columns.
  const TestSystem system(10, 6);
  std::mt19937 rng(11);
  const auto factor = BlockCholesky::Analyze(system.sparse);
  ASSERT_TRUE(factor->Factorize(system.sparse));
  Eigen::MatrixXd x;
  for (int columns : {3, 1, 1, 2}) {
    const Eigen::MatrixXd rhs = RandomBlock(6 * TestSystem::kBlocks, &rng).leftCols(columns);
    factor->Solve(rhs, &x);
    const Eigen::MatrixXd expected = system.dense.llt().solve(rhs);
    EXPECT_LT((x - expected).norm(), 1e-10 * expected.norm()) << columns;
  }
}

TEST(LocalCholeskyTest, ReportsASingularMatrix) {
  // A pose tied to nothing: its diagonal block is zero.
  BlockSparseMatrix singular(3, 2, {{1, 0}});
  singular.Add(0, 0, Eigen::Matrix3d::Identity());
  for (CholeskyMethod method : {CholeskyMethod::kBlock, CholeskyMethod::kSupernodal}) {
    LocalCholesky cholesky(method);
    cholesky.Analyze(singular);
    EXPECT_FALSE(cholesky.Factorize(singular)) << static_cast<int>(method);
  }
}

TEST(BlockCholeskyTest, RefusesAnIndefiniteOrNotANumberBlock) {
  for (const double bad : {-1.0, std::numeric_limits<double>::quiet_NaN()}) {
    BlockSparseMatrix matrix(3, 2, {{1, 0}});
    matrix.Add(0, 0, Eigen::Matrix3d::Identity());
    Eigen::Matrix3d second = Eigen::Matrix3d::Identity();
    second(2, 2) = bad;  // the last pivot of the second pose's block
    matrix.Add(1, 1, second);
    const std::unique_ptr<BlockCholesky> factor = BlockCholesky::Analyze(matrix);
    EXPECT_FALSE(factor->Factorize(matrix)) << bad;
  }
}

TEST(LocalCholeskyTest, SupernodalOnlyForLargeFactorizations) {
  EXPECT_EQ(CholeskyMethodFor(1e5), CholeskyMethod::kBlock);
  EXPECT_EQ(CholeskyMethodFor(1e11), CholeskyMethod::kSupernodal);
}

}  // namespace
}  // namespace bdpgo::solver::detail

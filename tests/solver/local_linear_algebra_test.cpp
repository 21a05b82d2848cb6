// White-box tests of the solver's private block matrix and local Cholesky factorization.
#include <random>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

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

// A chain of 6×6 blocks with a few long-range couplings, assembled both in the block matrix and
// densely; diagonally dominant, so positive definite.
struct TestSystem {
  static constexpr int kBlock = 6;
  static constexpr int kBlocks = 40;
  BlockSparseMatrix sparse{kBlock, kBlocks, Couplings()};
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(kBlock * kBlocks, kBlock* kBlocks);

  static std::vector<std::pair<int, int>> Couplings() {
    std::vector<std::pair<int, int>> pairs;
    for (int i = 0; i + 1 < kBlocks; ++i) pairs.emplace_back(i + 1, i);
    pairs.emplace_back(3, 30);  // the upper triangle, and a repeat below
    pairs.emplace_back(30, 3);
    pairs.emplace_back(39, 0);
    return pairs;
  }

  explicit TestSystem(unsigned seed) {
    std::mt19937 rng(seed);
    for (auto [i, j] : Couplings()) {
      const Eigen::MatrixXd m = RandomBlock(kBlock, &rng);
      sparse.Add(i, j, m);
      dense.block(kBlock * i, kBlock * j, kBlock, kBlock) += m;
      dense.block(kBlock * j, kBlock * i, kBlock, kBlock) += m.transpose();
    }
    for (int i = 0; i < kBlocks; ++i) {
      const Eigen::MatrixXd a = RandomBlock(kBlock, &rng);
      const Eigen::MatrixXd diagonal =
          a * a.transpose() + 20.0 * Eigen::MatrixXd::Identity(kBlock, kBlock);
      sparse.Add(i, i, diagonal);
      dense.block(kBlock * i, kBlock * i, kBlock, kBlock) += diagonal;
    }
  }
};

TEST(BlockSparseMatrixTest, HoldsTheLowerTriangleOfTheAssembledMatrix) {
  const TestSystem system(1);
  const Eigen::MatrixXd lower = system.dense.triangularView<Eigen::Lower>();
  const Eigen::MatrixXd stored = Eigen::MatrixXd(system.sparse.matrix());
  EXPECT_LT((stored - lower).norm(), 1e-12 * lower.norm());
}

TEST(BlockSparseMatrixTest, MayBeEmpty) {
  const BlockSparseMatrix empty(6, 0, {});
  EXPECT_EQ(empty.matrix().rows(), 0);
  EXPECT_EQ(empty.matrix().nonZeros(), 0);
}

TEST(BlockSparseMatrixTest, CopiesValuesBetweenMatricesOfOnePattern) {
  const TestSystem a(1);
  TestSystem b(2);
  b.sparse.CopyValuesFrom(a.sparse);
  EXPECT_EQ(Eigen::MatrixXd(b.sparse.matrix()), Eigen::MatrixXd(a.sparse.matrix()));
}

TEST(LocalCholeskyTest, BothMethodsSolveTheSystem) {
  const TestSystem system(3);
  std::mt19937 rng(4);
  const Eigen::MatrixXd rhs = RandomBlock(TestSystem::kBlock * TestSystem::kBlocks, &rng);
  const Eigen::MatrixXd expected = system.dense.ldlt().solve(rhs);
  for (CholeskyMethod method : {CholeskyMethod::kSimplicial, CholeskyMethod::kSupernodal}) {
    LocalCholesky cholesky(method);
    cholesky.Analyze(system.sparse.matrix());
    ASSERT_TRUE(cholesky.Factorize(system.sparse.matrix()));
    EXPECT_LT((cholesky.Solve(rhs) - expected).norm(), 1e-10 * expected.norm());
  }
}

TEST(LocalCholeskyTest, ReportsASingularMatrix) {
  // A pose tied to nothing: its diagonal block is zero.
  BlockSparseMatrix singular(3, 2, {{1, 0}});
  singular.Add(0, 0, Eigen::Matrix3d::Identity());
  for (CholeskyMethod method : {CholeskyMethod::kSimplicial, CholeskyMethod::kSupernodal}) {
    LocalCholesky cholesky(method);
    cholesky.Analyze(singular.matrix());
    EXPECT_FALSE(cholesky.Factorize(singular.matrix())) << static_cast<int>(method);
  }
}

TEST(LocalCholeskyTest, SupernodalOnlyForLargeFactorizations) {
  EXPECT_EQ(CholeskyMethodFor(1e5), CholeskyMethod::kSimplicial);
  EXPECT_EQ(CholeskyMethodFor(1e9), CholeskyMethod::kSupernodal);
}

}  // namespace
}  // namespace bdpgo::solver::detail

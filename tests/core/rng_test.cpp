#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <bdpgo/core/rng.hpp>

namespace bdpgo {
namespace {

TEST(RngTest, SameSeedGivesTheSameSequence) {
  Rng a(42);
  Rng b(42);
  for (int k = 0; k < 100; ++k) {
    EXPECT_EQ(a.Uniform(), b.Uniform());
    EXPECT_EQ(a.Normal(), b.Normal());
    EXPECT_EQ(a.UniformIndex(17), b.UniformIndex(17));
  }
}

TEST(RngTest, DifferentSeedsDiffer) {
  Rng a(1);
  Rng b(2);
  EXPECT_NE(a.Uniform(), b.Uniform());
}

TEST(RngTest, DrawsStayInRange) {
  Rng rng(3);
  for (int k = 0; k < 10000; ++k) {
    const double u = rng.Uniform();
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
    EXPECT_LT(rng.UniformIndex(5), 5u);
    const double v = rng.Uniform(-2.0, 3.0);
    EXPECT_GE(v, -2.0);
    EXPECT_LT(v, 3.0);
  }
}

TEST(RngTest, NormalHasUnitVarianceAndZeroMean) {
  Rng rng(4);
  constexpr int n = 200000;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (int k = 0; k < n; ++k) {
    const double x = rng.Normal();
    sum += x;
    sum_sq += x * x;
  }
  // Standard errors: 1/√n ≈ 0.0022 for the mean, √(2/n) ≈ 0.0032 for the variance.
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum_sq / n, 1.0, 0.015);
}

TEST(RngTest, UniformIndexCoversTheRangeEvenly) {
  Rng rng(5);
  std::vector<int> counts(4, 0);
  for (int k = 0; k < 40000; ++k) ++counts[rng.UniformIndex(4)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
}

TEST(RngTest, ForkedGeneratorsAreReproducible) {
  Rng a(9);
  Rng b(9);
  Rng fa = a.Fork();
  Rng fb = b.Fork();
  EXPECT_EQ(fa.Uniform(), fb.Uniform());
  EXPECT_NE(fa.Uniform(), a.Uniform());
}

}  // namespace
}  // namespace bdpgo

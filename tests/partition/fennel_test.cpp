#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <bdpgo/partition/fennel.hpp>

namespace bdpgo::partition {
namespace {

// k = 3, n_v = 12, n_e = 18: α = 18·√3 / 12^1.5 = 0.75, so the size penalty of a part is
// α·γ·√|P| = 1.125·√|P|; the capacity is ⌈1.1·12/3⌉ = 5.
Fennel SmallExample() {
  Fennel fennel(3, FennelOptions{});
  fennel.SetExpectedSize(12, 18);
  return fennel;
}

TEST(FennelTest, ParametersFollowTheFormula) {
  const Fennel fennel = SmallExample();
  EXPECT_NEAR(fennel.alpha(), 18.0 * std::sqrt(3.0) / std::pow(12.0, 1.5), 1e-15);
  EXPECT_NEAR(fennel.alpha(), 0.75, 1e-12);
  EXPECT_EQ(fennel.capacity(), 5u);
}

TEST(FennelTest, BalanceTermCanOutweighNeighbours) {
  const Fennel fennel = SmallExample();
  const std::vector<std::size_t> sizes = {4, 1, 0};
  // Two neighbours in part 0, one in part 1: scores 2 − 2.25, 1 − 1.125 and 0. Part 2 wins.
  EXPECT_EQ(fennel.Choose(std::vector<PartId>{0, 0, 1}, sizes), 2u);
  // Three neighbours in part 0: 3 − 2.25 = 0.75 beats 0.
  EXPECT_EQ(fennel.Choose(std::vector<PartId>{0, 0, 0}, sizes), 0u);
}

TEST(FennelTest, FullPartsAreSkipped) {
  const Fennel fennel = SmallExample();
  // Part 0 is at the capacity of 5: however many neighbours it has, it gets nothing.
  EXPECT_EQ(fennel.Choose(std::vector<PartId>(10, 0), std::vector<std::size_t>{5, 3, 4}), 1u);
  // Every part full: the smallest is chosen.
  EXPECT_EQ(fennel.Choose(std::vector<PartId>{0}, std::vector<std::size_t>{7, 5, 6}), 1u);
}

TEST(FennelTest, MaxImbalanceFillsPartsUpRelativeToTheSmallest) {
  FennelOptions options;
  options.max_imbalance = 1.25;
  Fennel fennel(3, options);
  fennel.SetExpectedSize(12, 18);
  // Sizes 5, 4, 4: part 0 is at the load limit, so part 1 (its neighbours) takes it.
  EXPECT_EQ(fennel.Choose(std::vector<PartId>{0, 1}, std::vector<std::size_t>{5, 4, 4}), 1u);
  // Sizes 4, 5, 4 with a limit of 5 not reached by part 0: 4 + 1 = 5 ≤ 1.25 · 4, part 0 may grow.
  EXPECT_EQ(fennel.Choose(std::vector<PartId>{0, 0, 0}, std::vector<std::size_t>{4, 5, 4}), 0u);
  // Sizes 4, 4, 3: 4 + 1 > 1.25 · 3, so parts 0 and 1 are full whatever their neighbours.
  EXPECT_EQ(fennel.Choose(std::vector<PartId>{0, 0, 0, 1}, std::vector<std::size_t>{4, 4, 3}), 2u);
  // Off (0), the same call follows the neighbours.
  EXPECT_EQ(
      SmallExample().Choose(std::vector<PartId>{0, 0, 0, 1}, std::vector<std::size_t>{4, 4, 3}),
      0u);
  options.max_imbalance = 0.5;
  EXPECT_FALSE(options.Validate().ok());
}

TEST(FennelTest, MaxWorkImbalanceFillsPartsUpByTheirWork) {
  FennelOptions options;
  options.max_work_imbalance = 1.2;
  Fennel fennel(3, options);
  fennel.SetExpectedSize(12, 18);
  const std::vector<PartId> neighbours = {0, 0, 0};
  const std::vector<std::size_t> sizes = {3, 3, 3};
  // Works 30, 20, 20 and a vertex of 5: the mean after placing it is 25, the cap 30, so part 0
  // (30 + 5) is full and part 1, the lower label of the two lighter ones, takes the vertex.
  const std::vector<double> heavy = {30.0, 20.0, 20.0};
  EXPECT_EQ(fennel.Choose(neighbours, sizes, {}, {.parts = heavy, .vertex = 5.0}), 1u);
  // Within the cap (works 24, 23, 23), or without works, the neighbours decide.
  const std::vector<double> even = {24.0, 23.0, 23.0};
  EXPECT_EQ(fennel.Choose(neighbours, sizes, {}, {.parts = even, .vertex = 5.0}), 0u);
  EXPECT_EQ(fennel.Choose(neighbours, sizes), 0u);
  // Off (0), the works are ignored.
  EXPECT_EQ(SmallExample().Choose(neighbours, sizes, {}, {.parts = heavy, .vertex = 5.0}), 0u);
  options.max_work_imbalance = 0.9;
  EXPECT_NE(options.Validate().message().find("max_work_imbalance"), std::string::npos);
}

TEST(FennelTest, TiesGoToTheSmallerPartThenTheLowerLabel) {
  const Fennel fennel = SmallExample();
  // Parts 1 and 2 both score 1 − 1.125 at equal sizes: the lower label.
  EXPECT_EQ(fennel.Choose(std::vector<PartId>{1, 2}, std::vector<std::size_t>{4, 1, 1}), 1u);
  // No neighbours, sizes 0, 0, 0: part 0.
  EXPECT_EQ(fennel.Choose({}, std::vector<std::size_t>{0, 0, 0}), 0u);
  // Without expected edges α = 0, every part without neighbours scores 0: the smallest wins.
  Fennel no_edges(3, FennelOptions{});
  no_edges.SetExpectedSize(30, 0);
  EXPECT_EQ(no_edges.Choose({}, std::vector<std::size_t>{3, 1, 2}), 1u);
}

TEST(FennelTest, OnlyEligiblePartsReceive) {
  const Fennel fennel = SmallExample();
  const std::vector<bool> eligible = {false, true, false};
  EXPECT_EQ(
      fennel.Choose(std::vector<PartId>{0, 0, 0}, std::vector<std::size_t>{0, 3, 0}, eligible), 1u);
  const std::vector<bool> none = {false, false, false};
  EXPECT_EQ(fennel.Choose({}, std::vector<std::size_t>{0, 0, 0}, none), kNoPart);
}

TEST(FennelTest, UpdateParametersExpectsDnMoreKeyframes) {
  Fennel fennel(10, FennelOptions{});
  fennel.UpdateParameters(100, 150, 100);
  EXPECT_DOUBLE_EQ(fennel.expected_vertices(), 200.0);
  EXPECT_DOUBLE_EQ(fennel.expected_edges(), 300.0);
  EXPECT_EQ(fennel.capacity(), 22u);  // ⌈1.1 · 200 / 10⌉
}

TEST(FennelOptionsTest, DefaultsAreValidAndRangesChecked) {
  EXPECT_TRUE(FennelOptions{}.Validate().ok());
  EXPECT_FALSE((FennelOptions{.gamma = 1.0}).Validate().ok());
  EXPECT_FALSE((FennelOptions{.nu = 0.9}).Validate().ok());
}

}  // namespace
}  // namespace bdpgo::partition

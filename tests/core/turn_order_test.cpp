#include <gtest/gtest.h>

#include <bdpgo/core/turn_order.hpp>

namespace bdpgo {
namespace {

// Blocks given by the block of each vertex and the edges between vertices: each block borrows
// the vertices of other blocks its vertices share an edge with.
struct Blocks {
  std::vector<std::uint32_t> block_of;
  std::vector<std::vector<VertexIndex>> borrowed;
  std::vector<bool> has_anchor;

  Blocks(std::vector<std::uint32_t> of,
         const std::vector<std::pair<VertexIndex, VertexIndex>>& edges,
         std::vector<bool> anchors)
      : block_of(std::move(of)), borrowed(anchors.size()), has_anchor(std::move(anchors)) {
    for (auto [a, b] : edges) {
      if (block_of[a] == block_of[b]) continue;
      borrowed[block_of[a]].push_back(b);
      borrowed[block_of[b]].push_back(a);
    }
  }
  [[nodiscard]] BlockBorders Borders() const {
    return {.block_of = block_of, .borrowed = borrowed, .has_anchor = has_anchor};
  }
};

TEST(TurnOrderTest, GrowsFromTheAnchorsBlockTheMostBorderingFirst) {
  // Block 2 holds the anchor. Block 0 borders it with two poses, block 1 with one; block 3
  // borders only block 1.
  const Blocks blocks({0, 0, 1, 2, 2, 3},
                      {{0, 3}, {1, 4}, {2, 4}, {2, 5}, {0, 1}, {3, 4}},
                      {false, false, true, false});
  const std::vector<std::uint32_t> order = BlockTurnOrder(blocks.Borders());
  EXPECT_EQ(order, (std::vector<std::uint32_t>{2, 0, 1, 3}));
  // Block 0 and block 3 border only blocks before them; the anchor's block and block 1 do not.
  EXPECT_EQ(FactorsOncePerStage(blocks.Borders(), order),
            (std::vector<bool>{true, false, false, true}));
}

TEST(TurnOrderTest, TiesGoToTheLowestBlock) {
  // A star: blocks 0, 1 and 3 each border the anchor's block 2 with one pose.
  const Blocks blocks({0, 1, 2, 3}, {{2, 0}, {2, 1}, {2, 3}}, {false, false, true, false});
  EXPECT_EQ(BlockTurnOrder(blocks.Borders()), (std::vector<std::uint32_t>{2, 0, 1, 3}));
}

TEST(TurnOrderTest, AnUnreachedBlockStartsFromAnAnchorOrElseTheLowestId) {
  // Two components of blocks: {0, 1} without an anchor and {2, 3} with one in block 3, and
  // block 4 alone.
  const Blocks blocks({0, 1, 2, 3, 4}, {{0, 1}, {2, 3}}, {false, false, false, true, false});
  const std::vector<std::uint32_t> order = BlockTurnOrder(blocks.Borders());
  EXPECT_EQ(order, (std::vector<std::uint32_t>{3, 2, 0, 1, 4}));
  // A block with no neighbours factors once; a start with a later neighbour twice.
  EXPECT_EQ(FactorsOncePerStage(blocks.Borders(), order),
            (std::vector<bool>{false, true, true, false, true}));
}

}  // namespace
}  // namespace bdpgo

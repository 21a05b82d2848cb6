// White-box test of the order in which DGS's blocks take their turns.
#include "solver/turn_order.hpp"

#include <gtest/gtest.h>

namespace bdpgo::solver::detail {
namespace {

// Block b owns vertex b alone and borders the blocks in neighbours[b].
struct BlockGraph {
  std::vector<RobotProblem> blocks;
  std::vector<std::uint32_t> block_of;
  std::vector<bool> anchors;
};

BlockGraph OnePosePerBlock(const std::vector<std::vector<VertexIndex>>& neighbours) {
  BlockGraph g;
  for (VertexIndex b = 0; b < neighbours.size(); ++b) {
    RobotProblem p;
    p.robot = b;
    p.own = {b};
    p.borrowed = neighbours[b];
    g.blocks.push_back(p);
    g.block_of.push_back(b);
  }
  g.anchors.assign(neighbours.size(), false);
  g.anchors[0] = true;
  return g;
}

std::vector<bool> Last(const BlockGraph& g, const std::vector<double>& weight) {
  return BlocksLast(g.blocks, g.block_of, g.anchors, weight);
}

TEST(TurnOrderTest, LastBlocksLeaveEveryOtherBlockReachingTheAnchor) {
  // The chain 0–1–2–3–4 anchored at 0: taking 2 or 3 (or 1) last would cut the blocks beyond
  // them off the anchor in the first sweep; only the end of the chain can wait.
  const BlockGraph chain = OnePosePerBlock({{1}, {0, 2}, {1, 3}, {2, 4}, {3}});
  EXPECT_EQ(Last(chain, {5, 1, 4, 3, 2}), (std::vector<bool>{false, false, false, false, true}));
}

TEST(TurnOrderTest, LastBlocksAreHeaviestFirstAndNeverNeighbours) {
  // A star around the anchor's block 0, whose leaves 1 and 2 also border each other: the heavier
  // of the two waits, and so do the leaves 3 and 4. The anchor's block never waits.
  const BlockGraph star = OnePosePerBlock({{1, 2, 3, 4}, {0, 2}, {0, 1}, {0}, {0}});
  EXPECT_EQ(Last(star, {9, 2, 3, 1, 1}), (std::vector<bool>{false, false, true, true, true}));
  EXPECT_EQ(Last(star, {9, 3, 2, 1, 1}), (std::vector<bool>{false, true, false, true, true}));
}

TEST(TurnOrderTest, TheOrderGrowsFromTheAnchorAndEndsWithTheLastBlocks) {
  const BlockGraph star = OnePosePerBlock({{1, 2, 3, 4}, {0, 2}, {0, 1}, {0}, {0}});
  const std::vector<bool> none(5, false);
  EXPECT_EQ(TurnOrder(star.blocks, star.block_of, star.anchors, none),
            (std::vector<std::uint32_t>{0, 1, 2, 3, 4}));
  const std::vector<bool> last = {false, false, true, true, false};
  EXPECT_EQ(TurnOrder(star.blocks, star.block_of, star.anchors, last),
            (std::vector<std::uint32_t>{0, 1, 4, 2, 3}));
  // From block 2 of the chain 0–1–2 anchored there, block 1 borders it, then block 0.
  BlockGraph chain = OnePosePerBlock({{1}, {0, 2}, {1}});
  chain.anchors = {false, false, true};
  EXPECT_EQ(TurnOrder(chain.blocks, chain.block_of, chain.anchors, {false, false, false}),
            (std::vector<std::uint32_t>{2, 1, 0}));
}

}  // namespace
}  // namespace bdpgo::solver::detail

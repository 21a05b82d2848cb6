// The order in which DGS's blocks take their turns, and which blocks that lets factor once per
// stage. DGS orders its blocks by this rule (solver/dgs.hpp); the partitioner predicts from it
// how much factorization work each part will give its robot (partition/factor_work.hpp), which
// depends on where the part's blocks fall in the order.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <bdpgo/core/pose_graph.hpp>

namespace bdpgo {

// The blocks of a distributed solve: block_of[v] for every vertex, and per block the vertices of
// other blocks its poses share an edge with ("borrowed", each once) and whether it holds a gauge
// anchor. Every block has at least one vertex.
struct BlockBorders {
  std::span<const std::uint32_t> block_of;
  std::span<const std::vector<VertexIndex>> borrowed;
  const std::vector<bool>& has_anchor;
};

// solvers.md §2.2 (orderRobots), over the blocks: from the first block holding an anchor,
// repeatedly every block bordering the ordered ones, the most borrowed poses in ordered blocks
// first (then the lowest id); a block no ordered block reaches starts again from the lowest-id
// block holding an anchor, or else the lowest id. Returns the blocks in turn order.
std::vector<std::uint32_t> BlockTurnOrder(const BlockBorders& blocks);

// Per block, whether every block it borders takes its turn before it: with flagged
// initialization its first sweep then already sees every separator, and it factors its matrix
// once per stage instead of twice. `order` is BlockTurnOrder's.
std::vector<bool> FactorsOncePerStage(const BlockBorders& blocks,
                                      std::span<const std::uint32_t> order);

}  // namespace bdpgo

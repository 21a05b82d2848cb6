// Private to solver: the order in which DGS's blocks take their turns in a sweep (solvers.md
// §2.2, distributed-mapper's orderRobots, here over blocks), and which blocks go last.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <bdpgo/solver/robot_problem.hpp>

namespace bdpgo::solver::detail {

// The blocks that take their turn after all the others. With flagged initialization a block
// whose neighbours have all updated before its first turn sees every separator from the start,
// so its local matrix is the same in every sweep and it factors once per stage instead of twice.
// Chosen heaviest first by `weight` (each block's factorization cost): never a block that holds
// an anchor, never two neighbours, and only while every other block still reaches an anchor's
// block through the others, so that each can take its first turn. `block_of` gives the block of
// every vertex; `blocks[b].borrowed` names the vertices bordering block b.
std::vector<bool> BlocksLast(const std::vector<RobotProblem>& blocks,
                             std::span<const std::uint32_t> block_of,
                             const std::vector<bool>& anchors,
                             std::span<const double> weight);

// The turn order: from the block of the first anchor, repeatedly every block with poses
// bordering the ordered ones, the most bordering first; a block no ordered block reaches starts
// again from its own anchor, or else the lowest id. The blocks marked in `last` follow all the
// others, in id order. Blocks without poses take no turn.
std::vector<std::uint32_t> TurnOrder(const std::vector<RobotProblem>& blocks,
                                     std::span<const std::uint32_t> block_of,
                                     const std::vector<bool>& anchors,
                                     const std::vector<bool>& last);

}  // namespace bdpgo::solver::detail

#include "solver/turn_order.hpp"

#include <algorithm>
#include <deque>
#include <limits>
#include <numeric>

#include <bdpgo/core/assert.hpp>

namespace bdpgo::solver::detail {
namespace {

std::vector<bool> BlocksWithAnchors(std::size_t num_blocks,
                                    std::span<const std::uint32_t> block_of,
                                    const std::vector<bool>& anchors) {
  std::vector<bool> has_anchor(num_blocks, false);
  for (VertexIndex v = 0; v < anchors.size(); ++v) {
    if (anchors[v]) has_anchor[block_of[v]] = true;
  }
  return has_anchor;
}

// The blocks bordering each block, ascending.
std::vector<std::vector<std::uint32_t>> NeighbourBlocks(const std::vector<RobotProblem>& blocks,
                                                        std::span<const std::uint32_t> block_of) {
  std::vector<std::vector<std::uint32_t>> neighbours(blocks.size());
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    for (VertexIndex v : blocks[b].borrowed) neighbours[b].push_back(block_of[v]);
    std::sort(neighbours[b].begin(), neighbours[b].end());
    neighbours[b].erase(std::unique(neighbours[b].begin(), neighbours[b].end()),
                        neighbours[b].end());
  }
  return neighbours;
}

// Whether every block outside `excluded` reaches an anchor's block through blocks outside it.
bool EveryBlockReachesAnAnchor(const std::vector<std::vector<std::uint32_t>>& neighbours,
                               const std::vector<bool>& has_anchor,
                               const std::vector<bool>& excluded) {
  std::vector<bool> reached(neighbours.size(), false);
  std::deque<std::uint32_t> queue;
  for (std::uint32_t b = 0; b < neighbours.size(); ++b) {
    if (has_anchor[b] && !excluded[b]) {
      reached[b] = true;
      queue.push_back(b);
    }
  }
  while (!queue.empty()) {
    const std::uint32_t b = queue.front();
    queue.pop_front();
    for (std::uint32_t n : neighbours[b]) {
      if (excluded[n] || reached[n]) continue;
      reached[n] = true;
      queue.push_back(n);
    }
  }
  for (std::uint32_t b = 0; b < neighbours.size(); ++b) {
    if (!excluded[b] && !reached[b]) return false;
  }
  return true;
}

}  // namespace

std::vector<bool> BlocksLast(const std::vector<RobotProblem>& blocks,
                             std::span<const std::uint32_t> block_of,
                             const std::vector<bool>& anchors,
                             std::span<const double> weight) {
  BDPGO_ASSERT(weight.size() == blocks.size(), "one weight per block");
  const std::vector<bool> has_anchor = BlocksWithAnchors(blocks.size(), block_of, anchors);
  const std::vector<std::vector<std::uint32_t>> neighbours = NeighbourBlocks(blocks, block_of);
  std::vector<std::uint32_t> heaviest_first(blocks.size());
  std::iota(heaviest_first.begin(), heaviest_first.end(), 0u);
  std::stable_sort(heaviest_first.begin(),
                   heaviest_first.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return weight[a] > weight[b]; });
  std::vector<bool> last(blocks.size(), false);
  for (std::uint32_t b : heaviest_first) {
    if (has_anchor[b] || blocks[b].own.empty()) continue;
    const bool borders_a_last_block = std::any_of(
        neighbours[b].begin(), neighbours[b].end(), [&](std::uint32_t n) { return last[n]; });
    if (borders_a_last_block) continue;
    last[b] = true;
    if (!EveryBlockReachesAnAnchor(neighbours, has_anchor, last)) last[b] = false;
  }
  return last;
}

std::vector<std::uint32_t> TurnOrder(const std::vector<RobotProblem>& blocks,
                                     std::span<const std::uint32_t> block_of,
                                     const std::vector<bool>& anchors,
                                     const std::vector<bool>& last) {
  const std::size_t n = blocks.size();
  BDPGO_ASSERT(last.size() == n, "one flag per block");
  const std::vector<bool> has_anchor = BlocksWithAnchors(n, block_of, anchors);
  std::vector<bool> ordered(n, false);
  std::vector<std::uint32_t> order;
  const auto append = [&](std::uint32_t b) {
    ordered[b] = true;
    order.push_back(b);
  };
  const auto remaining = [&](std::uint32_t b) {
    return !ordered[b] && !last[b] && !blocks[b].own.empty();
  };
  while (true) {
    std::vector<std::pair<std::size_t, std::uint32_t>> bordering;  // (count, block)
    for (std::uint32_t b = 0; b < n; ++b) {
      if (!remaining(b)) continue;
      std::size_t count = 0;
      for (VertexIndex v : blocks[b].borrowed) count += ordered[block_of[v]] ? 1 : 0;
      if (count > 0) bordering.emplace_back(count, b);
    }
    if (!bordering.empty()) {
      std::sort(bordering.begin(), bordering.end(), [](const auto& a, const auto& b) {
        return a.first != b.first ? a.first > b.first : a.second < b.second;
      });
      for (const auto& [count, b] : bordering) append(b);
      continue;
    }
    constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    std::uint32_t start = kNone;
    for (std::uint32_t b = 0; b < n && start == kNone; ++b) {
      if (remaining(b) && has_anchor[b]) start = b;
    }
    for (std::uint32_t b = 0; b < n && start == kNone; ++b) {
      if (remaining(b)) start = b;
    }
    if (start == kNone) break;
    append(start);
  }
  for (std::uint32_t b = 0; b < n; ++b) {
    if (last[b] && !blocks[b].own.empty()) order.push_back(b);
  }
  return order;
}

}  // namespace bdpgo::solver::detail

#include <algorithm>
#include <utility>

#include <bdpgo/core/assert.hpp>
#include <bdpgo/core/turn_order.hpp>

namespace bdpgo {

namespace {

// Appends to `order` the blocks not yet ordered that border ordered ones, the most bordering
// first (ties: lower index), and marks them ordered; returns how many it appended.
std::size_t AppendBordering(const BlockBorders& blocks,
                            std::vector<bool>* ordered,
                            std::vector<std::uint32_t>* order) {
  std::vector<std::pair<std::size_t, std::uint32_t>> bordering;  // (count, block)
  for (std::uint32_t b = 0; b < ordered->size(); ++b) {
    if ((*ordered)[b]) continue;
    std::size_t count = 0;
    for (VertexIndex v : blocks.borrowed[b]) count += (*ordered)[blocks.block_of[v]] ? 1 : 0;
    if (count > 0) bordering.emplace_back(count, b);
  }
  std::sort(bordering.begin(), bordering.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  for (const auto& [count, b] : bordering) {
    (*ordered)[b] = true;
    order->push_back(b);
  }
  return bordering.size();
}

// Where the order starts again when no unordered block borders an ordered one: the first
// unordered block with an anchor, else the first unordered block.
std::uint32_t NextStart(const BlockBorders& blocks, const std::vector<bool>& ordered) {
  for (std::uint32_t b = 0; b < ordered.size(); ++b) {
    if (!ordered[b] && blocks.has_anchor[b]) return b;
  }
  const auto first = std::find(ordered.begin(), ordered.end(), false);
  BDPGO_ASSERT(first != ordered.end(), "a block is left to order");
  return static_cast<std::uint32_t>(first - ordered.begin());
}

}  // namespace

std::vector<std::uint32_t> BlockTurnOrder(const BlockBorders& blocks) {
  const std::size_t n = blocks.borrowed.size();
  BDPGO_ASSERT(blocks.has_anchor.size() == n, "one anchor flag per block");
  std::vector<bool> ordered(n, false);
  std::vector<std::uint32_t> order;
  order.reserve(n);
  while (order.size() < n) {
    if (AppendBordering(blocks, &ordered, &order) > 0) continue;
    const std::uint32_t start = NextStart(blocks, ordered);
    ordered[start] = true;
    order.push_back(start);
  }
  return order;
}

std::vector<bool> FactorsOncePerStage(const BlockBorders& blocks,
                                      std::span<const std::uint32_t> order) {
  const std::size_t n = blocks.borrowed.size();
  BDPGO_ASSERT(order.size() == n, "an order of every block");
  std::vector<std::size_t> turn(n);
  for (std::size_t k = 0; k < n; ++k) turn[order[k]] = k;
  std::vector<bool> once(n, true);
  for (std::uint32_t b = 0; b < n; ++b) {
    for (VertexIndex v : blocks.borrowed[b]) {
      if (turn[blocks.block_of[v]] > turn[b]) {
        once[b] = false;
        break;
      }
    }
  }
  return once;
}

}  // namespace bdpgo

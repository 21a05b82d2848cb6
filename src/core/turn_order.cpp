#include <algorithm>
#include <limits>
#include <utility>

#include <bdpgo/core/assert.hpp>
#include <bdpgo/core/turn_order.hpp>

namespace bdpgo {

std::vector<std::uint32_t> BlockTurnOrder(const BlockBorders& blocks) {
  const std::size_t n = blocks.borrowed.size();
  BDPGO_ASSERT(blocks.has_anchor.size() == n, "one anchor flag per block");
  std::vector<bool> ordered(n, false);
  std::vector<std::uint32_t> order;
  order.reserve(n);
  const auto append = [&](std::uint32_t b) {
    ordered[b] = true;
    order.push_back(b);
  };
  while (order.size() < n) {
    std::vector<std::pair<std::size_t, std::uint32_t>> bordering;  // (count, block)
    for (std::uint32_t b = 0; b < n; ++b) {
      if (ordered[b]) continue;
      std::size_t count = 0;
      for (VertexIndex v : blocks.borrowed[b]) count += ordered[blocks.block_of[v]] ? 1 : 0;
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
      if (!ordered[b] && blocks.has_anchor[b]) start = b;
    }
    for (std::uint32_t b = 0; b < n && start == kNone; ++b) {
      if (!ordered[b]) start = b;
    }
    append(start);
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

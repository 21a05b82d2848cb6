#include "sim/path_cover.hpp"

#include <utility>
#include <vector>

#include <bdpgo/core/assert.hpp>

namespace bdpgo::sim::detail {
namespace {

// Each unvisited neighbour of v, in a seeded random order. Shuffling all of them before dropping
// the visited ones keeps each seed's depth-first cover what it was before the walk existed, and
// makes both covers draw alike: a seed then gives both the same path lengths.
std::vector<VertexIndex> ShuffledUnvisitedNeighbours(const Adjacency& adjacency,
                                                     const std::vector<bool>& visited,
                                                     VertexIndex v,
                                                     Rng* rng) {
  std::vector<VertexIndex> next(adjacency.targets.begin() + adjacency.offsets[v],
                                adjacency.targets.begin() + adjacency.offsets[v + 1]);
  for (std::size_t i = next.size(); i > 1; --i) std::swap(next[i - 1], next[rng->UniformIndex(i)]);
  std::erase_if(next, [&](VertexIndex w) { return visited[w]; });
  return next;
}

// Both covers are walks from vertex 0 that step to an unvisited neighbour while there is one and,
// when stuck, jump back to the unvisited vertex they passed most recently (the first unvisited
// one of the graph once none is left behind: the next component). They differ only in the
// neighbour they step to: `pick(candidates, unvisited_degree)` gives its index among the
// shuffled candidates, each vertex's unvisited neighbours being counted in `unvisited_degree`.
template <typename Pick>
std::vector<VertexIndex> Walk(const Adjacency& adjacency, Rng* rng, Pick pick) {
  const std::size_t n = adjacency.num_vertices();
  std::vector<bool> visited(n, false);
  std::vector<std::uint32_t> unvisited_degree(n);
  for (VertexIndex v = 0; v < n; ++v)
    unvisited_degree[v] = adjacency.offsets[v + 1] - adjacency.offsets[v];
  std::vector<VertexIndex> order;
  order.reserve(n);
  std::vector<VertexIndex> passed;
  VertexIndex next = n > 0 ? 0 : kInvalidVertex;
  VertexIndex first_unvisited = 0;
  while (order.size() < n) {
    while (next == kInvalidVertex && !passed.empty()) {
      if (!visited[passed.back()]) next = passed.back();
      passed.pop_back();
    }
    if (next == kInvalidVertex) {
      while (visited[first_unvisited]) ++first_unvisited;
      next = first_unvisited;
    }
    visited[next] = true;
    order.push_back(next);
    for (std::uint32_t e = adjacency.offsets[next]; e < adjacency.offsets[next + 1]; ++e)
      --unvisited_degree[adjacency.targets[e]];
    std::vector<VertexIndex> candidates =
        ShuffledUnvisitedNeighbours(adjacency, visited, next, rng);
    if (candidates.empty()) {
      next = kInvalidVertex;
      continue;
    }
    std::swap(candidates[pick(candidates, unvisited_degree)], candidates.back());
    next = candidates.back();
    candidates.pop_back();
    passed.insert(passed.end(), candidates.begin(), candidates.end());
  }
  return order;
}

// A random neighbour, the last of the shuffled ones: the depth-first preorder.
std::size_t LastCandidate(const std::vector<VertexIndex>& candidates,
                          const std::vector<std::uint32_t>& /*unvisited_degree*/) {
  return candidates.size() - 1;
}

// The neighbour with the fewest unvisited neighbours of its own (Warnsdorff's rule), the first
// of them in the shuffled order, so ties go at random: a neighbour about to be cut off is taken
// before it is, and the walk rarely strands a vertex that a later jump has to fetch.
std::size_t FewestUnvisitedNeighbours(const std::vector<VertexIndex>& candidates,
                                      const std::vector<std::uint32_t>& unvisited_degree) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < candidates.size(); ++k) {
    if (unvisited_degree[candidates[k]] < unvisited_degree[candidates[best]]) best = k;
  }
  return best;
}

}  // namespace

std::vector<VertexIndex> PathCoverOrder(const Adjacency& adjacency, PathCover cover, Rng* rng) {
  switch (cover) {
    case PathCover::kWalk:
      return Walk(adjacency, rng, FewestUnvisitedNeighbours);
    case PathCover::kDepthFirst:
      return Walk(adjacency, rng, LastCandidate);
  }
  BDPGO_ASSERT(false, "a path cover of the enum");
  return {};
}

}  // namespace bdpgo::sim::detail

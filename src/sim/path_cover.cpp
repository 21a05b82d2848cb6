#include "sim/path_cover.hpp"

#include <utility>
#include <vector>

#include <bdpgo/core/assert.hpp>

namespace bdpgo::sim::detail {
namespace {

// Both covers are walks from vertex 0 that step to an unvisited neighbour while there is one and,
// when stuck, jump back to the unvisited vertex they passed most recently (the first unvisited
// one of the graph once none is left behind: the next component). They differ only in the
// neighbour they step to, which `choose(v)` picks among v's unvisited ones; it pushes the
// others on `passed`.
template <typename Choose>
std::vector<VertexIndex> Walk(const Adjacency& adjacency,
                              std::vector<bool>* visited,
                              Choose choose) {
  const std::size_t n = adjacency.num_vertices();
  std::vector<VertexIndex> order;
  order.reserve(n);
  std::vector<VertexIndex> passed;
  VertexIndex next = n > 0 ? 0 : kInvalidVertex;
  VertexIndex first_unvisited = 0;
  while (order.size() < n) {
    while (next == kInvalidVertex && !passed.empty()) {
      if (!(*visited)[passed.back()]) next = passed.back();
      passed.pop_back();
    }
    if (next == kInvalidVertex) {
      while ((*visited)[first_unvisited]) ++first_unvisited;
      next = first_unvisited;
    }
    (*visited)[next] = true;
    order.push_back(next);
    next = choose(next, &passed);
  }
  return order;
}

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

// A random neighbour: the depth-first preorder with neighbours in a seeded random order.
std::vector<VertexIndex> DepthFirstOrder(const Adjacency& adjacency, Rng* rng) {
  std::vector<bool> visited(adjacency.num_vertices(), false);
  return Walk(adjacency, &visited, [&](VertexIndex v, std::vector<VertexIndex>* passed) {
    std::vector<VertexIndex> next = ShuffledUnvisitedNeighbours(adjacency, visited, v, rng);
    if (next.empty()) return kInvalidVertex;
    const VertexIndex step = next.back();
    next.pop_back();
    passed->insert(passed->end(), next.begin(), next.end());
    return step;
  });
}

// The neighbour with the fewest unvisited neighbours of its own (Warnsdorff's rule), ties at
// random: a neighbour about to be cut off is taken before it is, so the walk rarely strands a
// vertex that a later jump has to fetch.
std::vector<VertexIndex> WarnsdorffOrder(const Adjacency& adjacency, Rng* rng) {
  const std::size_t n = adjacency.num_vertices();
  std::vector<bool> visited(n, false);
  std::vector<std::uint32_t> unvisited_degree(n);
  for (VertexIndex v = 0; v < n; ++v)
    unvisited_degree[v] = adjacency.offsets[v + 1] - adjacency.offsets[v];
  return Walk(adjacency, &visited, [&](VertexIndex v, std::vector<VertexIndex>* passed) {
    for (std::uint32_t e = adjacency.offsets[v]; e < adjacency.offsets[v + 1]; ++e)
      --unvisited_degree[adjacency.targets[e]];
    std::vector<VertexIndex> next = ShuffledUnvisitedNeighbours(adjacency, visited, v, rng);
    if (next.empty()) return kInvalidVertex;
    std::size_t best = 0;
    for (std::size_t k = 1; k < next.size(); ++k) {
      if (unvisited_degree[next[k]] < unvisited_degree[next[best]]) best = k;
    }
    std::swap(next[best], next.back());
    const VertexIndex step = next.back();
    next.pop_back();
    passed->insert(passed->end(), next.begin(), next.end());
    return step;
  });
}

}  // namespace

std::vector<VertexIndex> PathCoverOrder(const Adjacency& adjacency, PathCover cover, Rng* rng) {
  switch (cover) {
    case PathCover::kWalk:
      return WarnsdorffOrder(adjacency, rng);
    case PathCover::kDepthFirst:
      return DepthFirstOrder(adjacency, rng);
  }
  BDPGO_ASSERT(false, "a path cover of the enum");
  return {};
}

}  // namespace bdpgo::sim::detail

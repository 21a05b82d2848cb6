// Private to solver: disjoint sets over 0 .. n − 1 (roots linked, paths halved), for the
// connected components of a robot's own poses without building an adjacency list per pose.
#pragma once

#include <cstddef>
#include <numeric>
#include <vector>

namespace bdpgo::solver::detail {

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  std::size_t Find(std::size_t a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  void Join(std::size_t a, std::size_t b) { parent_[Find(a)] = Find(b); }

 private:
  std::vector<std::size_t> parent_;
};

}  // namespace bdpgo::solver::detail

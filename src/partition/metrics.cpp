#include <algorithm>
#include <limits>

#include <bdpgo/partition/metrics.hpp>
#include <bdpgo/partition/work.hpp>

namespace bdpgo::partition {
namespace {

double WorkImbalance(const Adjacency& adjacency,
                     const Partition& partition,
                     std::uint32_t work_per_pose) {
  const std::vector<double> work =
      PartWork(WorkWeights(adjacency, work_per_pose), partition.labels(), partition.num_parts());
  double heaviest = 0.0;
  double lightest = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < work.size(); ++p) {
    if (partition.sizes()[p] == 0) continue;
    heaviest = std::max(heaviest, work[p]);
    lightest = std::min(lightest, work[p]);
  }
  return heaviest == 0.0 ? 0.0 : heaviest / lightest;
}

}  // namespace

PartitionMetrics ComputeMetrics(const Adjacency& adjacency,
                                const Partition& partition,
                                std::uint32_t work_per_pose) {
  const std::size_t n = adjacency.num_vertices();
  BDPGO_ASSERT(partition.num_vertices() == n, "one label per vertex");
  PartitionMetrics m;
  m.vertices = n;
  m.smallest_part = std::numeric_limits<std::size_t>::max();
  for (std::size_t size : partition.sizes()) {
    if (size == 0) continue;
    ++m.parts_in_use;
    m.largest_part = std::max(m.largest_part, size);
    m.smallest_part = std::min(m.smallest_part, size);
  }
  if (m.parts_in_use == 0) m.smallest_part = 0;
  m.imbalance = m.parts_in_use == 0 ? 0.0 : static_cast<double>(m.largest_part) / m.smallest_part;
  m.work_imbalance = WorkImbalance(adjacency, partition, work_per_pose);

  std::vector<PartId> foreign;  // D(v), reused
  for (VertexIndex v = 0; v < n; ++v) {
    const PartId own = partition.part(v);
    if (own == kNoPart) continue;
    foreign.clear();
    for (std::uint32_t k = adjacency.offsets[v]; k < adjacency.offsets[v + 1]; ++k) {
      const VertexIndex w = adjacency.targets[k];
      const PartId other = partition.part(w);
      if (other == kNoPart || other == own) continue;
      if (v < w) ++m.cut_pairs;
      if (std::find(foreign.begin(), foreign.end(), other) == foreign.end())
        foreign.push_back(other);
    }
    m.communication_volume += foreign.size();
  }
  if (n > 0) {
    m.cut = static_cast<double>(m.cut_pairs) / static_cast<double>(n);
    m.volume = static_cast<double>(m.communication_volume) / static_cast<double>(n);
  }
  return m;
}

}  // namespace bdpgo::partition

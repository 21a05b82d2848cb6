#include <cmath>

#include <bdpgo/partition/metrics.hpp>

#include "partition/backend.hpp"

namespace bdpgo::partition::detail {

std::vector<PartId> SanitizeLabels(std::span<const PartId> labels, std::size_t num_parts) {
  std::vector<PartId> clean(labels.begin(), labels.end());
  for (PartId& p : clean) {
    if (p >= num_parts) p = kNoPart;
  }
  return clean;
}

bool IsAcceptable(std::span<const PartId> labels, std::size_t num_parts, double tolerance) {
  std::vector<std::size_t> sizes(num_parts, 0);
  for (PartId p : labels) {
    if (p >= num_parts) return false;
    ++sizes[p];
  }
  const double average = static_cast<double>(labels.size()) / static_cast<double>(num_parts);
  const auto limit = static_cast<std::size_t>(std::ceil((1.0 + tolerance) * average - 1e-9));
  for (std::size_t size : sizes) {
    if (size == 0 || size > limit) return false;
  }
  return true;
}

LabelCosts EvaluateLabels(const Adjacency& graph,
                          std::span<const PartId> old_labels,
                          std::span<const PartId> labels,
                          std::size_t num_parts) {
  const Partition partition(num_parts, std::vector<PartId>(labels.begin(), labels.end()));
  const Partition before(num_parts, std::vector<PartId>(old_labels.begin(), old_labels.end()));
  return {ComputeMetrics(graph, partition).cut_pairs, partition.CountMigrations(before)};
}

}  // namespace bdpgo::partition::detail

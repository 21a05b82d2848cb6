#include <algorithm>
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

namespace {

bool WorkIsBalanced(std::span<const PartId> labels,
                    std::size_t num_parts,
                    double tolerance,
                    std::span<const std::uint32_t> work) {
  std::vector<double> part_work(num_parts, 0.0);
  double total = 0.0;
  std::uint32_t heaviest = 0;
  for (std::size_t v = 0; v < labels.size(); ++v) {
    part_work[labels[v]] += work[v];
    total += work[v];
    heaviest = std::max(heaviest, work[v]);
  }
  const double mean = total / static_cast<double>(num_parts);
  const double limit = std::max((1.0 + tolerance) * mean, mean + heaviest);
  return *std::max_element(part_work.begin(), part_work.end()) <= limit;
}

}  // namespace

bool IsAcceptable(std::span<const PartId> labels,
                  std::size_t num_parts,
                  const RepartitionOptions& options,
                  std::span<const std::uint32_t> work) {
  BDPGO_ASSERT(work.empty() || work.size() == labels.size(), "one work weight per vertex");
  std::vector<std::size_t> sizes(num_parts, 0);
  for (PartId p : labels) {
    if (p >= num_parts) return false;
    ++sizes[p];
  }
  const double average = static_cast<double>(labels.size()) / static_cast<double>(num_parts);
  const auto limit =
      static_cast<std::size_t>(std::ceil((1.0 + options.imbalance_tolerance) * average - 1e-9));
  for (std::size_t size : sizes) {
    if (size == 0 || size > limit) return false;
  }
  return work.empty() || WorkIsBalanced(labels, num_parts, options.work_tolerance, work);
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

#include <algorithm>
#include <cmath>
#include <numeric>

#include <bdpgo/partition/metrics.hpp>
#include <bdpgo/partition/work.hpp>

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
  const std::vector<double> parts = PartWork(work, labels, num_parts);
  const double total = std::accumulate(parts.begin(), parts.end(), 0.0);
  const double heaviest_pose = *std::max_element(work.begin(), work.end());
  const double mean = total / static_cast<double>(num_parts);
  const double limit = std::max((1.0 + tolerance) * mean, mean + heaviest_pose);
  return *std::max_element(parts.begin(), parts.end()) <= limit;
}

}  // namespace

bool IsAcceptable(std::span<const PartId> labels,
                  std::size_t num_parts,
                  const BalanceTarget& target) {
  const std::span<const std::uint32_t> work = target.work;
  BDPGO_ASSERT(work.empty() || work.size() == labels.size(), "one work weight per vertex");
  std::vector<std::size_t> sizes(num_parts, 0);
  for (PartId p : labels) {
    if (p >= num_parts) return false;
    ++sizes[p];
  }
  const double average = static_cast<double>(labels.size()) / static_cast<double>(num_parts);
  const auto limit =
      static_cast<std::size_t>(std::ceil((1.0 + target.count_tolerance) * average - 1e-9));
  for (std::size_t size : sizes) {
    if (size == 0 || size > limit) return false;
  }
  return work.empty() || WorkIsBalanced(labels, num_parts, target.work_tolerance, work);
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

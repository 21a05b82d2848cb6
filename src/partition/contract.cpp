#include <cmath>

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

std::size_t CountMigrated(std::span<const PartId> old_labels, std::span<const PartId> labels) {
  std::size_t moved = 0;
  for (std::size_t v = 0; v < labels.size(); ++v) {
    if (old_labels[v] != kNoPart && old_labels[v] != labels[v]) ++moved;
  }
  return moved;
}

std::size_t CountCutPairs(const Adjacency& graph, std::span<const PartId> labels) {
  std::size_t cut = 0;
  for (VertexIndex v = 0; v < labels.size(); ++v) {
    for (std::uint32_t k = graph.offsets[v]; k < graph.offsets[v + 1]; ++k) {
      const VertexIndex w = graph.targets[k];
      if (v < w && labels[v] != labels[w]) ++cut;
    }
  }
  return cut;
}

}  // namespace bdpgo::partition::detail

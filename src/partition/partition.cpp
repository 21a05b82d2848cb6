#include <bdpgo/partition/partition.hpp>

namespace bdpgo::partition {

Partition::Partition(std::size_t num_parts, std::size_t num_vertices)
    : labels_(num_vertices, kNoPart), sizes_(num_parts, 0) {}

Partition::Partition(std::size_t num_parts, std::vector<PartId> labels)
    : labels_(std::move(labels)), sizes_(num_parts, 0) {
  for (PartId p : labels_) {
    if (p == kNoPart) continue;
    BDPGO_ASSERT(p < num_parts, "part label out of range");
    ++sizes_[p];
  }
}

PartId Partition::part(VertexIndex v) const {
  BDPGO_ASSERT(v < labels_.size(), "vertex out of range");
  return labels_[v];
}

std::size_t Partition::size(PartId p) const {
  BDPGO_ASSERT(p < sizes_.size(), "part out of range");
  return sizes_[p];
}

void Partition::AddVertex() { labels_.push_back(kNoPart); }

void Partition::Assign(VertexIndex v, PartId p) {
  BDPGO_ASSERT(v < labels_.size(), "vertex out of range");
  BDPGO_ASSERT(p == kNoPart || p < sizes_.size(), "part out of range");
  if (labels_[v] != kNoPart) --sizes_[labels_[v]];
  labels_[v] = p;
  if (p != kNoPart) ++sizes_[p];
}

std::size_t Partition::CountMigrations(const Partition& before) const {
  BDPGO_ASSERT(before.num_vertices() <= num_vertices(), "the earlier partition has more vertices");
  std::size_t moved = 0;
  for (std::size_t v = 0; v < before.num_vertices(); ++v) {
    if (before.labels_[v] != kNoPart && before.labels_[v] != labels_[v]) ++moved;
  }
  return moved;
}

}  // namespace bdpgo::partition

// A partition of a pose graph's vertices into the sub-problems of the robots. Part labels are
// robot ids, so a part keeps its owner across repartitions.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <bdpgo/core/types.hpp>

namespace bdpgo::partition {

using PartId = std::uint32_t;
inline constexpr PartId kNoPart = std::numeric_limits<PartId>::max();

class Partition {
 public:
  Partition() = default;
  // `num_parts` parts, `num_vertices` vertices, all unassigned.
  Partition(std::size_t num_parts, std::size_t num_vertices);
  // From one label per vertex; every label must be < num_parts or kNoPart.
  Partition(std::size_t num_parts, std::vector<PartId> labels);

  [[nodiscard]] std::size_t num_parts() const { return sizes_.size(); }
  [[nodiscard]] std::size_t num_vertices() const { return labels_.size(); }
  [[nodiscard]] PartId part(VertexIndex v) const;
  [[nodiscard]] std::size_t size(PartId p) const;
  [[nodiscard]] std::span<const PartId> labels() const { return labels_; }
  [[nodiscard]] std::span<const std::size_t> sizes() const { return sizes_; }

  // Appends an unassigned vertex (the graph grew by one keyframe).
  void AddVertex();
  // Moves v to part p (kNoPart: unassigns it).
  void Assign(VertexIndex v, PartId p);

  // Vertices whose label differs between two partitions of the same vertex set.
  [[nodiscard]] std::size_t CountMigrations(const Partition& before) const;

 private:
  std::vector<PartId> labels_;
  std::vector<std::size_t> sizes_;
};

}  // namespace bdpgo::partition

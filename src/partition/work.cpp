#include <bdpgo/core/enum_names.hpp>
#include <bdpgo/partition/work.hpp>

namespace bdpgo::partition {
namespace {

constexpr EnumNames<WorkModel, 2> kWorkModelNames = {{
    {WorkModel::kAsapp, "asapp"},
    {WorkModel::kDgs, "dgs"},
}};

}  // namespace

const char* ToString(WorkModel model) { return NameOf(kWorkModelNames, model); }

std::vector<std::uint32_t> WorkWeights(const Adjacency& graph, std::uint32_t per_pose) {
  const std::size_t n = graph.num_vertices();
  std::vector<std::uint32_t> work(n);
  for (std::size_t v = 0; v < n; ++v)
    work[v] = VertexWork(graph.offsets[v + 1] - graph.offsets[v], per_pose);
  return work;
}

std::vector<double> PartWork(std::span<const std::uint32_t> work,
                             std::span<const PartId> labels,
                             std::size_t num_parts) {
  BDPGO_ASSERT(work.size() == labels.size(), "one work weight per label");
  std::vector<double> parts(num_parts, 0.0);
  for (std::size_t v = 0; v < labels.size(); ++v) {
    if (labels[v] != kNoPart) parts[labels[v]] += work[v];
  }
  return parts;
}

}  // namespace bdpgo::partition

#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include <fmt/format.h>

#include <bdpgo/partition/fennel.hpp>

namespace bdpgo::partition {
namespace {

// ⌈ν·vertices/k⌉, at least 1. The tolerance keeps 1.1·200/10 = 22.000000000000004 from rounding
// up to 23.
std::size_t LoadLimit(double nu, double vertices, std::size_t num_parts) {
  const double cap = std::ceil(nu * vertices / static_cast<double>(num_parts) - 1e-9);
  return std::max<std::size_t>(1, static_cast<std::size_t>(cap));
}

}  // namespace

Status FennelOptions::Validate() const {
  if (!(gamma > 1.0) || !std::isfinite(gamma)) {
    return Status::InvalidArgument(fmt::format("fennel gamma = {:g} must be > 1", gamma));
  }
  if (!(nu >= 1.0) || !std::isfinite(nu)) {
    return Status::InvalidArgument(fmt::format("fennel nu = {:g} must be >= 1", nu));
  }
  if (!(max_imbalance == 0.0 || (max_imbalance >= 1.0 && std::isfinite(max_imbalance)))) {
    return Status::InvalidArgument(
        fmt::format("fennel max_imbalance = {:g} must be 0 (off) or >= 1", max_imbalance));
  }
  if (!(max_work_imbalance == 0.0 ||
        (max_work_imbalance >= 1.0 && std::isfinite(max_work_imbalance)))) {
    return Status::InvalidArgument(fmt::format(
        "fennel max_work_imbalance = {:g} must be 0 (off) or >= 1", max_work_imbalance));
  }
  return Status::Ok();
}

Fennel::Fennel(std::size_t num_parts, const FennelOptions& options)
    : num_parts_(num_parts), options_(options) {
  BDPGO_ASSERT(num_parts > 0, "FENNEL needs at least one part");
  BDPGO_ASSERT(options.Validate().ok(), "validate FennelOptions first");
}

void Fennel::SetExpectedSize(double vertices, double edges) {
  BDPGO_ASSERT(vertices >= 1.0 && edges >= 0.0, "expected sizes out of range");
  expected_vertices_ = vertices;
  expected_edges_ = edges;
}

void Fennel::UpdateParameters(std::size_t vertices, std::size_t edges, std::size_t dn) {
  const double next = static_cast<double>(vertices + dn);
  const double density =
      vertices == 0 ? 0.0 : static_cast<double>(edges) / static_cast<double>(vertices);
  SetExpectedSize(std::max(next, 1.0), next * density);
}

double Fennel::alpha() const {
  const double k = static_cast<double>(num_parts_);
  return expected_edges_ * std::pow(k, options_.gamma - 1.0) /
         std::pow(expected_vertices_, options_.gamma);
}

std::size_t Fennel::capacity() const {
  return LoadLimit(options_.nu, expected_vertices_, num_parts_);
}

std::vector<bool> Fennel::FullParts(std::span<const std::size_t> sizes,
                                    const std::vector<bool>& eligible,
                                    const PlacementWork& work) const {
  const double placed =
      static_cast<double>(std::accumulate(sizes.begin(), sizes.end(), std::size_t{0}));
  const std::size_t cap = options_.capacity_from_current_size
                              ? LoadLimit(options_.nu, placed + 1.0, num_parts_)
                              : capacity();
  std::size_t smallest_size = std::numeric_limits<std::size_t>::max();
  for (PartId p = 0; p < num_parts_; ++p) {
    if (eligible.empty() || eligible[p]) smallest_size = std::min(smallest_size, sizes[p]);
  }
  const bool cap_work = options_.max_work_imbalance > 0.0 && !work.parts.empty();
  const double work_cap =
      cap_work ? options_.max_work_imbalance *
                     (std::accumulate(work.parts.begin(), work.parts.end(), 0.0) + work.vertex) /
                     static_cast<double>(num_parts_)
               : 0.0;
  std::vector<bool> full(num_parts_, false);
  for (PartId p = 0; p < num_parts_; ++p) {
    full[p] = sizes[p] >= cap || (cap_work && work.parts[p] + work.vertex > work_cap) ||
              (options_.max_imbalance > 0.0 &&
               static_cast<double>(sizes[p] + 1) >
                   options_.max_imbalance * static_cast<double>(smallest_size));
  }
  return full;
}

PartId Fennel::Choose(std::span<const PartId> neighbour_parts,
                      std::span<const std::size_t> sizes,
                      const std::vector<bool>& eligible,
                      const PlacementWork& work) const {
  BDPGO_ASSERT(sizes.size() == num_parts_, "one size per part");
  BDPGO_ASSERT(work.parts.empty() || work.parts.size() == num_parts_, "one work per part");
  BDPGO_ASSERT(eligible.empty() || eligible.size() == num_parts_, "one eligibility flag per part");
  std::vector<std::size_t> neighbours_in(num_parts_, 0);
  for (PartId p : neighbour_parts) {
    if (p != kNoPart && p < num_parts_) ++neighbours_in[p];
  }
  const double a = alpha();
  const std::vector<bool> full = FullParts(sizes, eligible, work);
  PartId best = kNoPart;
  double best_score = 0.0;
  PartId smallest = kNoPart;  // the fallback when every eligible part is full
  // Ties: smaller part first, then lower label (the loop's order).
  const auto better = [&](PartId p, double score, PartId current, double current_score) {
    if (current == kNoPart) return true;
    if (score != current_score) return score > current_score;
    return sizes[p] < sizes[current];
  };
  for (PartId p = 0; p < num_parts_; ++p) {
    if (!eligible.empty() && !eligible[p]) continue;
    if (smallest == kNoPart || sizes[p] < sizes[smallest]) smallest = p;
    if (full[p]) continue;
    const double penalty =
        a * options_.gamma * std::pow(static_cast<double>(sizes[p]), options_.gamma - 1.0);
    const double score = static_cast<double>(neighbours_in[p]) - penalty;
    if (better(p, score, best, best_score)) {
      best = p;
      best_score = score;
    }
  }
  return best != kNoPart ? best : smallest;
}

}  // namespace bdpgo::partition

// METIS k-way from scratch, then the new labels are matched to the old ones so that most vertices
// stay in place (the scratch-remap half of URA).
#include <algorithm>
#include <cmath>
#include <metis.h>
#include <numeric>

#include "partition/backend.hpp"

namespace bdpgo::partition::detail {
namespace {

// Greedy matching on the k×k overlap (new label, old label), largest overlaps first; new labels
// left without a partner take the remaining old labels in order.
std::vector<PartId> MatchToOldLabels(std::span<const PartId> fresh,
                                     std::span<const PartId> old_labels,
                                     std::size_t num_parts) {
  std::vector<std::size_t> overlap(num_parts * num_parts, 0);
  for (std::size_t v = 0; v < fresh.size(); ++v) {
    if (old_labels[v] != kNoPart) ++overlap[fresh[v] * num_parts + old_labels[v]];
  }
  std::vector<std::size_t> cells(overlap.size());
  for (std::size_t c = 0; c < cells.size(); ++c) cells[c] = c;
  std::stable_sort(cells.begin(), cells.end(), [&](std::size_t a, std::size_t b) {
    return overlap[a] > overlap[b];
  });
  std::vector<PartId> to_old(num_parts, kNoPart);
  std::vector<bool> old_taken(num_parts, false);
  for (std::size_t c : cells) {
    const std::size_t fresh_label = c / num_parts;
    const std::size_t old_label = c % num_parts;
    if (overlap[c] == 0) break;
    if (to_old[fresh_label] != kNoPart || old_taken[old_label]) continue;
    to_old[fresh_label] = static_cast<PartId>(old_label);
    old_taken[old_label] = true;
  }
  PartId next_free = 0;
  for (PartId& target : to_old) {
    if (target != kNoPart) continue;
    while (old_taken[next_free]) ++next_free;
    target = next_free;
    old_taken[next_free] = true;
  }
  std::vector<PartId> labels(fresh.size());
  for (std::size_t v = 0; v < fresh.size(); ++v) labels[v] = to_old[fresh[v]];
  return labels;
}

// METIS 5.1 thrashes when its tolerance is finer than one vertex, as when 1.03·n/k < ⌈n/k⌉ on
// small graphs; widen its own tolerances there (the caller checks the result against its own).
double CountTolerance(std::size_t n, std::size_t num_parts, double tolerance) {
  const double average = static_cast<double>(n) / static_cast<double>(num_parts);
  const double granularity = std::ceil(average) / average - 1.0;
  return std::max(tolerance, granularity + 0.01);
}

double WorkTolerance(std::span<const std::uint32_t> work, std::size_t num_parts, double tolerance) {
  const double mean = static_cast<double>(std::accumulate(work.begin(), work.end(), 0ULL)) /
                      static_cast<double>(num_parts);
  const double heaviest = *std::max_element(work.begin(), work.end());
  return std::max(tolerance, heaviest / mean + 0.01);
}

class MetisBackend final : public Backend {
 public:
  explicit MetisBackend(const RepartitionOptions& options) : options_(options) {}

  [[nodiscard]] const char* name() const override { return "metis"; }

  std::optional<std::vector<PartId>> Compute(const Adjacency& graph,
                                             std::span<const PartId> old_labels,
                                             std::size_t num_parts,
                                             const BalanceTarget& target) override {
    const std::span<const std::uint32_t> work = target.work;
    idx_t n = static_cast<idx_t>(graph.num_vertices());
    // With work, its constraint; the count's before it unless only checked afterwards.
    const bool count_constraint = work.empty() || target.aim_at_count;
    idx_t constraints = (count_constraint ? 1 : 0) + (work.empty() ? 0 : 1);
    std::vector<idx_t> weights;
    for (std::uint32_t w : work) {
      if (count_constraint) weights.push_back(1);
      weights.push_back(static_cast<idx_t>(w));
    }
    idx_t parts = static_cast<idx_t>(num_parts);
    std::vector<idx_t> xadj(graph.offsets.begin(), graph.offsets.end());
    std::vector<idx_t> adjacency(graph.targets.begin(), graph.targets.end());
    std::vector<idx_t> result(static_cast<std::size_t>(n), 0);
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_NUMBERING] = 0;
    options[METIS_OPTION_SEED] = static_cast<idx_t>(options_.seed);
    std::vector<double> tolerances;
    if (count_constraint) {
      tolerances.push_back(CountTolerance(graph.num_vertices(), num_parts, target.count_tolerance));
    }
    if (!work.empty()) tolerances.push_back(WorkTolerance(work, num_parts, target.work_tolerance));
    options[METIS_OPTION_UFACTOR] = static_cast<idx_t>(1000.0 * tolerances.front());
    std::vector<real_t> imbalances;
    for (double t : tolerances) imbalances.push_back(static_cast<real_t>(1.0 + t));
    idx_t cut = 0;
    const int status = METIS_PartGraphKway(&n,
                                           &constraints,
                                           xadj.data(),
                                           adjacency.data(),
                                           weights.empty() ? nullptr : weights.data(),
                                           nullptr,
                                           nullptr,
                                           &parts,
                                           nullptr,
                                           weights.empty() ? nullptr : imbalances.data(),
                                           options,
                                           &cut,
                                           result.data());
    if (status != METIS_OK) return std::nullopt;
    std::vector<PartId> fresh(result.begin(), result.end());
    return MatchToOldLabels(fresh, old_labels, num_parts);
  }

 private:
  RepartitionOptions options_;
};

}  // namespace

std::unique_ptr<Backend> CreateMetisBackend(const RepartitionOptions& options) {
  return std::make_unique<MetisBackend>(options);
}

}  // namespace bdpgo::partition::detail

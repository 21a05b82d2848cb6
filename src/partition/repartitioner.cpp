#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <bdpgo/core/enum_names.hpp>
#include <bdpgo/partition/repartitioner.hpp>
#include <bdpgo/partition/work.hpp>

#include "partition/backend.hpp"

namespace bdpgo::partition {
namespace {

constexpr EnumNames<RepartitionBackend, 3> kBackendNames = {{
    {RepartitionBackend::kScotch, "scotch"},
    {RepartitionBackend::kMetis, "metis"},
    {RepartitionBackend::kUraPick, "ura-pick"},
}};

constexpr EnumNames<PartSize, 2> kPartSizeNames = {{
    {PartSize::kPoses, "poses"},
    {PartSize::kWork, "work"},
}};

// The balance the options ask of a repartition of `graph`; `work` holds its vertices' work when
// the options balance it, in either role.
detail::BalanceTarget OptionsTarget(const RepartitionOptions& options,
                                    std::span<const std::uint32_t> work) {
  if (options.part_size == PartSize::kWork) {
    return {.work = work,
            .count_tolerance = kWorkSizedCountTolerance,
            .work_tolerance = options.imbalance_tolerance,
            .aim_at_count = false};
  }
  return {.work = work,
          .count_tolerance = options.imbalance_tolerance,
          .work_tolerance = options.work_tolerance};
}

// n ≤ k: one vertex per part, keeping each vertex's old part when no other vertex claimed it.
std::vector<PartId> OneVertexPerPart(std::span<const PartId> old_labels, std::size_t num_parts) {
  std::vector<PartId> labels(old_labels.size(), kNoPart);
  std::vector<bool> used(num_parts, false);
  for (std::size_t v = 0; v < labels.size(); ++v) {
    const PartId p = old_labels[v];
    if (p != kNoPart && !used[p]) {
      labels[v] = p;
      used[p] = true;
    }
  }
  PartId next = 0;
  for (PartId& label : labels) {
    if (label != kNoPart) continue;
    while (used[next]) ++next;
    label = next;
    used[next] = true;
  }
  return labels;
}

// The last resort: the old labels, with unlabelled vertices given to the smallest parts.
std::vector<PartId> KeepOldLabels(std::span<const PartId> old_labels, std::size_t num_parts) {
  std::vector<PartId> labels(old_labels.begin(), old_labels.end());
  std::vector<std::size_t> sizes(num_parts, 0);
  for (PartId p : labels) {
    if (p != kNoPart) ++sizes[p];
  }
  for (PartId& label : labels) {
    if (label != kNoPart) continue;
    label = static_cast<PartId>(std::min_element(sizes.begin(), sizes.end()) - sizes.begin());
    ++sizes[label];
  }
  return labels;
}

class CheckedRepartitioner final : public Repartitioner {
 public:
  CheckedRepartitioner(const RepartitionOptions& options, std::unique_ptr<detail::Backend> primary)
      : options_(options),
        primary_(std::move(primary)),
        fallback_(detail::CreateMetisBackend(options)) {}

  [[nodiscard]] const char* name() const override { return primary_->name(); }

  RepartitionResult Repartition(const Adjacency& graph,
                                std::span<const PartId> old_labels,
                                std::size_t num_parts) override {
    const bool weigh_work = options_.part_size == PartSize::kWork || options_.work_tolerance > 0.0;
    const std::vector<std::uint32_t> work =
        weigh_work ? WorkWeights(graph, options_.PoseWork()) : std::vector<std::uint32_t>{};
    const detail::BalanceTarget target = OptionsTarget(options_, work);
    std::optional<RepartitionResult> result = Checked(graph, old_labels, num_parts, target);
    if (!result) {
      const std::vector<PartId> old = detail::SanitizeLabels(old_labels, num_parts);
      result.emplace();
      result->labels = KeepOldLabels(old, num_parts);
      result->backend = "kept";
      Evaluate(graph, old, num_parts, &*result);
    }
    return *std::move(result);
  }

  std::optional<RepartitionResult> Repartition(const Adjacency& graph,
                                               std::span<const PartId> old_labels,
                                               std::size_t num_parts,
                                               const WeightedBalance& balance) override {
    BDPGO_ASSERT(balance.weights.size() == graph.num_vertices(), "one weight per vertex");
    BDPGO_ASSERT(balance.tolerance >= 0.0 && balance.tolerance <= 1.0 &&
                     balance.count_tolerance >= 0.0 && balance.count_tolerance <= 1.0,
                 "balance tolerances in [0, 1]");
    return Checked(graph,
                   old_labels,
                   num_parts,
                   {balance.weights, balance.count_tolerance, balance.tolerance});
  }

 private:
  // The first backend's labels that meet `target` (or the trivial ones of k = 1 and n ≤ k),
  // with their costs; nullopt when none does.
  std::optional<RepartitionResult> Checked(const Adjacency& graph,
                                           std::span<const PartId> old_labels,
                                           std::size_t num_parts,
                                           const detail::BalanceTarget& target) {
    BDPGO_ASSERT(num_parts >= 1, "at least one part");
    const std::size_t n = graph.num_vertices();
    BDPGO_ASSERT(old_labels.size() == n, "one old label per vertex");
    const std::vector<PartId> old = detail::SanitizeLabels(old_labels, num_parts);
    RepartitionResult result;
    if (num_parts == 1 || n <= num_parts) {
      result.labels = num_parts == 1 ? std::vector<PartId>(n, 0) : OneVertexPerPart(old, num_parts);
      result.backend = "trivial";
    } else if (!Solve(graph, old, num_parts, target, &result)) {
      return std::nullopt;
    }
    Evaluate(graph, old, num_parts, &result);
    return result;
  }

  // The primary backend, then METIS: true with the first labels that meet `target` in *result.
  bool Solve(const Adjacency& graph,
             const std::vector<PartId>& old,
             std::size_t num_parts,
             const detail::BalanceTarget& target,
             RepartitionResult* result) {
    for (detail::Backend* backend : {primary_.get(), fallback_.get()}) {
      std::optional<std::vector<PartId>> labels = backend->Compute(graph, old, num_parts, target);
      if (labels && detail::IsAcceptable(*labels, num_parts, target)) {
        result->labels = std::move(*labels);
        result->backend = backend->name();
        return true;
      }
    }
    return false;
  }

  // The result's migrations against `old` (sanitized labels) and its cut.
  static void Evaluate(const Adjacency& graph,
                       std::span<const PartId> old,
                       std::size_t num_parts,
                       RepartitionResult* result) {
    const detail::LabelCosts costs = detail::EvaluateLabels(graph, old, result->labels, num_parts);
    result->migrated = costs.migrated;
    result->cut_pairs = costs.cut_pairs;
  }

  RepartitionOptions options_;
  std::unique_ptr<detail::Backend> primary_;
  std::unique_ptr<detail::Backend> fallback_;
};

}  // namespace

const char* ToString(RepartitionBackend backend) { return NameOf(kBackendNames, backend); }
bool FromString(std::string_view name, RepartitionBackend* backend) {
  return ValueOf(kBackendNames, name, backend);
}
std::vector<std::string> RepartitionBackendNames() { return AllNames(kBackendNames); }

const char* ToString(PartSize size) { return NameOf(kPartSizeNames, size); }
bool FromString(std::string_view name, PartSize* size) {
  return ValueOf(kPartSizeNames, name, size);
}
std::vector<std::string> PartSizeNames() { return AllNames(kPartSizeNames); }

Status RepartitionOptions::Validate() const {
  if (!(imbalance_tolerance >= 0.0 && imbalance_tolerance <= 1.0)) {
    return Status::InvalidArgument(
        fmt::format("imbalance_tolerance = {:g} must be in [0, 1]", imbalance_tolerance));
  }
  if (!(work_tolerance >= 0.0 && work_tolerance <= 1.0)) {
    return Status::InvalidArgument(
        fmt::format("work_tolerance = {:g} must be in [0, 1]", work_tolerance));
  }
  if (part_size == PartSize::kWork && work_tolerance != 0.0) {
    return Status::InvalidArgument(fmt::format(
        "work_tolerance = {:g} adds the work to a pose-count balance; with part_size work, "
        "imbalance_tolerance bounds the work",
        work_tolerance));
  }
  if (dimension != 2 && dimension != 3)
    return Status::InvalidArgument(fmt::format("dimension = {} must be 2 or 3", dimension));
  if (!(migration_cost >= 0.01) || !std::isfinite(migration_cost)) {
    return Status::InvalidArgument(fmt::format(
        "migration_cost = {:g} must be >= 0.01 (Scotch rounds it to hundredths)", migration_cost));
  }
  return Status::Ok();
}

std::unique_ptr<Repartitioner> CreateRepartitioner(const RepartitionOptions& options) {
  BDPGO_ASSERT(options.Validate().ok(), "validate RepartitionOptions first");
  switch (options.backend) {
    case RepartitionBackend::kScotch:
      return std::make_unique<CheckedRepartitioner>(options, detail::CreateScotchBackend(options));
    case RepartitionBackend::kMetis:
      return std::make_unique<CheckedRepartitioner>(options, detail::CreateMetisBackend(options));
    case RepartitionBackend::kUraPick:
      return std::make_unique<CheckedRepartitioner>(options, detail::CreateUraPickBackend(options));
  }
  return nullptr;
}

}  // namespace bdpgo::partition

// Private to partition: the repartitioning libraries behind Repartitioner, and the contract
// checks every result passes before it is used.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <bdpgo/partition/repartitioner.hpp>

namespace bdpgo::partition::detail {

// What one repartition must balance: the vertex count of every part within count_tolerance of
// n/k, and with `work` (one weight per vertex, else empty) every part's work within
// work_tolerance of the mean as well. Without aim_at_count the backends balance the work alone
// and the count is only checked: a loose bound, not a second constraint to meet (METIS's
// two-constraint k-way cuts 25–45 % more edges and runs 8× slower).
struct BalanceTarget {
  std::span<const std::uint32_t> work;
  double count_tolerance = 0.03;
  double work_tolerance = 0.0;
  bool aim_at_count = true;
};

// A library call. Inputs satisfy the contract: n > k ≥ 2, old labels < k or kNoPart. Returns
// nullopt when the library fails; the labels it returns are checked by the caller.
class Backend {
 public:
  virtual ~Backend() = default;
  [[nodiscard]] virtual const char* name() const = 0;
  virtual std::optional<std::vector<PartId>> Compute(const Adjacency& graph,
                                                     std::span<const PartId> old_labels,
                                                     std::size_t num_parts,
                                                     const BalanceTarget& target) = 0;
};

std::unique_ptr<Backend> CreateScotchBackend(const RepartitionOptions& options);
std::unique_ptr<Backend> CreateMetisBackend(const RepartitionOptions& options);
// Runs both candidates and keeps the acceptable one with the lower cut + em·migrated.
std::unique_ptr<Backend> CreateUraPickBackend(const RepartitionOptions& options);

// Old labels with everything ≥ k mapped to kNoPart.
std::vector<PartId> SanitizeLabels(std::span<const PartId> labels, std::size_t num_parts);

// labels < k, no part above ⌈(1 + count_tolerance)·n/k⌉, no empty part (n ≥ k here), and with
// work, no part's work above (1 + work_tolerance) times the mean, or the mean plus the heaviest
// pose where one pose outweighs that margin (a small graph).
bool IsAcceptable(std::span<const PartId> labels,
                  std::size_t num_parts,
                  const BalanceTarget& target);

// Cut pairs and migrations of `labels` against `old_labels`, by the definitions of metrics.hpp
// and Partition::CountMigrations.
struct LabelCosts {
  std::size_t cut_pairs = 0;
  std::size_t migrated = 0;
};
LabelCosts EvaluateLabels(const Adjacency& graph,
                          std::span<const PartId> old_labels,
                          std::span<const PartId> labels,
                          std::size_t num_parts);

}  // namespace bdpgo::partition::detail

#include "partition/backend.hpp"

namespace bdpgo::partition::detail {
namespace {

class UraPickBackend final : public Backend {
 public:
  explicit UraPickBackend(const RepartitionOptions& options)
      : options_(options),
        scotch_(CreateScotchBackend(options)),
        metis_(CreateMetisBackend(options)) {}

  [[nodiscard]] const char* name() const override { return "ura-pick"; }

  std::optional<std::vector<PartId>> Compute(const Adjacency& graph,
                                             std::span<const PartId> old_labels,
                                             std::size_t num_parts,
                                             const BalanceTarget& target) override {
    std::optional<std::vector<PartId>> best;
    double best_score = 0.0;
    for (Backend* candidate : {scotch_.get(), metis_.get()}) {
      std::optional<std::vector<PartId>> labels =
          candidate->Compute(graph, old_labels, num_parts, target);
      if (!labels || !IsAcceptable(*labels, num_parts, target)) continue;
      const LabelCosts costs = EvaluateLabels(graph, old_labels, *labels, num_parts);
      const double score = static_cast<double>(costs.cut_pairs) +
                           options_.migration_cost * static_cast<double>(costs.migrated);
      if (!best || score < best_score) {
        best = std::move(labels);
        best_score = score;
      }
    }
    return best;
  }

 private:
  RepartitionOptions options_;
  std::unique_ptr<Backend> scotch_;
  std::unique_ptr<Backend> metis_;
};

}  // namespace

std::unique_ptr<Backend> CreateUraPickBackend(const RepartitionOptions& options) {
  return std::make_unique<UraPickBackend>(options);
}

}  // namespace bdpgo::partition::detail

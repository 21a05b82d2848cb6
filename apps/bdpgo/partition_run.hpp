// Running the incremental partitioner over a scenario and summarizing the run: shared by
// `bdpgo partition` and `bdpgo bench partition`.
#pragma once

#include <bdpgo/partition/incremental_partitioner.hpp>
#include <bdpgo/partition/metrics.hpp>
#include <bdpgo/sim/scenario.hpp>

namespace bdpgo::cli {

struct RunSummary {
  double imbalance = 0.0;  // means over every keyframe
  double cut = 0.0;
  double volume = 0.0;
  partition::IncrementalStatistics statistics;
  partition::PartitionMetrics final_metrics;
  std::size_t additional_edges = 0;      // the connectivity fix of the final partition
  std::size_t added_odometry_edges = 0;  // by the scenario
  double metis_full_ms = 0.0;            // one METIS from scratch of the final graph, same run

  [[nodiscard]] double OverheadMsPerKeyframe() const;  // placement + repartition
  [[nodiscard]] double PlacementMsPerKeyframe() const;
  [[nodiscard]] double RepartitionMsPerKeyframe() const;
  [[nodiscard]] double MigrationsPerRepartition() const;
};

template <int D>
RunSummary RunPartitionScenario(const sim::Scenario<D>& scenario,
                                const partition::IncrementalOptions& options);

}  // namespace bdpgo::cli

// Running the incremental partitioner over a scenario and summarizing the run: shared by
// `bdpgo partition` and `bdpgo bench partition`.
#pragma once

#include <vector>

#include <bdpgo/core/status.hpp>
#include <bdpgo/partition/incremental_partitioner.hpp>
#include <bdpgo/partition/metrics.hpp>
#include <bdpgo/sim/scenario.hpp>

namespace bdpgo::cli {

// The partition after one keyframe of the run.
struct TraceStep {
  std::size_t keyframes = 0;
  std::size_t repartitions = 0;  // so far
  partition::PartitionMetrics metrics;
};

struct RunSummary {
  std::vector<TraceStep> trace;  // one step per keyframe
  double imbalance = 0.0;        // means over every keyframe
  double cut = 0.0;
  double volume = 0.0;
  partition::IncrementalStatistics statistics;
  partition::PartitionMetrics final_metrics;
  std::size_t additional_edges = 0;      // the connectivity fix of the final partition
  std::size_t added_odometry_edges = 0;  // by the scenario
  double metis_full_ms = 0.0;  // METIS from scratch on the final graph, same run (median of 5)

  // Placement + repartition + the factor refinements between repartitions.
  [[nodiscard]] double OverheadMsPerKeyframe() const;
  [[nodiscard]] double PlacementMsPerKeyframe() const;
  [[nodiscard]] double RepartitionMsPerKeyframe() const;
  [[nodiscard]] double RefinementMsPerKeyframe() const;
  [[nodiscard]] double MigrationsPerRepartition() const;
};

// Writes the trace as CSV: keyframes, repartitions, imbalance, cut, volume, largest, smallest.
Status WriteTraceCsv(const RunSummary& run, const std::string& path);

template <int D>
RunSummary RunPartitionScenario(const sim::Scenario<D>& scenario,
                                const partition::IncrementalOptions& options);

}  // namespace bdpgo::cli

#include "partition_run.hpp"

#include <algorithm>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/partition/connectivity_fixer.hpp>

#include "scenario_replay.hpp"
#include "table.hpp"

namespace bdpgo::cli {

namespace {

double MsPerKeyframe(double seconds, std::size_t keyframes) {
  return 1e3 * seconds / static_cast<double>(std::max<std::size_t>(1, keyframes));
}

// The yardstick: METIS from scratch on the final graph, the median of five calls (one call on a
// graph this small varies by up to 2× on a busy machine).
double MetisFromScratchMs(const Adjacency& graph, std::size_t num_parts) {
  partition::RepartitionOptions metis;
  metis.backend = partition::RepartitionBackend::kMetis;
  const auto repartitioner = partition::CreateRepartitioner(metis);
  const std::vector<partition::PartId> no_labels(graph.num_vertices(), partition::kNoPart);
  std::vector<double> ms;
  for (int i = 0; i < 5; ++i) {
    const Stopwatch watch;
    [[maybe_unused]] const auto scratch = repartitioner->Repartition(graph, no_labels, num_parts);
    ms.push_back(1e3 * watch.ElapsedSeconds());
  }
  std::nth_element(ms.begin(), ms.begin() + 2, ms.end());
  return ms[2];
}

}  // namespace

double RunSummary::OverheadMsPerKeyframe() const {
  return PlacementMsPerKeyframe() + RepartitionMsPerKeyframe() + RefinementMsPerKeyframe();
}

double RunSummary::PlacementMsPerKeyframe() const {
  return MsPerKeyframe(statistics.placement_time_s, statistics.keyframes);
}

double RunSummary::RepartitionMsPerKeyframe() const {
  return MsPerKeyframe(statistics.repartition_time_s, statistics.keyframes);
}

double RunSummary::RefinementMsPerKeyframe() const {
  return MsPerKeyframe(statistics.refinement_time_s, statistics.keyframes);
}

double RunSummary::MigrationsPerRepartition() const {
  return statistics.repartitions == 0 ? 0.0
                                      : static_cast<double>(statistics.migrations) /
                                            static_cast<double>(statistics.repartitions);
}

Status WriteTraceCsv(const RunSummary& run, const std::string& path) {
  Table table({{"keyframes", "keyframes"},
               {"repartitions", "repartitions"},
               {"imbalance", "imbalance"},
               {"cut", "cut"},
               {"volume", "volume"},
               {"largest part", "largest_part"},
               {"smallest part", "smallest_part"}});
  for (const TraceStep& step : run.trace) {
    table.AddRow({step.keyframes,
                  step.repartitions,
                  step.metrics.imbalance,
                  step.metrics.cut,
                  step.metrics.volume,
                  step.metrics.largest_part,
                  step.metrics.smallest_part});
  }
  return table.WriteCsv(path);
}

template <int D>
RunSummary RunPartitionScenario(const sim::Scenario<D>& scenario,
                                const partition::IncrementalOptions& options) {
  ScenarioReplay<D> replay(scenario, options);
  RunSummary run;
  while (!replay.Done()) {
    replay.Step();
    const partition::IncrementalPartitioner& partitioner = replay.partitioner();
    const partition::PartitionMetrics m = replay.Metrics();
    run.imbalance += m.imbalance;
    run.cut += m.cut;
    run.volume += m.volume;
    run.trace.push_back({replay.keyframes(), partitioner.statistics().repartitions, m});
  }
  const auto steps = static_cast<double>(scenario.stream.size());
  run.imbalance /= steps;
  run.cut /= steps;
  run.volume /= steps;
  run.statistics = replay.partitioner().statistics();
  run.final_metrics = replay.Metrics();
  // The connectivity fix works on the scenario graph's own vertex order.
  const std::vector<partition::PartId> labels = replay.LabelsByScenarioVertex();
  run.additional_edges =
      partition::ConnectParts(scenario.graph, partition::Partition(options.num_parts, labels))
          .size();
  run.added_odometry_edges = scenario.added_odometry_edges;
  run.metis_full_ms =
      MetisFromScratchMs(replay.partitioner().CurrentAdjacency(), options.num_parts);
  return run;
}

template RunSummary RunPartitionScenario<2>(const sim::Scenario<2>&,
                                            const partition::IncrementalOptions&);
template RunSummary RunPartitionScenario<3>(const sim::Scenario<3>&,
                                            const partition::IncrementalOptions&);

}  // namespace bdpgo::cli

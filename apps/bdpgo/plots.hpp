// The pictures of `bdpgo plot`, one function per kind (--kind), each writing options.output
// (SVG, or PNG through rsvg-convert).
#pragma once

#include <string>

#include <bdpgo/core/status.hpp>
#include <bdpgo/io/dataset.hpp>
#include <bdpgo/sim/scenario.hpp>

#include "partitioner_options.hpp"

namespace bdpgo::cli {

struct PlotOptions {
  std::string path;
  std::string kind = "partition";
  std::string method = "both";
  double range_m = 10.0;       // subswarms: the ad hoc radio range
  double time_budget_s = 0.5;  // convergence: ASAPP's simulated seconds
  std::string output;
  PartitionerOptions partitioner;
  io::ReadOptions read;
};

// The final partition of the scenario, a panel per method (the paper's Fig. 3).
template <int D>
Status PlotPartition(const sim::Scenario<D>& scenario, const PlotOptions& options);

// Imbalance, cut and volume after every keyframe, a line per method.
template <int D>
Status PlotMetrics(const sim::Scenario<D>& scenario, const PlotOptions& options);

// Each sub-swarm's graph after a simulation over an ad hoc network (the paper's Fig. 4).
template <int D>
Status PlotSubswarms(const sim::Scenario<D>& scenario, const PlotOptions& options);

// Cost against time for DGS and ASAPP on the scenario's final graph.
template <int D>
Status PlotConvergence(const sim::Scenario<D>& scenario, const PlotOptions& options);

}  // namespace bdpgo::cli

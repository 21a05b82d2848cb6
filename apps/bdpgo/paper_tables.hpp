// The paper's published results (Xu & Shen, BDPGO, Table I), printed beside ours by the benchmarks.
// These are the baseline numbers to reproduce and beat, not results of this program.
#pragma once

#include <optional>
#include <string_view>

namespace bdpgo::cli {

struct PaperPartitionRow {
  double imbalance;
  double cut;
  double volume;
  std::optional<double> pc_ms_per_keyframe;  // Ryzen 9 5900X; none for Baseline
};

// Dataset: Torus, Grid, Sphere, Cubicle, Intel, Manhattan; method: baseline, nofennel, proposed.
std::optional<PaperPartitionRow> PaperTableI(std::string_view dataset, std::string_view method);

}  // namespace bdpgo::cli

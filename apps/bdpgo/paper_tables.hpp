// The paper's published results (Xu & Shen, BDPGO, Tables I–III), printed beside ours by the
// benchmarks.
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

// Table II, DGS per solve under the protocol (a Ryzen 9 5900X).
struct PaperDgsRow {
  std::optional<double> additional_edges;  // none for Baseline
  double time_ms;
  double utilization_percent;
  double iterations;
  double initial_cost;
  double final_cost;
  double comm_bytes;
};
std::optional<PaperDgsRow> PaperTableII(std::string_view dataset, std::string_view method);

// Table III, ASAPP with 5 s per solve.
struct PaperAsappRow {
  double iteration_imbalance_percent;
  double initial_cost;
  double final_cost;
  double comm_bytes;
};
std::optional<PaperAsappRow> PaperTableIII(std::string_view dataset, std::string_view method);

}  // namespace bdpgo::cli

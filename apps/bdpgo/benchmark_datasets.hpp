// The paper's six datasets, as the benchmarks find them: five files of a data folder and the
// generated Grid.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <bdpgo/core/clock_noise.hpp>
#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/solver/dgs.hpp>

namespace bdpgo::cli {

struct BenchmarkDataset {
  std::string name;    // the paper's name: Torus, Sphere, Cubicle, Intel, Manhattan, Grid
  std::string source;  // the file it came from, or "generated grid3d (seed 1)"
  AnyPoseGraph graph;
};

// Loads those present in `data_dir` (an empty path: none) and generates the Grid with
// grid_side³ poses (the paper's: 20). A data folder that does not exist and a dataset file that
// exists but does not load are errors; a missing file is skipped with a note on stderr.
Result<std::vector<BenchmarkDataset>> LoadBenchmarkDatasets(const std::filesystem::path& data_dir,
                                                            int grid_side);

// One line naming the machine, for the header of every benchmark table.
std::string DescribeMachine();

// One sentence on how `solver` ("dgs" or "asapp") times the robots' steps and how evenly that
// times a fixed slice of work, for the tables whose times are the robots' measured CPU times.
std::string DescribeClockNoise(const ClockNoise& noise,
                               std::string_view solver,
                               const solver::DgsOptions& dgs);

}  // namespace bdpgo::cli

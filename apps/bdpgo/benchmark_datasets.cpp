#include "benchmark_datasets.hpp"

#include <fstream>
#include <thread>

#include <fmt/format.h>

#include <bdpgo/core/split_cpu_timer.hpp>
#include <bdpgo/io/dataset.hpp>
#include <bdpgo/io/generators.hpp>

namespace bdpgo::cli {
namespace {

struct PaperDataset {
  const char* name;
  const char* file;
};

constexpr PaperDataset kPaperFiles[] = {
    {"Torus", "torus3D.g2o"},
    {"Sphere", "sphere_bignoise_vertex3.g2o"},
    {"Cubicle", "cubicle.g2o"},
    {"Intel", "input_INTEL_g2o.g2o"},
    {"Manhattan", "input_M3500_g2o.g2o"},
};

std::string CpuModel() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown CPU";
}

// How many runs a DGS solve is timed by (DgsOptions::timing_repeats and timing_budget_s).
std::string DescribeTimingRuns(const solver::DgsOptions& dgs) {
  const std::string median = "and a robot's time in each round is the median of the runs'";
  if (dgs.timing_budget_s > 0.0) {
    return fmt::format(
        "; each solve runs as many times as fit in {:g} ms at its first run's wall time, at "
        "least {} and at most {}, {}",
        1e3 * dgs.timing_budget_s,
        dgs.timing_repeats,
        std::max(dgs.timing_repeats, solver::DgsOptions::kMaxTimingRuns),
        median);
  }
  if (dgs.timing_repeats > 1)
    return fmt::format("; each solve runs {} times, {}", dgs.timing_repeats, median);
  return std::string();
}

}  // namespace

Result<std::vector<BenchmarkDataset>> LoadBenchmarkDatasets(const std::filesystem::path& data_dir,
                                                            int grid_side) {
  std::error_code folder_error;
  if (!data_dir.empty() && !std::filesystem::is_directory(data_dir, folder_error)) {
    return Status::NotFound(
        fmt::format("--data-dir {}: no such folder (it should hold the paper's g2o files; see "
                    "../shared/datasets/README.md)",
                    data_dir.string()));
  }
  std::vector<BenchmarkDataset> datasets;
  for (const PaperDataset& paper : kPaperFiles) {
    const std::filesystem::path path = data_dir / paper.file;
    std::error_code ec;
    if (data_dir.empty() || !std::filesystem::exists(path, ec)) {
      fmt::print(stderr, "bdpgo: note: {} not found, {} skipped\n", path.string(), paper.name);
      continue;
    }
    Result<AnyPoseGraph> graph = io::LoadDataset(path);
    if (!graph.ok()) return graph.status();
    datasets.push_back({paper.name, path.string(), std::move(graph).value()});
  }
  io::Grid3dOptions grid_options;
  grid_options.side = grid_side;
  Result<io::GeneratedDataset<3>> grid = io::GenerateGrid3d(grid_options);
  if (!grid.ok()) return grid.status();
  datasets.push_back({"Grid",
                      fmt::format("generated grid3d, side {}, seed 1", grid_side),
                      AnyPoseGraph(std::move(grid->noisy))});
  return datasets;
}

std::string DescribeMachine() {
  return fmt::format("{}, {} hardware threads", CpuModel(), std::thread::hardware_concurrency());
}

std::string DescribeClockNoise(const ClockNoise& noise,
                               std::string_view solver,
                               const solver::DgsOptions& dgs) {
  const std::string off_the_cpu =
      solver == "asapp"
          ? fmt::format(
                "less the time the thread spent off the CPU, found by reading the thread CPU "
                "clock ({:.2f} µs a reading) after any step over {:.0f} µs",
                noise.reading_cost_s * 1e6,
                SplitCpuTimer::kOffCpuCheckSeconds * 1e6)
          : fmt::format(
                "scaled by the thread's share of the CPU over the solve (the thread CPU clock, "
                "read at its two ends: a reading costs {:.2f} µs){}",
                noise.reading_cost_s * 1e6,
                DescribeTimingRuns(dgs));
  const std::string timing = fmt::format(
      "{} times each robot's step on the wall clock (a reading costs {:.3f} µs, taken off), {}",
      solver == "asapp" ? "ASAPP" : "DGS",
      noise.wall_reading_cost_s * 1e6,
      off_the_cpu);
  return fmt::format(
      "{}; a fixed slice of work, {:.1f} µs at the median, timed {} times the same way, took "
      "over 1.5× the median in {:.1f} % of the timings (99th percentile {:.1f} µs): a robot's "
      "step that short measures as unevenly",
      timing,
      noise.median_s * 1e6,
      noise.slices,
      100.0 * noise.interrupted_fraction,
      noise.p99_s * 1e6);
}

}  // namespace bdpgo::cli

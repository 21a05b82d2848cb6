#include <algorithm>
#include <numeric>

#include <bdpgo/core/assert.hpp>
#include <bdpgo/core/clock.hpp>
#include <bdpgo/core/split_cpu_timer.hpp>

namespace bdpgo {
namespace {

double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

SplitCpuTimer::SplitCpuTimer(std::size_t pieces) {
  // Measure the reading costs before the run's clock starts, not inside it.
  static_cast<void>(WallReadingCostSeconds());
  static_cast<void>(ThreadCpuStopwatch::ReadingCostSeconds());
  wall_s_.reserve(pieces);
  cpu_start_s_ = ThreadCpuStopwatch::ThreadCpuSeconds();
}

std::vector<double> SplitCpuTimer::Finish() {
  const double cpu_end_s = ThreadCpuStopwatch::ThreadCpuSeconds();
  BDPGO_ASSERT(!finished_, "a run is finished once");
  finished_ = true;
  const double run_cpu_s =
      std::max(0.0, cpu_end_s - cpu_start_s_ - ThreadCpuStopwatch::ReadingCostSeconds());
  std::vector<double> pieces;
  pieces.reserve(wall_s_.size());
  for (double wall : wall_s_) pieces.push_back(std::max(0.0, wall - WallReadingCostSeconds()));
  const double wall_total_s = std::accumulate(pieces.begin(), pieces.end(), 0.0);
  if (wall_total_s > run_cpu_s) {
    const double scale = run_cpu_s / wall_total_s;
    for (double& piece : pieces) piece *= scale;
  }
  return pieces;
}

double SplitCpuTimer::WallReadingCostSeconds() {
  static const double cost = MedianEmptyReading(&WallSeconds);
  return cost;
}

}  // namespace bdpgo

#include <algorithm>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/core/split_cpu_timer.hpp>

namespace bdpgo {

SplitCpuTimer::SplitCpuTimer() {
  // Measure the wall clock's reading cost before the run begins, not inside its first piece.
  static_cast<void>(WallReadingCostSeconds());
  cpu_start_s_ = ThreadCpuStopwatch::ThreadCpuSeconds();
  wall_start_ = std::chrono::steady_clock::now();
}

double SplitCpuTimer::CpuShare() const {
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  const double cpu_s = ThreadCpuStopwatch::ThreadCpuSeconds() - cpu_start_s_;
  if (wall_s <= 0.0) return 1.0;
  return std::clamp(cpu_s / wall_s, 0.0, 1.0);
}

double SplitCpuTimer::WallReadingCostSeconds() {
  static const double cost = MedianEmptyReading([] { return SteadyClock().Now(); });
  return cost;
}

}  // namespace bdpgo

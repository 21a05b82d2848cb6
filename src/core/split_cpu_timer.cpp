#include <algorithm>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/core/split_cpu_timer.hpp>

namespace bdpgo {

SplitCpuTimer::SplitCpuTimer() {
  // Measure the wall clock's reading cost before the run begins, not inside its first piece.
  static_cast<void>(WallReadingCostSeconds());
  cpu_start_s_ = ThreadCpuClock::Seconds();
  wall_start_ = std::chrono::steady_clock::now();
  checkpoint_cpu_s_ = cpu_start_s_;
  checkpoint_wall_ = wall_start_;
}

double SplitCpuTimer::CpuShare() const {
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  const double cpu_s = ThreadCpuClock::Seconds() - cpu_start_s_;
  if (wall_s <= 0.0) return 1.0;
  return std::clamp(cpu_s / wall_s, 0.0, 1.0);
}

void SplitCpuTimer::RenewStaleCheckpoint() {
  const std::chrono::duration<double> age = std::chrono::steady_clock::now() - checkpoint_wall_;
  if (age.count() <= kCheckpointMaxAgeSeconds) return;
  checkpoint_cpu_s_ = ThreadCpuClock::Seconds();
  checkpoint_wall_ = std::chrono::steady_clock::now();
}

double SplitCpuTimer::TakeOffCpuSinceCheckpoint() {
  const double cpu_s = ThreadCpuClock::Seconds();
  const auto wall = std::chrono::steady_clock::now();
  const double off_cpu_s =
      std::chrono::duration<double>(wall - checkpoint_wall_).count() - (cpu_s - checkpoint_cpu_s_);
  checkpoint_cpu_s_ = cpu_s;
  checkpoint_wall_ = wall;
  return std::max(0.0, off_cpu_s);
}

double SplitCpuTimer::WallReadingCostSeconds() {
  static const double cost = MedianEmptyReading([] { return SteadyClock().Now(); });
  return cost;
}

}  // namespace bdpgo

#include <algorithm>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/core/split_cpu_timer.hpp>

namespace bdpgo {

SplitCpuTimer::Reading SplitCpuTimer::Reading::Now() {
  const double cpu_s = ThreadCpuClock::Seconds();
  return {cpu_s, std::chrono::steady_clock::now()};
}

double SplitCpuTimer::Reading::WallSince(const Reading& earlier) const {
  return std::chrono::duration<double>(wall - earlier.wall).count();
}

SplitCpuTimer::SplitCpuTimer() {
  // Measure the wall clock's reading cost before the run begins, not inside its first piece.
  static_cast<void>(WallReadingCostSeconds());
  start_ = Reading::Now();
  checkpoint_ = start_;
}

double SplitCpuTimer::CpuShare() const {
  const Reading now = Reading::Now();
  const double wall_s = now.WallSince(start_);
  if (wall_s <= 0.0) return 1.0;
  return std::clamp(now.CpuSince(start_) / wall_s, 0.0, 1.0);
}

void SplitCpuTimer::RenewStaleCheckpoint() {
  const std::chrono::duration<double> age = std::chrono::steady_clock::now() - checkpoint_.wall;
  if (age.count() > kCheckpointMaxAgeSeconds) checkpoint_ = Reading::Now();
}

double SplitCpuTimer::TakeOffCpuSinceCheckpoint() {
  const Reading now = Reading::Now();
  const double off_cpu_s = now.WallSince(checkpoint_) - now.CpuSince(checkpoint_);
  checkpoint_ = now;
  return std::max(0.0, off_cpu_s);
}

double SplitCpuTimer::WallReadingCostSeconds() {
  static const double cost = MedianEmptyReading([] { return SteadyClock().Now(); });
  return cost;
}

}  // namespace bdpgo

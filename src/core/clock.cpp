#include <algorithm>
#include <ctime>
#include <vector>

#include <bdpgo/core/assert.hpp>
#include <bdpgo/core/clock.hpp>

namespace bdpgo {

void ManualClock::AdvanceTo(double time) {
  BDPGO_ASSERT(time >= now_, "a clock never runs backwards");
  now_ = time;
}

double ThreadCpuClock::Seconds() {
  timespec now{};
  [[maybe_unused]] const int status = clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  BDPGO_ASSERT(status == 0, "CLOCK_THREAD_CPUTIME_ID is available on Linux");
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

double MedianEmptyReading(double (*read)()) {
  constexpr std::size_t kReadings = 1001;
  std::vector<double> readings(kReadings);
  for (double& reading : readings) {
    const double start = read();
    reading = read() - start;
  }
  const auto median = readings.begin() + kReadings / 2;
  std::nth_element(readings.begin(), median, readings.end());
  return *median;
}

double ThreadCpuClock::ReadingCostSeconds() {
  static const double cost = MedianEmptyReading(&Seconds);
  return cost;
}

}  // namespace bdpgo

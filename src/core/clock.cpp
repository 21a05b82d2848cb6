#include <ctime>

#include <bdpgo/core/assert.hpp>
#include <bdpgo/core/clock.hpp>

namespace bdpgo {

void ManualClock::AdvanceTo(double time) {
  BDPGO_ASSERT(time >= now_, "a clock never runs backwards");
  now_ = time;
}

double ThreadCpuStopwatch::ThreadCpuSeconds() {
  timespec now{};
  [[maybe_unused]] const int status = clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  BDPGO_ASSERT(status == 0, "CLOCK_THREAD_CPUTIME_ID is available on Linux");
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

}  // namespace bdpgo

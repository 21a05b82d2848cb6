#include <algorithm>
#include <vector>

#include <bdpgo/core/assert.hpp>
#include <bdpgo/core/clock.hpp>
#include <bdpgo/core/clock_noise.hpp>
#include <bdpgo/core/split_cpu_timer.hpp>

namespace bdpgo {
namespace {

// A dependent chain of multiply-adds, which the compiler can neither fold nor vectorize (the
// floating-point order is fixed): the same instructions every call, a few microseconds long.
double FixedSlice(double seed) {
  constexpr int kSteps = 1000;
  double x = seed;
  for (int i = 0; i < kSteps; ++i) x = x * 0.999999 + 1e-7;
  return x;
}

}  // namespace

ClockNoise MeasureClockNoise(int slices) {
  BDPGO_ASSERT(slices >= 100, "enough timings for a 99th percentile");
  std::vector<double> seconds(static_cast<std::size_t>(slices));
  double chain = 1.0;
  // Timed as DGS times the robots' steps.
  const SplitCpuTimer timer;
  for (double& s : seconds) s = timer.Time([&] { chain = FixedSlice(chain); });
  const double share = timer.CpuShare();
  for (double& s : seconds) s *= share;
  // Each slice feeds the next and the last is stored, so none can be optimized away.
  volatile double sink = chain;
  static_cast<void>(sink);
  std::sort(seconds.begin(), seconds.end());
  ClockNoise noise;
  noise.slices = slices;
  noise.median_s = seconds[seconds.size() / 2];
  noise.p99_s = seconds[seconds.size() * 99 / 100];
  const auto interrupted = std::count_if(
      seconds.begin(), seconds.end(), [&](double s) { return s > 1.5 * noise.median_s; });
  noise.interrupted_fraction = static_cast<double>(interrupted) / static_cast<double>(slices);
  noise.reading_cost_s = ThreadCpuClock::ReadingCostSeconds();
  noise.wall_reading_cost_s = SplitCpuTimer::WallReadingCostSeconds();
  return noise;
}

}  // namespace bdpgo

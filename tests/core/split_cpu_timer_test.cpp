#include <chrono>
#include <numeric>
#include <thread>

#include <gtest/gtest.h>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/core/split_cpu_timer.hpp>

namespace bdpgo {
namespace {

// Spins until the thread has spent `seconds` of CPU time.
void Spin(double seconds) {
  const double start = ThreadCpuStopwatch::ThreadCpuSeconds();
  volatile double x = 1.0;
  while (ThreadCpuStopwatch::ThreadCpuSeconds() - start < seconds) x = x * 0.999999 + 1e-7;
}

double Sum(const std::vector<double>& seconds) {
  return std::accumulate(seconds.begin(), seconds.end(), 0.0);
}

TEST(SplitCpuTimerTest, EachPieceReadsAsItsOwnWorkInTheOrderTimed) {
  const double before = ThreadCpuStopwatch::ThreadCpuSeconds();
  SplitCpuTimer timer(3);
  timer.Time([] { Spin(2e-3); });
  timer.Time([] {});
  timer.Time([] { Spin(0.5e-3); });
  const std::vector<double> seconds = timer.Finish();
  const double run = ThreadCpuStopwatch::ThreadCpuSeconds() - before;
  ASSERT_EQ(seconds.size(), 3U);
  // The spun CPU time, less at most the clocks' reading costs (a piece scaled down for time off
  // the CPU keeps its share of the run's CPU time, of which it is nearly all).
  EXPECT_GE(seconds[0], 0.9 * 2e-3);
  EXPECT_GE(seconds[2], 0.9 * 0.5e-3);
  EXPECT_LT(seconds[1], seconds[2]);
  EXPECT_GT(seconds[0], seconds[2]);
  EXPECT_LE(Sum(seconds), run);
}

TEST(SplitCpuTimerTest, TimeOffTheCpuIsNeverCharged) {
  const double before = ThreadCpuStopwatch::ThreadCpuSeconds();
  SplitCpuTimer timer(2);
  timer.Time([] { std::this_thread::sleep_for(std::chrono::milliseconds(20)); });
  timer.Time([] { Spin(1e-3); });
  const std::vector<double> seconds = timer.Finish();
  const double run = ThreadCpuStopwatch::ThreadCpuSeconds() - before;
  // The pieces' wall times sum to over 21 ms, the run's CPU time to about 1 ms: all of them are
  // scaled to it.
  EXPECT_LE(Sum(seconds), run);
  EXPECT_GT(Sum(seconds), 0.0);
  EXPECT_LT(Sum(seconds), 10e-3);
}

TEST(SplitCpuTimerTest, EmptyPiecesNeverReadNegative) {
  SplitCpuTimer timer(100);
  for (int i = 0; i < 100; ++i) timer.Time([] {});
  for (double s : timer.Finish()) EXPECT_GE(s, 0.0);
  EXPECT_GT(SplitCpuTimer::WallReadingCostSeconds(), 0.0);  // two readings differ
  EXPECT_LT(SplitCpuTimer::WallReadingCostSeconds(), 1e-4);
}

}  // namespace
}  // namespace bdpgo

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/core/split_cpu_timer.hpp>

namespace bdpgo {
namespace {

// Spins until the thread has spent `seconds` of CPU time.
void Spin(double seconds) {
  const double start = ThreadCpuClock::Seconds();
  volatile double x = 1.0;
  while (ThreadCpuClock::Seconds() - start < seconds) x = x * 0.999999 + 1e-7;
}

TEST(SplitCpuTimerTest, EachPieceReadsAsItsOwnWork) {
  const SplitCpuTimer timer;
  const double long_piece = timer.Time([] { Spin(2e-3); });
  const double empty_piece = timer.Time([] {});
  const double short_piece = timer.Time([] { Spin(0.5e-3); });
  // A spinning thread's wall time is at least its CPU time.
  EXPECT_GE(long_piece, 2e-3 - SplitCpuTimer::WallReadingCostSeconds());
  EXPECT_GE(short_piece, 0.5e-3 - SplitCpuTimer::WallReadingCostSeconds());
  EXPECT_LT(empty_piece, short_piece);
  EXPECT_LT(short_piece, long_piece);
  const double share = timer.CpuShare();
  EXPECT_GT(share, 0.0);
  EXPECT_LE(share, 1.0);
}

TEST(SplitCpuTimerTest, TimeOffTheCpuIsNeverCharged) {
  const double before = ThreadCpuClock::Seconds();
  const SplitCpuTimer timer;
  const double asleep =
      timer.Time([] { std::this_thread::sleep_for(std::chrono::milliseconds(20)); });
  const double spinning = timer.Time([] { Spin(1e-3); });
  const double share = timer.CpuShare();
  const double run_cpu = ThreadCpuClock::Seconds() - before;
  EXPECT_GE(asleep, 20e-3 - SplitCpuTimer::WallReadingCostSeconds());
  // Over 21 ms of wall time, about 1 ms of it on the CPU: scaled, the pieces sum to no more.
  EXPECT_LE(share * (asleep + spinning), run_cpu);
  EXPECT_GT(share * (asleep + spinning), 0.0);
  EXPECT_LT(share, 0.5);
}

TEST(SplitCpuTimerTest, EmptyPiecesNeverReadNegative) {
  const SplitCpuTimer timer;
  for (int i = 0; i < 100; ++i) EXPECT_GE(timer.Time([] {}), 0.0);
  EXPECT_GT(SplitCpuTimer::WallReadingCostSeconds(), 0.0);  // two readings differ
  EXPECT_LT(SplitCpuTimer::WallReadingCostSeconds(), 1e-4);
}

TEST(SplitCpuTimerTest, TimeOnCpuTakesOffTheTimeAPieceSpentAsleep) {
  SplitCpuTimer timer;
  const double asleep =
      timer.TimeOnCpu([] { std::this_thread::sleep_for(std::chrono::milliseconds(20)); });
  EXPECT_GE(asleep, 0.0);
  EXPECT_LT(asleep, 5e-3);  // the sleep's system calls, not its 20 ms
}

TEST(SplitCpuTimerTest, TimeOnCpuReadsASpinAsItsCpuTime) {
  SplitCpuTimer timer;
  // The spin is 2 ms of CPU time however long the thread waits off the CPU meanwhile.
  const double spinning = timer.TimeOnCpu([] { Spin(2e-3); });
  EXPECT_GE(spinning, 2e-3 - SplitCpuTimer::WallReadingCostSeconds());
  EXPECT_LT(spinning, 2.5e-3);
  for (int i = 0; i < 100; ++i) EXPECT_GE(timer.TimeOnCpu([] {}), 0.0);
}

}  // namespace
}  // namespace bdpgo

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include <bdpgo/core/clock.hpp>

namespace bdpgo {
namespace {

TEST(ThreadCpuClockTest, ReadingTheClockCostsSomethingSmall) {
  const double cost = ThreadCpuClock::ReadingCostSeconds();
  EXPECT_GT(cost, 0.0);   // two readings of a running thread's clock differ
  EXPECT_LT(cost, 1e-3);  // a system call, not a sleep
  EXPECT_EQ(ThreadCpuClock::ReadingCostSeconds(), cost);  // measured once
}

TEST(ThreadCpuClockTest, ASleepingThreadSpendsAlmostNoCpuTime) {
  const double before = ThreadCpuClock::Seconds();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_LT(ThreadCpuClock::Seconds() - before, 5e-3);
}

TEST(ThreadCpuClockTest, SpinningCountsAndNeverRunsAheadOfTheWallClock) {
  const Stopwatch wall;
  const double before = ThreadCpuClock::Seconds();
  volatile double x = 1.0;
  while (ThreadCpuClock::Seconds() - before < 2e-3) x = x * 0.999999 + 1e-7;
  const double cpu = ThreadCpuClock::Seconds() - before;
  EXPECT_GE(cpu, 2e-3);
  EXPECT_LE(cpu, wall.ElapsedSeconds());
}

}  // namespace
}  // namespace bdpgo

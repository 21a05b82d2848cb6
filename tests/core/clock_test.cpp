#include <gtest/gtest.h>

#include <bdpgo/core/clock.hpp>

namespace bdpgo {
namespace {

TEST(ThreadCpuStopwatchTest, ReadingTheClockCostsSomethingSmall) {
  const double cost = ThreadCpuStopwatch::ReadingCostSeconds();
  EXPECT_GT(cost, 0.0);   // two readings of a running thread's clock differ
  EXPECT_LT(cost, 1e-3);  // a system call, not a sleep
  EXPECT_EQ(ThreadCpuStopwatch::ReadingCostSeconds(), cost);  // measured once
}

TEST(ThreadCpuStopwatchTest, AnEmptyScopeNeverReadsNegative) {
  // Half of the empty scopes read below the median cost taken off them.
  for (int i = 0; i < 1000; ++i) EXPECT_GE(ThreadCpuStopwatch().ElapsedSeconds(), 0.0);
}

TEST(ThreadCpuStopwatchTest, WorkReadsAsItsCpuTime) {
  const ThreadCpuStopwatch watch;
  const double start = ThreadCpuStopwatch::ThreadCpuSeconds();
  volatile double x = 1.0;
  while (ThreadCpuStopwatch::ThreadCpuSeconds() - start < 2e-3) x = x * 0.999999 + 1e-7;
  const double elapsed = watch.ElapsedSeconds();
  // At least the 2 ms spun, less at most one reading's cost; and not far more.
  EXPECT_GE(elapsed, 2e-3 - ThreadCpuStopwatch::ReadingCostSeconds());
  EXPECT_LT(elapsed, 1.0);
}

}  // namespace
}  // namespace bdpgo

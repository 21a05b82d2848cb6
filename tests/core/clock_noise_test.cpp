#include <gtest/gtest.h>

#include <bdpgo/core/clock_noise.hpp>

namespace bdpgo {
namespace {

TEST(ClockNoiseTest, SummarizesTheTimingsOfOneSlice) {
  const ClockNoise noise = MeasureClockNoise(500);
  EXPECT_EQ(noise.slices, 500);
  EXPECT_GT(noise.median_s, 0.0);  // the slice is work the CPU clock sees
  EXPECT_GE(noise.p99_s, noise.median_s);
  // Timings over 1.5× the median are above the median: half of them at most.
  EXPECT_GE(noise.interrupted_fraction, 0.0);
  EXPECT_LE(noise.interrupted_fraction, 0.5);
}

}  // namespace
}  // namespace bdpgo

// How steadily this machine's clocks count a fixed piece of work, timed as DGS times the robots'
// steps (SplitCpuTimer: the wall clock per step, scaled by the thread's share of the CPU). A step
// of a few microseconds (a sweep of a small part) is as long as one interruption of the thread, so
// the benchmarks print this beside the machine: it bounds how balanced such steps can measure.
#pragma once

namespace bdpgo {

struct ClockNoise {
  int slices = 0;                     // timings of the same fixed slice of work
  double median_s = 0.0;              // the slice's median CPU time
  double p99_s = 0.0;                 // its 99th percentile
  double interrupted_fraction = 0.0;  // of the timings that took over 1.5× the median
  double reading_cost_s = 0.0;        // of the thread CPU clock (ThreadCpuClock)
  double wall_reading_cost_s = 0.0;   // of the wall clock, taken off every step (SplitCpuTimer)
};

// Times a fixed slice of arithmetic (about 4.5 µs on this project's machine) `slices` times, back
// to back, as pieces of one SplitCpuTimer run on the calling thread.
[[nodiscard]] ClockNoise MeasureClockNoise(int slices);

}  // namespace bdpgo

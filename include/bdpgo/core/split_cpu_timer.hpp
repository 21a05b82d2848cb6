// The thread CPU time of a run of consecutive pieces of work, split among the pieces.
//
// The thread CPU clock is a system call on a virtual machine (1.35–1.6 µs a reading on this
// project's, no vDSO fast path), and a reading right after real work costs 0.4–1.1 µs more than
// two back to back, the cost ThreadCpuStopwatch takes off: its code and the kernel's are cold by
// then. Timed once per piece, a robot whose part falls into ten pieces was charged that excess ten
// times in every round (Manhattan's full graph: that robot +35 % in every sweep, the solve's
// utilization 0.84; 0.94 with the timer below). So the timer reads the CPU clock once around the
// whole run and the monotonic wall clock (a vDSO call, about 30 ns) around each piece, and gives
// each piece its wall time, scaled down, all alike, when the pieces' wall times sum to more than
// the CPU time of the run: time the thread spent off the CPU is never charged.
#pragma once

#include <chrono>
#include <cstddef>
#include <vector>

namespace bdpgo {

class SplitCpuTimer {
 public:
  // Reads the thread CPU clock: the run begins. `pieces` is how many will be timed, a hint.
  explicit SplitCpuTimer(std::size_t pieces);

  // Does `work` as the run's next piece.
  template <typename Work>
  void Time(Work&& work) {
    const auto start = std::chrono::steady_clock::now();
    work();
    const auto end = std::chrono::steady_clock::now();
    wall_s_.push_back(std::chrono::duration<double>(end - start).count());
  }

  // Ends the run: each piece's CPU seconds, in the order they were timed, each less the wall
  // clock's reading cost and never negative. Call once.
  [[nodiscard]] std::vector<double> Finish();

  // What two back-to-back readings of the wall clock differ by, at the median: measured once per
  // process, on first use.
  [[nodiscard]] static double WallReadingCostSeconds();

 private:
  double cpu_start_s_;
  std::vector<double> wall_s_;
  bool finished_ = false;
};

}  // namespace bdpgo

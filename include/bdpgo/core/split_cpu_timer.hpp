// The thread CPU time of a run of pieces of work, split among the pieces by the wall clock.
//
// The thread CPU clock is a system call on a virtual machine (1.35–1.6 µs a reading on this
// project's, no vDSO fast path, and its kernel's page-table isolation switches address spaces on
// every one), and a reading right after real work cost 0.4–1.1 µs more than two back to back, the
// cost that was taken off. Timed once per piece, a robot whose part fell into ten pieces
// paid that ten times in every round (Manhattan's full graph: 21 µs per sweep against 14–16 for
// the others; docs/solvers.md). So the timer reads the CPU clock only at the run's two ends and the
// monotonic wall clock (a vDSO call, about 30 ns, no system call) around each piece, and every
// piece's wall time is to be scaled by the thread's share of the CPU over the run (CPU time over
// wall time, at most 1): time the thread spent off the CPU is never charged, though it is shared
// among all the pieces rather than given to the one it fell in. TimeOnCpu() instead gives each
// piece's time at once, less the off-CPU time found in it.
#pragma once

#include <algorithm>
#include <chrono>

namespace bdpgo {

class SplitCpuTimer {
 public:
  // The run begins: reads the thread CPU clock and the wall clock.
  SplitCpuTimer();

  // Does `work` as a piece of the run; returns its wall seconds, less the wall clock's reading
  // cost, never negative. Scale it by CpuShare().
  template <typename Work>
  double Time(Work&& work) const {
    const auto start = std::chrono::steady_clock::now();
    work();
    const auto end = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(end - start).count();
    return std::max(0.0, seconds - WallReadingCostSeconds());
  }

  // The thread's CPU time over the wall time since the run began, in [0, 1]: what every piece's
  // wall time is to be multiplied by. Reads both clocks.
  [[nodiscard]] double CpuShare() const;

  // Does `work` as a piece; returns its wall seconds as Time() does, less the time the thread
  // spent off the CPU meanwhile: for a caller that needs each piece's time at once (ASAPP
  // schedules a robot's next step by it) and cannot scale it later. A thread taken off the CPU
  // stays off longer than kOffCpuCheckSeconds, so the CPU clock is read only after a piece that
  // took longer, and the wall time since the last reading less the CPU time since it is taken
  // off that piece. Before a piece the CPU clock is read only when the last reading is older than
  // kCheckpointMaxAgeSeconds (off-CPU time between pieces is nobody's), so almost no piece starts
  // right after that clock's system call.
  template <typename Work>
  double TimeOnCpu(Work&& work) {
    RenewStaleCheckpoint();
    const double seconds = Time(work);
    if (seconds < kOffCpuCheckSeconds) return seconds;
    return std::max(0.0, seconds - TakeOffCpuSinceCheckpoint());
  }
  static constexpr double kOffCpuCheckSeconds = 20e-6;
  static constexpr double kCheckpointMaxAgeSeconds = 1e-3;

  // What two back-to-back readings of the wall clock differ by, at the median: measured once per
  // process, on first use.
  [[nodiscard]] static double WallReadingCostSeconds();

 private:
  // Both clocks, read one after the other.
  struct Reading {
    double cpu_s = 0.0;
    std::chrono::steady_clock::time_point wall{};
    [[nodiscard]] static Reading Now();
    // Seconds of wall time and of CPU time from `earlier` to this reading.
    [[nodiscard]] double WallSince(const Reading& earlier) const;
    [[nodiscard]] double CpuSince(const Reading& earlier) const { return cpu_s - earlier.cpu_s; }
  };

  // Reads both clocks into the checkpoint when its last reading is too old.
  void RenewStaleCheckpoint();
  // The wall time since the checkpoint less the CPU time since it, never negative; moves the
  // checkpoint to now.
  double TakeOffCpuSinceCheckpoint();

  Reading start_;
  Reading checkpoint_;
};

}  // namespace bdpgo

// Time as the algorithms see it. The agent and the runners ask a Clock, so the same code runs on
// the wall clock in a real swarm and on simulated time in the discrete-event simulator.
#pragma once

#include <chrono>

namespace bdpgo {

class Clock {
 public:
  virtual ~Clock() = default;
  // Seconds since an arbitrary, fixed origin; never decreases.
  [[nodiscard]] virtual double Now() const = 0;
};

// The operating system's monotonic clock.
class SteadyClock final : public Clock {
 public:
  [[nodiscard]] double Now() const override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
};

// A clock that moves only when told to: simulated time, and deterministic tests.
class ManualClock final : public Clock {
 public:
  explicit ManualClock(double start = 0.0) : now_(start) {}
  [[nodiscard]] double Now() const override { return now_; }
  // Moves time forward; moving it backwards is a programmer error.
  void AdvanceTo(double time);
  void Advance(double seconds) { AdvanceTo(now_ + seconds); }

 private:
  double now_;
};

// Measures the wall time of a scope of work, for the Summary structs.
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  [[nodiscard]] double ElapsedSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

// What an empty timed scope reads on a clock: the median of 1001 differences between two
// back-to-back calls of `read` (seconds), where the clock's code is warm, so the least a reading
// costs.
[[nodiscard]] double MedianEmptyReading(double (*read)());

// Measures the CPU time the calling thread spends in a scope of work: what a robot's processor
// would spend on it, unaffected by other threads and processes sharing the machine.
class ThreadCpuStopwatch {
 public:
  ThreadCpuStopwatch() : start_(ThreadCpuSeconds()) {}
  // The CPU time since construction, less the clock's own reading cost: the thread CPU clock is
  // a system call (no vDSO fast path), and on a virtual machine one reading is over a microsecond,
  // a fifth of a small part's sweep, which no robot's work contains. Never negative.
  [[nodiscard]] double ElapsedSeconds() const;
  [[nodiscard]] static double ThreadCpuSeconds();
  // What an empty scope reads, at the median: measured once per process, on first use. Back to
  // back the clock's code is warm, so this is the least a reading costs, and taking it off a
  // timing never takes off work.
  [[nodiscard]] static double ReadingCostSeconds();

 private:
  double start_;
};

}  // namespace bdpgo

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

// The CPU time the calling thread has spent: what a robot's processor would spend on its work,
// unaffected by other threads and processes sharing the machine. A system call (no vDSO fast
// path): on a virtual machine one reading is over a microsecond, a fifth of a small part's sweep,
// so the solvers time their steps on the wall clock and read this one rarely
// (core/split_cpu_timer.hpp).
class ThreadCpuClock {
 public:
  [[nodiscard]] static double Seconds();
  // What an empty scope reads, at the median: measured once per process, on first use.
  [[nodiscard]] static double ReadingCostSeconds();
};

}  // namespace bdpgo

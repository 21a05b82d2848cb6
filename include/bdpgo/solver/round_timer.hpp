// The clock of a synchronous distributed run (DGS): robots compute in rounds, and a round lasts
// as long as its slowest robot. In-process the robots run one after another on one thread; each
// records the time of its own work, and the round's length is the maximum of those.
#pragma once

#include <vector>

#include <bdpgo/core/types.hpp>

namespace bdpgo::solver {

class RoundTimer {
 public:
  explicit RoundTimer(std::size_t robots)
      : total_(robots, 0.0), round_(robots, 0.0), trace_(robots) {}

  void BeginRound();
  void Record(RobotId robot, double seconds);
  void EndRound();
  // Multiplies every time recorded so far by `factor` (≥ 0): a run timed on the wall clock, by
  // the thread's share of the CPU over it (SplitCpuTimer).
  void Scale(double factor);

  // Σ over rounds of the slowest robot.
  [[nodiscard]] double critical_path_s() const { return critical_path_s_; }
  // Each robot's time over all rounds.
  [[nodiscard]] const std::vector<double>& robot_time_s() const { return total_; }
  [[nodiscard]] int rounds() const { return rounds_; }
  // Each robot's time in every round: trace()[robot][round].
  [[nodiscard]] const std::vector<std::vector<double>>& trace() const { return trace_; }

 private:
  std::vector<double> total_;
  std::vector<double> round_;
  std::vector<std::vector<double>> trace_;
  double critical_path_s_ = 0.0;
  int rounds_ = 0;
  bool in_round_ = false;
};

}  // namespace bdpgo::solver

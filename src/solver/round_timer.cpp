#include <algorithm>

#include <bdpgo/core/assert.hpp>
#include <bdpgo/solver/round_timer.hpp>

namespace bdpgo::solver {

void RoundTimer::BeginRound() {
  BDPGO_ASSERT(!in_round_, "rounds do not nest");
  std::fill(round_.begin(), round_.end(), 0.0);
  in_round_ = true;
}

void RoundTimer::Record(RobotId robot, double seconds) {
  BDPGO_ASSERT(in_round_ && robot < round_.size(), "record inside a round, for a known robot");
  round_[robot] += seconds;
  total_[robot] += seconds;
}

void RoundTimer::EndRound() {
  BDPGO_ASSERT(in_round_, "end a round that began");
  critical_path_s_ += *std::max_element(round_.begin(), round_.end());
  for (std::size_t r = 0; r < round_.size(); ++r) trace_[r].push_back(round_[r]);
  ++rounds_;
  in_round_ = false;
}

void RoundTimer::Scale(double factor) {
  BDPGO_ASSERT(!in_round_ && factor >= 0.0, "scale between rounds, by a factor of at least 0");
  critical_path_s_ *= factor;
  for (double& t : total_) t *= factor;
  for (auto& robot : trace_) {
    for (double& t : robot) t *= factor;
  }
}

}  // namespace bdpgo::solver

// A discrete-event engine: actions scheduled at simulated times run in time order, and events at
// the same time in the order they were scheduled, so a simulation is deterministic.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace bdpgo {

class EventQueue {
 public:
  using Action = std::function<void()>;

  // Schedules `action` at `time` (≥ now()). Actions may schedule more events.
  void Schedule(double time, Action action);
  // Runs the earliest event if its time is at most `until`, advancing now() to it. Returns false
  // (and runs nothing) when no event is left at or before `until`.
  bool RunNext(double until);
  [[nodiscard]] double now() const { return now_; }
  [[nodiscard]] bool empty() const { return events_.empty(); }

 private:
  struct Event {
    double time;
    std::uint64_t order;
    Action action;
  };
  struct Later {
    bool operator()(const Event& a, const Event& b) const {
      return a.time != b.time ? a.time > b.time : a.order > b.order;
    }
  };

  std::vector<Event> events_;  // a heap ordered by Later: the earliest event at the front
  std::uint64_t scheduled_ = 0;
  double now_ = 0.0;
};

}  // namespace bdpgo

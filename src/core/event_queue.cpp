#include <bdpgo/core/assert.hpp>
#include <bdpgo/core/event_queue.hpp>

namespace bdpgo {

void EventQueue::Schedule(double time, Action action) {
  BDPGO_ASSERT(time >= now_, "events are scheduled in the future");
  events_.push({time, scheduled_++, std::move(action)});
}

bool EventQueue::RunNext(double until) {
  if (events_.empty() || events_.top().time > until) return false;
  // Copy out before popping: the action may schedule events and reorder the heap.
  Event event = events_.top();
  events_.pop();
  now_ = event.time;
  event.action();
  return true;
}

}  // namespace bdpgo

#include <algorithm>
#include <utility>

#include <bdpgo/core/assert.hpp>
#include <bdpgo/core/event_queue.hpp>

namespace bdpgo {

void EventQueue::Schedule(double time, Action action) {
  BDPGO_ASSERT(time >= now_, "events are scheduled in the future");
  events_.push_back({time, scheduled_++, std::move(action)});
  std::push_heap(events_.begin(), events_.end(), Later{});
}

bool EventQueue::RunNext(double until) {
  if (events_.empty() || events_.front().time > until) return false;
  // Move out before running: the action may schedule events and reorder the heap. (A priority
  // queue's top can only be copied, and an action may hold a message's poses.)
  std::pop_heap(events_.begin(), events_.end(), Later{});
  Event event = std::move(events_.back());
  events_.pop_back();
  now_ = event.time;
  event.action();
  return true;
}

}  // namespace bdpgo

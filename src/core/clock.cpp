#include <bdpgo/core/clock.hpp>

#include <bdpgo/core/assert.hpp>

namespace bdpgo {

void ManualClock::AdvanceTo(double time) {
  BDPGO_ASSERT(time >= now_, "a clock never runs backwards");
  now_ = time;
}

}  // namespace bdpgo

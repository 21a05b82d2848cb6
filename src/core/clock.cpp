#include <bdpgo/core/assert.hpp>
#include <bdpgo/core/clock.hpp>

namespace bdpgo {

void ManualClock::AdvanceTo(double time) {
  BDPGO_ASSERT(time >= now_, "a clock never runs backwards");
  now_ = time;
}

}  // namespace bdpgo

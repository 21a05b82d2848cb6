// Drops packets seen before. Every sending process numbers its packets 1, 2, 3, … within its
// incarnation (which grows on every start). Per sender, the window keeps the newest incarnation,
// the highest sequence and which of the kWindow sequences below it arrived, as IPsec does: a
// packet is fresh if it is newer, or inside the window and not seen yet. Older incarnations and
// sequences below the window are refused: UDP on a LAN reorders far less than that.
//
// Limit: a receiver that restarts has no memory, so it accepts the first incarnation it hears
// from each sender; recorded packets of an incarnation older than that one are refused after.
#pragma once

#include <bitset>
#include <cstdint>
#include <map>

#include <bdpgo/core/types.hpp>

namespace bdpgo::net_lcm {

enum class Freshness { kFresh, kReplayed, kOldIncarnation };

class ReplayWindow {
 public:
  static constexpr std::size_t kWindow = 1024;

  // Records the packet if fresh. `role` tells a robot's agent from its front end.
  Freshness Accept(RobotId sender,
                   std::uint8_t role,
                   std::uint64_t incarnation,
                   std::uint64_t sequence);

 private:
  struct Sender {
    std::uint64_t incarnation = 0;
    std::uint64_t highest = 0;
    std::bitset<kWindow> seen;  // bit k: sequence highest − k arrived
  };
  std::map<std::pair<RobotId, std::uint8_t>, Sender> senders_;
};

}  // namespace bdpgo::net_lcm

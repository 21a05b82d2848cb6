#include <bdpgo/net_lcm/replay_window.hpp>

namespace bdpgo::net_lcm {

Freshness ReplayWindow::Accept(RobotId sender,
                               std::uint8_t role,
                               std::uint64_t incarnation,
                               std::uint64_t sequence) {
  auto [it, first] = senders_.try_emplace({sender, role});
  Sender& s = it->second;
  if (!first && incarnation < s.incarnation) return Freshness::kOldIncarnation;
  if (first || incarnation > s.incarnation) {
    s = Sender{incarnation, sequence, {}};
    s.seen.set(0);
    return Freshness::kFresh;
  }
  if (sequence > s.highest) {
    const std::uint64_t shift = sequence - s.highest;
    s.seen = shift >= kWindow ? std::bitset<kWindow>() : s.seen << shift;
    s.seen.set(0);
    s.highest = sequence;
    return Freshness::kFresh;
  }
  const std::uint64_t age = s.highest - sequence;
  if (age >= kWindow || s.seen.test(age)) return Freshness::kReplayed;
  s.seen.set(age);
  return Freshness::kFresh;
}

}  // namespace bdpgo::net_lcm

// Who is in reach, from heartbeats (comm.md §4). A peer is alive while its heartbeats keep
// arriving within the timeout. The sub-swarm is the connected component of the robot in the graph
// of the neighbour lists the heartbeats carry; its main robot is the smallest id. Stale lists make
// the component flicker right after a change, so the main acts only once the component has stayed
// the same for `stable_s` (hysteresis). A peer that restarts (new incarnation) counts as a change.
#pragma once

#include <cstdint>
#include <vector>

#include <bdpgo/core/types.hpp>

namespace bdpgo::swarm {

struct MembershipOptions {
  double peer_timeout_s = 0.5;  // a peer silent this long is gone
  double stable_s = 0.5;        // the component must be unchanged this long before acting
};

class Membership {
 public:
  Membership(RobotId self, std::size_t swarm_size, const MembershipOptions& options);

  void OnHeartbeat(RobotId from,
                   std::uint64_t incarnation,
                   const std::vector<RobotId>& neighbours,
                   double now);
  // Drops silent peers and recomputes the component. Call before reading the state at `now`.
  void Update(double now);

  // Peers heard within the timeout, ascending.
  [[nodiscard]] const std::vector<RobotId>& alive() const { return alive_; }
  [[nodiscard]] bool IsAlive(RobotId robot) const;
  // The sub-swarm, ascending, self included.
  [[nodiscard]] const std::vector<RobotId>& members() const { return members_; }
  [[nodiscard]] RobotId main() const { return members_.front(); }
  // The component has not changed for stable_s.
  [[nodiscard]] bool stable(double now) const;
  // Increases whenever the component changes (a peer restart included).
  [[nodiscard]] std::uint64_t version() const { return version_; }

 private:
  struct Peer {
    bool heard = false;
    double last_heard = 0.0;
    std::uint64_t incarnation = 0;
    std::vector<RobotId> neighbours;
  };
  [[nodiscard]] std::vector<RobotId> Component() const;

  RobotId self_;
  MembershipOptions options_;
  std::vector<Peer> peers_;
  std::vector<RobotId> alive_;
  std::vector<RobotId> members_;
  double changed_at_ = 0.0;
  std::uint64_t version_ = 0;
  bool restarted_peer_ = false;
};

}  // namespace bdpgo::swarm

#include <algorithm>

#include <bdpgo/swarm/membership.hpp>

namespace bdpgo::swarm {

Membership::Membership(RobotId self, std::size_t swarm_size, const MembershipOptions& options)
    : self_(self), options_(options), peers_(swarm_size), members_{self} {
  BDPGO_ASSERT(self < swarm_size, "the robot is one of the swarm");
}

void Membership::OnHeartbeat(RobotId from,
                             std::uint64_t incarnation,
                             const std::vector<RobotId>& neighbours,
                             double now) {
  BDPGO_ASSERT(from < peers_.size() && from != self_, "heartbeats come from other robots");
  Peer& peer = peers_[from];
  if (peer.heard && peer.incarnation != incarnation) restarted_peer_ = true;
  peer.heard = true;
  peer.last_heard = now;
  peer.incarnation = incarnation;
  peer.neighbours = neighbours;
}

bool Membership::IsAlive(RobotId robot) const {
  return std::binary_search(alive_.begin(), alive_.end(), robot);
}

void Membership::Update(double now) {
  alive_.clear();
  for (RobotId r = 0; r < peers_.size(); ++r) {
    if (peers_[r].heard && now - peers_[r].last_heard <= options_.peer_timeout_s)
      alive_.push_back(r);
  }
  std::vector<RobotId> component = Component();
  if (component != members_ || restarted_peer_) {
    members_ = std::move(component);
    changed_at_ = now;
    ++version_;
    restarted_peer_ = false;
  }
}

bool Membership::stable(double now) const { return now - changed_at_ >= options_.stable_s; }

std::vector<RobotId> Membership::Component() const {
  // Breadth-first over: self to every live peer, and each live peer to the robots it lists.
  std::vector<bool> reached(peers_.size(), false);
  std::vector<RobotId> frontier{self_};
  reached[self_] = true;
  std::vector<RobotId> component;
  while (!frontier.empty()) {
    const RobotId r = frontier.back();
    frontier.pop_back();
    component.push_back(r);
    const std::vector<RobotId>& next = r == self_ ? alive_ : peers_[r].neighbours;
    if (r != self_ && !IsAlive(r)) continue;  // a robot known only from lists: no list of its own
    for (RobotId n : next) {
      if (n < reached.size() && !reached[n]) {
        reached[n] = true;
        frontier.push_back(n);
      }
    }
  }
  std::sort(component.begin(), component.end());
  return component;
}

}  // namespace bdpgo::swarm

// The agent's Transport over LCM: swarm messages go out through an LcmLink, and what arrives is
// decoded into messages from the peers' agents and keyframes from this robot's own front end.
// Payloads that do not decode, or come from the wrong role, are counted and logged with the
// sender's id; the agent then validates what the messages say (swarm::ValidateMessage).
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <vector>

#include <bdpgo/net_lcm/lcm_link.hpp>
#include <bdpgo/swarm/transport.hpp>

namespace bdpgo::net_lcm {

template <int D>
struct Inbox {
  std::vector<swarm::Message<D>> messages;     // from the peers' agents
  std::vector<FrontEndKeyframe<D>> keyframes;  // from this robot's front end
  std::optional<FrontEndEnd> end;              // the front end is done
};

template <int D>
class LcmTransport final : public swarm::Transport<D> {
 public:
  // The link must be an agent's (role kAgentRole).
  explicit LcmTransport(std::unique_ptr<LcmLink> link);

  void Send(const swarm::Message<D>& message) override;
  // What arrived since the last call; waits up to `wait` for something.
  Inbox<D> Take(std::chrono::milliseconds wait);

  // Payloads dropped here (the link's own drops are in link().statistics()).
  [[nodiscard]] std::size_t rejected_payloads() const { return rejected_payloads_; }
  [[nodiscard]] std::size_t rejected() const {
    return rejected_payloads_ + link_->statistics().rejected();
  }
  [[nodiscard]] const LcmLink& link() const { return *link_; }

 private:
  void Sort(Delivery delivery, Inbox<D>* inbox);
  void Reject(const Delivery& delivery, const std::string& why);

  std::unique_ptr<LcmLink> link_;
  std::size_t rejected_payloads_ = 0;
};

}  // namespace bdpgo::net_lcm

// How an agent reaches the others. The agent hands every outgoing message to its Transport; the
// runtime that owns the transport (the simulator, or the LCM process) hands every incoming one to
// Agent::Receive. A transport may lose, delay or reorder messages; the agent copes.
#pragma once

#include <bdpgo/swarm/messages.hpp>

namespace bdpgo::swarm {

template <int D>
class Transport {
 public:
  virtual ~Transport() = default;
  // Sends to message.target, or to every robot in reach for kBroadcast. Never blocks for long.
  virtual void Send(const Message<D>& message) = 0;
};

}  // namespace bdpgo::swarm

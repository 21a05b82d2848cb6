// One process's connection to the swarm's LCM multicast group (comm.md §3–§5): it publishes
// payloads as packets (msgs/packet_t.lcm), chunked past `chunk_bytes` and repaired by NACK, signed
// with the swarm key if there is one; a single handler thread receives, checks and reassembles
// the packets of others and queues the whole payloads for the process to take. Payload bytes
// are opaque here: LcmTransport (the agent) and bdpgo replay (the front end) encode them.
//
// A packet is dropped, and counted, when it is the process's own, for another robot, from a
// robot outside the swarm, malformed, unsigned or badly signed (with a key), or a replay.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <bdpgo/core/status.hpp>
#include <bdpgo/core/types.hpp>
#include <bdpgo/net_lcm/chunking.hpp>
#include <bdpgo/net_lcm/swarm_key.hpp>
#include <bdpgo/net_lcm/wire_codec.hpp>

namespace bdpgo::net_lcm {

inline constexpr std::uint8_t kAgentRole = 0;
inline constexpr std::uint8_t kFrontEndRole = 1;

struct LinkOptions {
  // e.g. udpm://239.255.76.67:7667?ttl=1&recv_buf_size=4194304 (docs/net_lcm.md). LCM's
  // defaults lose large messages: recv_buf_size is added when the URL has none.
  std::string url = "udpm://239.255.76.67:7667?ttl=1";
  RobotId robot = 0;
  std::uint8_t role = kAgentRole;
  std::size_t swarm_size = 1;  // packets from robots ≥ this are dropped
  std::string channel_prefix = "BDPGO_";
  std::size_t chunk_bytes = 1300;  // payload bytes per datagram (comm.md §5)
  int queue_capacity = 10000;      // per LCM subscription
  std::vector<WireKind> kinds;     // the channels to listen to; empty: all
  ReassemblyOptions reassembly;
  double outbox_retain_s = 15.0;  // how long chunked messages are kept to answer NACKs
  std::size_t outbox_bytes = 64u << 20;
  std::optional<SwarmKey> key;
  // Drops this fraction of outgoing packets on purpose (seeded): loss experiments and tests on
  // a network that loses nothing.
  double send_loss = 0.0;
  std::uint64_t seed = 1;
  [[nodiscard]] Status Validate() const;
};

// A payload from a peer, as it arrived.
struct Delivery {
  RobotId sender = 0;
  RobotId target = 0;  // kBroadcast or this robot
  std::uint8_t role = kAgentRole;
  std::uint64_t incarnation = 0;
  WireKind kind = WireKind::kHeartbeat;
  std::vector<std::uint8_t> bytes;
};

struct LinkStatistics {
  std::size_t packets_sent = 0;
  std::size_t packets_dropped_on_purpose = 0;  // send_loss
  std::size_t bytes_sent = 0;
  std::size_t messages_sent = 0;
  std::size_t chunks_resent = 0;
  std::size_t packets_received = 0;
  std::size_t bytes_received = 0;
  std::size_t messages_received = 0;
  std::size_t ignored_own = 0;
  std::size_t ignored_other_target = 0;
  std::size_t rejected_malformed = 0;        // undecodable packets, robots outside the swarm
  std::size_t rejected_unauthenticated = 0;  // no MAC or a wrong one (with a key)
  std::size_t rejected_replayed = 0;
  std::size_t nacks_sent = 0;
  std::size_t messages_abandoned = 0;  // chunked messages never completed
  // What was dropped last, with the sender: for the log and the report.
  std::string last_rejected;
  [[nodiscard]] std::size_t rejected() const {
    return rejected_malformed + rejected_unauthenticated + rejected_replayed;
  }
};

class LcmLink {
 public:
  // Joins the group and starts the handler thread; an error names a bad option or why LCM
  // could not start (e.g. no multicast route).
  static Result<std::unique_ptr<LcmLink>> Create(const LinkOptions& options);
  ~LcmLink();  // stops the thread
  LcmLink(const LcmLink&) = delete;
  LcmLink& operator=(const LcmLink&) = delete;

  // Thread-safe; never waits for the network.
  void Publish(WireKind kind, RobotId target, std::vector<std::uint8_t> payload);
  // The payloads received since the last call, in arrival order; waits up to `wait` for one.
  std::vector<Delivery> Take(std::chrono::milliseconds wait);
  [[nodiscard]] LinkStatistics statistics() const;
  [[nodiscard]] std::uint64_t incarnation() const;
  [[nodiscard]] const LinkOptions& options() const;

 private:
  struct State;
  explicit LcmLink(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

// Adds recv_buf_size=4194304 to an LCM UDP multicast URL without one.
std::string WithReceiveBuffer(const std::string& url);

// The udpm URL with its port and ttl replaced (port 0, ttl −1: left as they are); an error for
// a URL that is not udpm://GROUP[:PORT][?…] or values out of range.
Result<std::string> WithPortAndTtl(const std::string& url, int port, int ttl);

}  // namespace bdpgo::net_lcm

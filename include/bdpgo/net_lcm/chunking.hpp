// Large messages over lossy multicast (comm.md §2.3): a message larger than one datagram is sent
// as chunks of at most `chunk_bytes`; the receiver puts them back together and, after a short
// silence, asks for the chunks it misses with a NACK; the sender answers from an outbox of its
// recent chunked messages. Without this, one lost IP fragment drops a whole LCM message, and
// unfinished reassemblies fill the kernel's fragment memory. Both halves are plain logic with
// the time passed in, so they are tested without a network.
#pragma once

#include <compare>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include <bdpgo/core/status.hpp>
#include <bdpgo/core/types.hpp>
#include <bdpgo/net_lcm/wire_codec.hpp>

namespace bdpgo::net_lcm {

// Senders chunk at no less than this (LinkOptions checks it), so a message of n bytes has at
// most n / kMinChunkBytes + 1 chunks: a receiver refuses claims of more before allocating.
inline constexpr std::size_t kMinChunkBytes = 64;

// The chunks of `message`, each at most `chunk_bytes` long (one empty chunk for an empty message).
std::vector<std::span<const std::uint8_t>> SplitIntoChunks(std::span<const std::uint8_t> message,
                                                           std::size_t chunk_bytes);

// Which message a chunk belongs to.
struct MessageKey {
  RobotId sender = 0;
  std::uint8_t role = 0;
  std::uint64_t incarnation = 0;
  std::uint64_t message_id = 0;
  auto operator<=>(const MessageKey&) const = default;
};

struct Chunk {
  std::uint32_t index = 0;
  std::uint32_t count = 1;
  std::uint32_t message_size = 0;  // bytes of the whole message
  std::span<const std::uint8_t> data;
};

struct ReassemblyOptions {
  double nack_delay_s = 0.1;  // silence on a message before its missing chunks are asked for
  int max_nack_rounds = 30;
  double give_up_s = 15.0;                    // a message unfinished this long is dropped
  std::size_t max_message_bytes = 16u << 20;  // LCM's own limit (comm.md §5)
  std::size_t max_pending_bytes = 64u << 20;  // over all unfinished messages
  [[nodiscard]] Status Validate() const;
};

struct ReassemblyStatistics {
  std::size_t completed = 0;
  std::size_t duplicates = 0;  // chunks of messages complete or chunks held already
  std::size_t abandoned = 0;
  std::size_t nacks = 0;
  std::size_t rejected = 0;  // chunks inconsistent with their message or over the limits
};

class Reassembler {
 public:
  explicit Reassembler(const ReassemblyOptions& options) : options_(options) {}

  // The whole message when `chunk` completes it; nothing while chunks are missing; an error
  // naming the problem when the chunk contradicts its message or the limits.
  Result<std::optional<std::vector<std::uint8_t>>> Add(const MessageKey& key,
                                                       const Chunk& chunk,
                                                       double now);
  // The NACKs due at `now`, one per unfinished message silent for nack_delay_s (or whose last
  // chunk, or the last one a NACK asked for, came); drops the messages past give_up_s or
  // max_nack_rounds.
  std::vector<Nack> DueNacks(double now);

  [[nodiscard]] const ReassemblyStatistics& statistics() const { return statistics_; }
  [[nodiscard]] std::size_t pending_messages() const { return pending_.size(); }

 private:
  struct Pending {
    std::uint32_t message_size = 0;
    std::vector<std::vector<std::uint8_t>> chunks;
    std::vector<bool> received;
    std::uint32_t missing = 0;
    std::size_t bytes = 0;
    double started = 0.0;
    double last_activity = 0.0;
    int nack_rounds = 0;
    std::uint32_t last_asked = 0;  // the last chunk of the message, then of the last NACK
  };
  using PendingIt = std::map<MessageKey, Pending>::iterator;
  // What a chunk gives: the whole message it completes, or none (a repeat, or a message still
  // missing chunks).
  using MaybeMessage = std::optional<std::vector<std::uint8_t>>;

  Status Check(const Chunk& chunk, const Pending* pending) const;
  // Starts the message `chunk` is the first arrival of, or an error when the limit on
  // unfinished messages' bytes leaves no room for it.
  Result<PendingIt> Start(const MessageKey& key, const Chunk& chunk, double now);
  // Stores a chunk not received before; an error when it overflows its message.
  Status Store(const Chunk& chunk, Pending* pending);
  // The message of `it`, whose chunks have all come, or an error when they add up to less
  // than it; forgets it either way.
  Result<std::vector<std::uint8_t>> Finish(PendingIt it, const MessageKey& key, double now);
  void Forget(PendingIt it);
  void ExpireCompleted(double now);

  ReassemblyOptions options_;
  std::map<MessageKey, Pending> pending_;
  std::size_t pending_bytes_ = 0;
  // Messages completed recently, so their late chunks (answers to another robot's NACK) are
  // recognised as duplicates rather than started again.
  std::map<MessageKey, double> completed_;
  std::deque<std::pair<double, MessageKey>> completed_order_;
  ReassemblyStatistics statistics_;
};

// The sender's copies of its recent chunked messages, to answer NACKs from.
class Outbox {
 public:
  struct Entry {
    WireKind kind = WireKind::kHeartbeat;
    RobotId target = 0;
    std::vector<std::uint8_t> message;
    double at = 0.0;
  };
  Outbox(double retain_s, std::size_t max_bytes) : retain_s_(retain_s), max_bytes_(max_bytes) {}

  void Keep(std::uint64_t message_id, Entry entry);
  // The message, if still kept.
  [[nodiscard]] const Entry* Find(std::uint64_t message_id) const;
  void Expire(double now);
  [[nodiscard]] std::size_t size() const { return kept_.size(); }

 private:
  double retain_s_;
  std::size_t max_bytes_;
  std::map<std::uint64_t, Entry> kept_;  // ids grow, so the first is the oldest
  std::size_t bytes_ = 0;
};

}  // namespace bdpgo::net_lcm

#include <atomic>
#include <condition_variable>
#include <functional>
#include <lcm/lcm-cpp.hpp>
#include <mutex>
#include <optional>
#include <regex>
#include <span>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/core/rng.hpp>
#include <bdpgo/net_lcm/lcm_link.hpp>
#include <bdpgo/net_lcm/replay_window.hpp>
#include <bdpgo/swarm/messages.hpp>

#include "bdpgo_lcm/packet_t.hpp"

namespace bdpgo::net_lcm {
namespace {

using bdpgo_lcm::packet_t;

constexpr int kHandleTimeoutMs = 10;
constexpr std::size_t kLoggedRejections = 10;  // then only counted

// Bytes of an encoded packet with no data; its last four are `size`, big-endian (LCM's order).
std::size_t HeaderBytes() {
  const packet_t empty{};
  return static_cast<std::size_t>(empty.getEncodedSize());
}

std::uint32_t BigEndian32(const std::uint8_t* bytes) {
  return (std::uint32_t{bytes[0]} << 24) | (std::uint32_t{bytes[1]} << 16) |
         (std::uint32_t{bytes[2]} << 8) | std::uint32_t{bytes[3]};
}

std::uint64_t NewIncarnation() {
  // Wall-clock nanoseconds: a restarted process has a larger one than before.
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

}  // namespace

std::string WithReceiveBuffer(const std::string& url) {
  if (url.rfind("udpm://", 0) != 0 || url.find("recv_buf_size") != std::string::npos) return url;
  return url + (url.find('?') == std::string::npos ? "?" : "&") + "recv_buf_size=4194304";
}

Result<std::string> WithPortAndTtl(const std::string& url, int port, int ttl) {
  const std::regex udpm(R"(udpm://([^:?]+)(:([0-9]+))?(\?(.*))?)");
  std::smatch parts;
  if (!std::regex_match(url, parts, udpm))
    return Status::InvalidArgument(fmt::format("--url {}: not udpm://GROUP[:PORT][?OPTIONS]", url));
  if (port < 0 || port > 65535)
    return Status::InvalidArgument(fmt::format("--port {}: not a port", port));
  if (ttl < -1 || ttl > 255)
    return Status::InvalidArgument(fmt::format("--ttl {}: must be in 0…255", ttl));
  std::string result = "udpm://" + parts[1].str();
  if (port > 0) {
    result += ":" + std::to_string(port);
  } else if (parts[3].matched) {
    result += ":" + parts[3].str();
  }
  std::vector<std::string> options;
  const std::string query = parts[5].str();
  for (std::size_t start = 0; start < query.size();) {
    const std::size_t end = std::min(query.find('&', start), query.size());
    const std::string option = query.substr(start, end - start);
    if (!option.empty() && !(ttl >= 0 && option.rfind("ttl=", 0) == 0)) options.push_back(option);
    start = end + 1;
  }
  if (ttl >= 0) options.insert(options.begin(), "ttl=" + std::to_string(ttl));
  for (std::size_t i = 0; i < options.size(); ++i) result += (i == 0 ? "?" : "&") + options[i];
  return result;
}

Status LinkOptions::Validate() const {
  if (url.empty()) return Status::InvalidArgument("--url: empty");
  if (swarm_size < 1 || swarm_size > KeyframeId::kMaxRobot + 1)
    return Status::InvalidArgument(fmt::format("--robots {}: must be in 1…256", swarm_size));
  if (robot >= swarm_size) {
    return Status::InvalidArgument(
        fmt::format("--id {}: not one of the swarm's robots 0…{}", robot, swarm_size - 1));
  }
  if (role != kAgentRole && role != kFrontEndRole) return Status::InvalidArgument("link role");
  if (!std::regex_match(channel_prefix, std::regex("[A-Za-z0-9_]+")))
    return Status::InvalidArgument(
        fmt::format("--channel-prefix {}: letters, digits and underscores only", channel_prefix));
  if (chunk_bytes < kMinChunkBytes || chunk_bytes > 60000) {
    return Status::InvalidArgument(
        fmt::format("--chunk-bytes {}: must be in {}…60000", chunk_bytes, kMinChunkBytes));
  }
  if (queue_capacity < 1) return Status::InvalidArgument("LCM queue capacity: must be ≥ 1");
  if (!(send_loss >= 0.0 && send_loss < 1.0))
    return Status::InvalidArgument(fmt::format("send loss {}: must be in [0, 1)", send_loss));
  if (!(outbox_retain_s > 0.0) || outbox_bytes == 0)
    return Status::InvalidArgument("outbox: must keep messages for some time and bytes");
  return reassembly.Validate();
}

struct LcmLink::State {
  State(const LinkOptions& o, std::uint64_t incarnation_value)
      : options(o),
        lcm(WithReceiveBuffer(o.url)),
        incarnation(incarnation_value),
        header_bytes(HeaderBytes()),
        outbox(o.outbox_retain_s, o.outbox_bytes),
        loss_rng(o.seed),
        reassembler(o.reassembly) {}

  std::string Channel(WireKind kind) const { return options.channel_prefix + ChannelSuffix(kind); }
  void Count(const std::function<void(LinkStatistics&)>& update) {
    const std::lock_guard lock(stats_mutex);
    update(stats);
  }
  void Reject(std::size_t LinkStatistics::*counter, std::string why) {
    std::size_t total = 0;
    {
      const std::lock_guard lock(stats_mutex);
      ++(stats.*counter);
      total = stats.rejected();
      stats.last_rejected = why;
    }
    if (total <= kLoggedRejections) {
      spdlog::warn("robot {}: dropped a packet: {}{}",
                   options.robot,
                   why,
                   total == kLoggedRejections ? " (further drops are only counted)" : "");
    }
  }

  // --- Sending (any thread, under send_mutex) ---
  void SendPacket(WireKind kind,
                  RobotId target,
                  std::uint64_t message_id,
                  std::uint32_t index,
                  std::uint32_t count,
                  std::size_t message_size,
                  std::span<const std::uint8_t> data);
  void SendChunks(WireKind kind,
                  RobotId target,
                  std::uint64_t message_id,
                  std::span<const std::uint8_t> message,
                  const std::vector<std::uint32_t>* only);

  // --- Receiving (the handler thread) ---
  // A datagram, decoded up to its signed bytes, with the MAC trailer after them.
  struct ReceivedPacket {
    std::span<const std::uint8_t> datagram;
    std::size_t signed_bytes = 0;  // the LCM header and the packet's data
    packet_t packet;
    [[nodiscard]] std::size_t trailer_bytes() const { return datagram.size() - signed_bytes; }
  };
  // A packet passes each check in turn; each one that fails it counts (and logs) why it is
  // dropped and returns false (nullopt).
  void OnPacket(const lcm::ReceiveBuffer* buffer, const std::string& channel);
  std::optional<ReceivedPacket> Decode(std::span<const std::uint8_t> datagram,
                                       const std::string& channel);
  bool IsForThisRobot(const packet_t& p, const std::string& channel);  // well addressed, to us
  bool IsAuthentic(const ReceivedPacket& received, const std::string& channel);
  bool ComesFromAPeer(const packet_t& p, const std::string& channel);  // not our own echo
  bool IsFresh(const packet_t& p);                                     // not a replay
  // A checked packet to its handler: a NACK, a whole message, or a chunk to reassemble.
  void Route(packet_t p);
  void OnNack(const packet_t& packet);
  void Deliver(const packet_t& packet, std::vector<std::uint8_t> bytes);
  void Run();

  LinkOptions options;
  lcm::LCM lcm;
  std::uint64_t incarnation;
  std::size_t header_bytes;
  SteadyClock clock;

  std::mutex send_mutex;
  std::uint64_t next_sequence = 1;
  std::uint64_t next_message_id = 1;
  Outbox outbox;
  Rng loss_rng;
  std::vector<std::uint8_t> send_buffer;

  Reassembler reassembler;
  ReplayWindow window;

  std::mutex inbox_mutex;
  std::condition_variable inbox_ready;
  std::vector<Delivery> inbox;

  mutable std::mutex stats_mutex;
  LinkStatistics stats;

  std::atomic<bool> stop{false};
  std::thread thread;
};

void LcmLink::State::SendPacket(WireKind kind,
                                RobotId target,
                                std::uint64_t message_id,
                                std::uint32_t index,
                                std::uint32_t count,
                                std::size_t message_size,
                                std::span<const std::uint8_t> data) {
  packet_t p;
  p.sender = static_cast<std::int32_t>(options.robot);
  p.target = target == swarm::kBroadcast ? -1 : static_cast<std::int32_t>(target);
  p.role = static_cast<std::int8_t>(options.role);
  p.incarnation = static_cast<std::int64_t>(incarnation);
  p.sequence = static_cast<std::int64_t>(next_sequence++);
  p.kind = static_cast<std::int8_t>(kind);
  p.message_id = static_cast<std::int64_t>(message_id);
  p.chunk_index = static_cast<std::int32_t>(index);
  p.chunk_count = static_cast<std::int32_t>(count);
  p.message_size = static_cast<std::int32_t>(message_size);
  p.size = static_cast<std::int32_t>(data.size());
  p.data.assign(data.begin(), data.end());
  const auto encoded = static_cast<std::size_t>(p.getEncodedSize());
  send_buffer.resize(encoded + (options.key ? kMacBytes : 0));
  p.encode(send_buffer.data(), 0, static_cast<int>(encoded));
  if (options.key) {
    const Mac mac = options.key->Sign(std::span(send_buffer.data(), encoded));
    std::copy(mac.begin(), mac.end(), send_buffer.begin() + static_cast<std::ptrdiff_t>(encoded));
  }
  if (options.send_loss > 0.0 && loss_rng.Uniform() < options.send_loss) {
    return Count([](LinkStatistics& s) { ++s.packets_dropped_on_purpose; });
  }
  lcm.publish(Channel(kind), send_buffer.data(), static_cast<unsigned>(send_buffer.size()));
  Count([&](LinkStatistics& s) {
    ++s.packets_sent;
    s.bytes_sent += send_buffer.size();
  });
}

void LcmLink::State::SendChunks(WireKind kind,
                                RobotId target,
                                std::uint64_t message_id,
                                std::span<const std::uint8_t> message,
                                const std::vector<std::uint32_t>* only) {
  const auto chunks = SplitIntoChunks(message, options.chunk_bytes);
  const auto count = static_cast<std::uint32_t>(chunks.size());
  const auto send = [&](std::uint32_t i) {
    SendPacket(kind, target, message_id, i, count, message.size(), chunks[i]);
  };
  if (!only) {
    for (std::uint32_t i = 0; i < count; ++i) send(i);
    return;
  }
  std::size_t resent = 0;
  for (std::uint32_t i : *only) {
    if (i >= count) continue;
    send(i);
    ++resent;
  }
  Count([&](LinkStatistics& s) { s.chunks_resent += resent; });
}

void LcmLink::State::OnPacket(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
  const std::span datagram(static_cast<const std::uint8_t*>(buffer->data), buffer->data_size);
  Count([&](LinkStatistics& s) {
    ++s.packets_received;
    s.bytes_received += datagram.size();
  });
  std::optional<ReceivedPacket> received = Decode(datagram, channel);
  if (!received) return;
  const packet_t& p = received->packet;
  // Authenticated before the own-packet check, so a forgery in our name is counted too.
  if (!IsForThisRobot(p, channel) || !IsAuthentic(*received, channel) ||
      !ComesFromAPeer(p, channel) || !IsFresh(p)) {
    return;
  }
  Route(std::move(received->packet));
}

std::optional<LcmLink::State::ReceivedPacket> LcmLink::State::Decode(
    std::span<const std::uint8_t> datagram, const std::string& channel) {
  // LCM would allocate `size` bytes before checking them: check against the datagram first.
  const std::size_t length = datagram.size();
  const std::size_t data_size =
      length >= header_bytes ? BigEndian32(datagram.data() + header_bytes - 4) : 0;
  if (length < header_bytes || data_size > length - header_bytes) {
    Reject(&LinkStatistics::rejected_malformed,
           fmt::format("a {}-byte datagram on {} is not a packet", length, channel));
    return std::nullopt;
  }
  ReceivedPacket received{
      .datagram = datagram, .signed_bytes = header_bytes + data_size, .packet = {}};
  const std::size_t trailer = received.trailer_bytes();
  if (received.packet.decode(datagram.data(), 0, static_cast<int>(received.signed_bytes)) < 0 ||
      (trailer != 0 && trailer != kMacBytes)) {
    Reject(&LinkStatistics::rejected_malformed,
           fmt::format("a datagram on {} does not decode as a packet", channel));
    return std::nullopt;
  }
  return received;
}

bool LcmLink::State::IsForThisRobot(const packet_t& p, const std::string& channel) {
  const std::optional<WireKind> kind = KindFromByte(p.kind);
  const bool known_robot = p.sender >= 0 && static_cast<std::size_t>(p.sender) < options.swarm_size;
  const bool known_target =
      p.target == -1 || (p.target >= 0 && static_cast<std::size_t>(p.target) < options.swarm_size);
  if (!kind || Channel(*kind) != channel || !known_robot || !known_target ||
      (p.role != kAgentRole && p.role != kFrontEndRole) || p.incarnation <= 0 || p.sequence <= 0) {
    Reject(&LinkStatistics::rejected_malformed,
           fmt::format("a packet on {} names robot {} (target {}, role {}, kind {}) "
                       "outside the swarm's {} robots or the known kinds",
                       channel,
                       p.sender,
                       p.target,
                       p.role,
                       p.kind,
                       options.swarm_size));
    return false;
  }
  if (p.target != -1 && static_cast<RobotId>(p.target) != options.robot) {
    Count([](LinkStatistics& s) { ++s.ignored_other_target; });
    return false;
  }
  return true;
}

bool LcmLink::State::IsAuthentic(const ReceivedPacket& received, const std::string& channel) {
  if (!options.key) return true;
  const std::span datagram = received.datagram;
  const bool has_mac = received.trailer_bytes() == kMacBytes;
  if (has_mac && options.key->Verify(datagram.first(received.signed_bytes),
                                     datagram.subspan(received.signed_bytes, kMacBytes))) {
    return true;
  }
  Reject(&LinkStatistics::rejected_unauthenticated,
         fmt::format("a packet claiming to be from robot {} on {} has {}",
                     received.packet.sender,
                     channel,
                     has_mac ? "a wrong MAC" : "no MAC"));
  return false;
}

bool LcmLink::State::ComesFromAPeer(const packet_t& p, const std::string& channel) {
  if (static_cast<RobotId>(p.sender) != options.robot || p.role != options.role) return true;
  if (static_cast<std::uint64_t>(p.incarnation) == incarnation) {
    Count([](LinkStatistics& s) { ++s.ignored_own; });
  } else {
    Reject(&LinkStatistics::rejected_malformed,
           fmt::format("another process sends as robot {} on {} (incarnation {}, ours {})",
                       p.sender,
                       channel,
                       p.incarnation,
                       incarnation));
  }
  return false;
}

bool LcmLink::State::IsFresh(const packet_t& p) {
  const Freshness freshness = window.Accept(static_cast<RobotId>(p.sender),
                                            static_cast<std::uint8_t>(p.role),
                                            static_cast<std::uint64_t>(p.incarnation),
                                            static_cast<std::uint64_t>(p.sequence));
  if (freshness == Freshness::kFresh) return true;
  Reject(&LinkStatistics::rejected_replayed,
         fmt::format("robot {} sent packet {} of incarnation {} before ({})",
                     p.sender,
                     p.sequence,
                     p.incarnation,
                     freshness == Freshness::kReplayed ? "replayed" : "old incarnation"));
  return false;
}

void LcmLink::State::Route(packet_t p) {
  if (KindFromByte(p.kind) == WireKind::kNack) return OnNack(p);
  if (p.chunk_count == 1 && p.chunk_index == 0 && p.message_size == p.size) {
    return Deliver(p, std::move(p.data));
  }
  const auto sender = static_cast<RobotId>(p.sender);
  if (p.chunk_count < 1 || p.chunk_index < 0 || p.message_size < 0) {
    return Reject(
        &LinkStatistics::rejected_malformed,
        fmt::format("robot {} sent chunk {} of {}", sender, p.chunk_index, p.chunk_count));
  }
  const MessageKey key{sender,
                       static_cast<std::uint8_t>(p.role),
                       static_cast<std::uint64_t>(p.incarnation),
                       static_cast<std::uint64_t>(p.message_id)};
  const Chunk chunk{static_cast<std::uint32_t>(p.chunk_index),
                    static_cast<std::uint32_t>(p.chunk_count),
                    static_cast<std::uint32_t>(p.message_size),
                    p.data};
  Result<std::optional<std::vector<std::uint8_t>>> whole = reassembler.Add(key, chunk, clock.Now());
  if (!whole.ok()) {
    return Reject(
        &LinkStatistics::rejected_malformed,
        fmt::format("robot {}'s message {}: {}", sender, p.message_id, whole.status().message()));
  }
  if (whole->has_value()) Deliver(p, std::move(**whole));
}

void LcmLink::State::OnNack(const packet_t& packet) {
  Result<Nack> nack = DecodeNack(packet.data);
  if (!nack.ok()) {
    return Reject(&LinkStatistics::rejected_malformed,
                  fmt::format("robot {}: {}", packet.sender, nack.status().message()));
  }
  if (nack->origin != options.robot || nack->origin_role != options.role ||
      nack->origin_incarnation != incarnation)
    return;  // about another robot's message: its sender answers
  const std::lock_guard lock(send_mutex);
  const Outbox::Entry* kept = outbox.Find(nack->message_id);
  if (!kept) return;  // too old: the agent's anti-entropy recovers what it carried
  SendChunks(kept->kind, kept->target, nack->message_id, kept->message, &nack->missing);
}

void LcmLink::State::Deliver(const packet_t& packet, std::vector<std::uint8_t> bytes) {
  Delivery d;
  d.sender = static_cast<RobotId>(packet.sender);
  d.target = packet.target == -1 ? swarm::kBroadcast : static_cast<RobotId>(packet.target);
  d.role = static_cast<std::uint8_t>(packet.role);
  d.incarnation = static_cast<std::uint64_t>(packet.incarnation);
  d.kind = static_cast<WireKind>(packet.kind);
  d.bytes = std::move(bytes);
  Count([](LinkStatistics& s) { ++s.messages_received; });
  {
    const std::lock_guard lock(inbox_mutex);
    inbox.push_back(std::move(d));
  }
  inbox_ready.notify_one();
}

void LcmLink::State::Run() {
  while (!stop.load()) {
    lcm.handleTimeout(kHandleTimeoutMs);
    const double now = clock.Now();
    for (const Nack& nack : reassembler.DueNacks(now)) {
      const std::vector<std::uint8_t> bytes = EncodeNack(nack);
      const std::lock_guard lock(send_mutex);
      SendChunks(WireKind::kNack, nack.origin, next_message_id++, bytes, nullptr);
    }
    const ReassemblyStatistics& r = reassembler.statistics();
    Count([&](LinkStatistics& s) {
      s.nacks_sent = r.nacks;
      s.messages_abandoned = r.abandoned;
    });
    const std::lock_guard lock(send_mutex);
    outbox.Expire(now);
  }
}

LcmLink::LcmLink(std::unique_ptr<State> state) : state_(std::move(state)) {}

LcmLink::~LcmLink() {
  state_->stop.store(true);
  if (state_->thread.joinable()) state_->thread.join();
}

Result<std::unique_ptr<LcmLink>> LcmLink::Create(const LinkOptions& options) {
  BDPGO_RETURN_IF_ERROR(options.Validate());
  auto state = std::make_unique<State>(options, NewIncarnation());
  if (!state->lcm.good()) {
    return Status::IoError(fmt::format(
        "LCM cannot open {}: without a multicast route LCM fails (as root: `ip route add "
        "224.0.0.0/4 dev lo` for one host), see docs/net_lcm.md",
        WithReceiveBuffer(options.url)));
  }
  std::vector<WireKind> kinds = options.kinds;
  if (kinds.empty()) {
    for (int k = 1; k <= kNumWireKinds; ++k) kinds.push_back(static_cast<WireKind>(k));
  }
  if (std::find(kinds.begin(), kinds.end(), WireKind::kNack) == kinds.end())
    kinds.push_back(WireKind::kNack);  // the chunked messages we send need their NACKs
  State* raw = state.get();
  for (WireKind kind : kinds) {
    lcm::Subscription* subscription = raw->lcm.subscribeFunction(
        raw->Channel(kind),
        +[](const lcm::ReceiveBuffer* buffer, const std::string& channel, State* self) {
          self->OnPacket(buffer, channel);
        },
        raw);
    subscription->setQueueCapacity(options.queue_capacity);
  }
  raw->thread = std::thread([raw] { raw->Run(); });
  return std::unique_ptr<LcmLink>(new LcmLink(std::move(state)));
}

void LcmLink::Publish(WireKind kind, RobotId target, std::vector<std::uint8_t> payload) {
  State& s = *state_;
  const std::lock_guard lock(s.send_mutex);
  const std::uint64_t id = s.next_message_id++;
  s.SendChunks(kind, target, id, payload, nullptr);
  s.Count([](LinkStatistics& st) { ++st.messages_sent; });
  if (payload.size() > s.options.chunk_bytes)
    s.outbox.Keep(id, Outbox::Entry{kind, target, std::move(payload), s.clock.Now()});
}

std::vector<Delivery> LcmLink::Take(std::chrono::milliseconds wait) {
  State& s = *state_;
  std::unique_lock lock(s.inbox_mutex);
  s.inbox_ready.wait_for(lock, wait, [&] { return !s.inbox.empty(); });
  std::vector<Delivery> taken;
  taken.swap(s.inbox);
  return taken;
}

LinkStatistics LcmLink::statistics() const {
  const std::lock_guard lock(state_->stats_mutex);
  return state_->stats;
}

std::uint64_t LcmLink::incarnation() const { return state_->incarnation; }

const LinkOptions& LcmLink::options() const { return state_->options; }

}  // namespace bdpgo::net_lcm

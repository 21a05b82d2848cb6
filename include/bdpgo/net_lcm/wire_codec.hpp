// The bytes of bdpgo's swarm messages inside an LCM packet (msgs/packet_t.lcm). A compact
// little-endian encoding of our own rather than nested LCM types: LCM's generated decoders
// allocate whatever length a packet claims before checking it, and these bytes may come from
// anyone on the multicast group. Decoding checks every count against the bytes left and every
// pose-carrying message against the swarm's dimension; what the values mean is checked after
// decoding by swarm::ValidateMessage.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <bdpgo/core/status.hpp>
#include <bdpgo/swarm/messages.hpp>

namespace bdpgo::net_lcm {

// The payload types; each has its own LCM channel, `<prefix><suffix>`.
enum class WireKind : std::uint8_t {
  kHeartbeat = 1,
  kKeyframes,
  kPull,
  kPartition,
  kDpgoStart,
  kPoseShare,
  kDpgoDone,
  kNack,              // chunks of a large message that a receiver misses
  kFrontEndKeyframe,  // from the robot's front end (bdpgo replay) to its agent
  kFrontEndEnd,
};
inline constexpr int kNumWireKinds = 10;
const char* ChannelSuffix(WireKind kind);
// The kind a packet's byte names, if it names one.
std::optional<WireKind> KindFromByte(int value);

// Asks the sender of a chunked message to send the listed chunks again.
struct Nack {
  RobotId origin = 0;  // the sender of the message
  std::uint8_t origin_role = 0;
  std::uint64_t origin_incarnation = 0;
  std::uint64_t message_id = 0;
  std::vector<std::uint32_t> missing;  // chunk indices, ascending
};

// A keyframe of the robot's own, with its edges to earlier keyframes, as a front end makes it.
template <int D>
struct FrontEndKeyframe {
  KeyframeId id;
  Pose<D> pose;
  std::vector<swarm::EdgeRecord<D>> edges;
};

// The front end has made every keyframe it will make.
struct FrontEndEnd {
  std::uint64_t keyframes = 0;
};

template <int D>
WireKind KindOf(const swarm::Payload<D>& payload);
template <int D>
std::vector<std::uint8_t> EncodePayload(const swarm::Payload<D>& payload);
// `kind` must be one of the agents' kinds (kHeartbeat … kDpgoDone).
template <int D>
Result<swarm::Payload<D>> DecodePayload(WireKind kind, std::span<const std::uint8_t> bytes);

std::vector<std::uint8_t> EncodeNack(const Nack& nack);
Result<Nack> DecodeNack(std::span<const std::uint8_t> bytes);

template <int D>
std::vector<std::uint8_t> EncodeFrontEndKeyframe(const FrontEndKeyframe<D>& keyframe);
template <int D>
Result<FrontEndKeyframe<D>> DecodeFrontEndKeyframe(std::span<const std::uint8_t> bytes);

std::vector<std::uint8_t> EncodeFrontEndEnd(const FrontEndEnd& end);
Result<FrontEndEnd> DecodeFrontEndEnd(std::span<const std::uint8_t> bytes);

}  // namespace bdpgo::net_lcm

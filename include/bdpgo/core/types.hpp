// Identifiers shared by every module.
#pragma once

#include <compare>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <string_view>

#include <bdpgo/core/assert.hpp>

namespace bdpgo {

using RobotId = std::uint32_t;
using SequenceId = std::uint64_t;
// Dense position of a vertex or edge inside one PoseGraph.
using VertexIndex = std::uint32_t;
using EdgeIndex = std::uint32_t;
inline constexpr VertexIndex kInvalidVertex = std::numeric_limits<VertexIndex>::max();

// A keyframe's global name: the robot that made it and its sequence number on that robot, packed
// into 64 bits as robot << 56 | sequence. Robot 0 keyframes therefore keep the plain ids of
// single-robot g2o files, and the packing matches the top-byte robot tag of GTSAM symbols.
class KeyframeId {
 public:
  static constexpr int kSequenceBits = 56;
  static constexpr SequenceId kMaxSequence = (SequenceId{1} << kSequenceBits) - 1;
  static constexpr RobotId kMaxRobot = 255;

  constexpr KeyframeId() = default;
  constexpr KeyframeId(RobotId robot, SequenceId sequence)
      : raw_((std::uint64_t{robot} << kSequenceBits) | sequence) {
    BDPGO_ASSERT(robot <= kMaxRobot, "robot id out of range");
    BDPGO_ASSERT(sequence <= kMaxSequence, "sequence number out of range");
  }
  static constexpr KeyframeId FromRaw(std::uint64_t raw) {
    KeyframeId id;
    id.raw_ = raw;
    return id;
  }

  [[nodiscard]] constexpr std::uint64_t raw() const { return raw_; }
  [[nodiscard]] constexpr RobotId robot() const {
    return static_cast<RobotId>(raw_ >> kSequenceBits);
  }
  [[nodiscard]] constexpr SequenceId sequence() const { return raw_ & kMaxSequence; }
  // "r2:417" for messages.
  [[nodiscard]] std::string ToString() const;

  constexpr auto operator<=>(const KeyframeId&) const = default;

 private:
  std::uint64_t raw_ = 0;
};

enum class EdgeKind : std::uint8_t {
  kOdometry,     // consecutive keyframes of one robot
  kLoopClosure,  // any other measurement
  kAdditional,   // made by the connectivity fixer from a path of other edges
};

const char* ToString(EdgeKind kind);
bool FromString(std::string_view name, EdgeKind* kind);

}  // namespace bdpgo

template <>
struct std::hash<bdpgo::KeyframeId> {
  std::size_t operator()(const bdpgo::KeyframeId& id) const noexcept {
    return std::hash<std::uint64_t>{}(id.raw());
  }
};

// The messages robots exchange: plain structs, with no middleware in them. A transport moves them
// (sim::SimNetwork in the simulator, net_lcm over UDP multicast); every field a peer sent is
// checked by ValidateMessage before the agent looks at it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/core/status.hpp>

namespace bdpgo::swarm {

inline constexpr RobotId kBroadcast = std::numeric_limits<RobotId>::max();

// Who made a partition and when: a higher epoch is newer; on equal epochs (two sub-swarms that
// repartitioned apart) the lower main id wins, so every robot picks the same one.
struct PartitionStamp {
  std::uint64_t epoch = 0;
  RobotId main = 0;
  constexpr bool operator==(const PartitionStamp&) const = default;
};
[[nodiscard]] bool IsNewer(const PartitionStamp& candidate, const PartitionStamp& current);

template <int D>
struct EdgeRecord {
  KeyframeId from;
  KeyframeId to;
  Pose<D> measurement;
  Information<D> information = Information<D>::Identity();
};

// A keyframe with the edges that arrive with it (those to earlier keyframes), and the part its
// sender holds it in.
template <int D>
struct KeyframeRecord {
  KeyframeId id;
  Pose<D> pose;  // the front end's estimate
  std::vector<EdgeRecord<D>> edges;
  RobotId part = 0;
  PartitionStamp stamp;  // of the partition rule that chose `part`
};

// Pushed on every new keyframe, and sent in answer to a pull.
template <int D>
struct KeyframeBatch {
  std::vector<KeyframeRecord<D>> keyframes;
};

// Sent every heartbeat period. `known[r]` is how many keyframes of robot r the sender holds
// without a gap (its version vector).
struct Heartbeat {
  std::uint64_t incarnation = 0;  // changes when the robot restarts
  std::vector<RobotId> neighbours;
  std::vector<std::uint64_t> known;  // one entry per robot of the swarm
  PartitionStamp partition;
  std::uint64_t result_session = 0;  // the session of the sender's latest result (0: none)
  bool front_end_done = false;       // the sender's front end will make no more keyframes
};

// Asks the target for every keyframe beyond `known`, its partition if `partition` is set, and
// its latest DPGO result if `result` is set.
struct PullRequest {
  std::vector<std::uint64_t> known;
  bool partition = false;
  bool result = false;
};

struct PartitionUpdate {
  PartitionStamp stamp;
  std::vector<RobotId> members;  // the robots the parts belong to, ascending
  std::vector<KeyframeId> keyframes;
  std::vector<RobotId> parts;  // one per keyframe
};

enum class SessionSolver : std::uint8_t { kDgs, kAsapp };
const char* ToString(SessionSolver solver);
bool FromString(std::string_view name, SessionSolver* solver);

// The main robot starts a DPGO session over the keyframes every member holds.
struct DpgoStart {
  std::uint64_t session = 0;
  PartitionStamp stamp;
  std::vector<RobotId> members;        // ascending
  std::vector<std::uint64_t> known;    // the snapshot, one entry per robot of the swarm
  std::uint64_t ownership_digest = 0;  // of (keyframe, owner) over the snapshot
  SessionSolver solver = SessionSolver::kDgs;
};

enum class SessionStage : std::uint8_t { kRotation, kExchange, kPose, kAsapp, kDone };
const char* ToString(SessionStage stage);

// A robot's boundary values after one step of a session stage. Per keyframe, `values` holds
// ValuesPerPose(stage) numbers: a relaxed rotation (D·D, row-major), a pose (D·D + D), an
// increment (the tangent dimension) or a lifted pose (D·D + D).
template <int D>
struct PoseShare {
  std::uint64_t session = 0;
  SessionStage stage = SessionStage::kRotation;
  std::uint32_t iteration = 0;
  double change = 0.0;  // of the sender's unknowns in this step; −1 while some still wait
  std::vector<KeyframeId> keyframes;
  std::vector<double> values;
};
template <int D>
std::size_t ValuesPerPose(SessionStage stage);

// A member's result: its own poses (empty when it declined to join).
template <int D>
struct DpgoDone {
  std::uint64_t session = 0;
  bool declined = false;
  std::vector<KeyframeId> keyframes;
  std::vector<Pose<D>> poses;
};

template <int D>
using Payload = std::variant<Heartbeat,
                             KeyframeBatch<D>,
                             PullRequest,
                             PartitionUpdate,
                             DpgoStart,
                             PoseShare<D>,
                             DpgoDone<D>>;

template <int D>
struct Message {
  RobotId sender = 0;
  RobotId target = kBroadcast;  // or one robot
  Payload<D> payload;
};

// "heartbeat", "keyframes", …: for traffic reports.
template <int D>
const char* TypeName(const Message<D>& message);
// Bytes on the wire, as a compact binary encoding would take (8 per number or id, 1 per flag).
template <int D>
std::size_t WireSize(const Message<D>& message);

// OK, or what is wrong with a message from a peer of a swarm of `swarm_size` robots: unknown
// robots, inconsistent sizes, non-finite numbers, rotations that are not rotations, information
// matrices that are not positive definite, edges that do not touch their keyframe.
template <int D>
Status ValidateMessage(const Message<D>& message, std::size_t swarm_size);

}  // namespace bdpgo::swarm

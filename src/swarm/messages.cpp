#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <fmt/format.h>

#include <bdpgo/core/enum_names.hpp>
#include <bdpgo/swarm/messages.hpp>

namespace bdpgo::swarm {
namespace {

constexpr EnumNames<SessionSolver, 2> kSolverNames = {{
    {SessionSolver::kDgs, "dgs"},
    {SessionSolver::kAsapp, "asapp"},
}};
constexpr EnumNames<SessionStage, 5> kStageNames = {{
    {SessionStage::kRotation, "rotation"},
    {SessionStage::kExchange, "exchange"},
    {SessionStage::kPose, "pose"},
    {SessionStage::kAsapp, "asapp"},
    {SessionStage::kDone, "done"},
}};

constexpr std::size_t kNumber = 8;  // bytes of one number or id on the wire

// Checks shared by every field that names robots or keyframes.
class Checker {
 public:
  explicit Checker(std::size_t swarm_size) : swarm_size_(swarm_size) {}

  [[nodiscard]] Status Robot(RobotId robot, const char* field) const {
    if (robot < swarm_size_) return Status::Ok();
    return Fail(
        fmt::format("{} names robot {}, not one of the swarm's {}", field, robot, swarm_size_));
  }
  [[nodiscard]] Status Keyframe(KeyframeId id, const char* field) const {
    return Robot(id.robot(), field);
  }
  [[nodiscard]] Status Robots(const std::vector<RobotId>& robots, const char* field) const {
    for (RobotId r : robots) BDPGO_RETURN_IF_ERROR(Robot(r, field));
    if (!std::is_sorted(robots.begin(), robots.end()) ||
        std::adjacent_find(robots.begin(), robots.end()) != robots.end()) {
      return Fail(fmt::format("{} is not ascending without repeats", field));
    }
    return Status::Ok();
  }
  [[nodiscard]] Status VersionVector(const std::vector<std::uint64_t>& known,
                                     const char* field) const {
    if (known.size() == swarm_size_) return Status::Ok();
    return Fail(
        fmt::format("{} has {} entries for a swarm of {}", field, known.size(), swarm_size_));
  }
  template <int D>
  [[nodiscard]] Status PoseValue(const Pose<D>& pose, const char* field) const {
    const RotationMatrix<D>& r = pose.rotation();
    if (!r.allFinite() || !pose.translation().allFinite()) {
      return Fail(fmt::format("{} holds a non-finite number", field));
    }
    const double orthogonality = (r.transpose() * r - RotationMatrix<D>::Identity()).norm();
    if (orthogonality > 1e-6 || r.determinant() <= 0.0) {
      return Fail(fmt::format("{} holds a matrix that is not a rotation", field));
    }
    return Status::Ok();
  }
  template <int D>
  [[nodiscard]] Status InformationValue(const Information<D>& information) const {
    if (!information.allFinite() ||
        (information - information.transpose()).norm() > 1e-9 * (1.0 + information.norm())) {
      return Fail("an edge's information matrix is not finite and symmetric");
    }
    const Eigen::LLT<Eigen::MatrixXd> llt(information);
    if (llt.info() != Eigen::Success) {
      return Fail("an edge's information matrix is not positive definite");
    }
    return Status::Ok();
  }
  [[nodiscard]] static Status Fail(std::string what) {
    return Status::InvalidArgument(std::move(what));
  }

 private:
  std::size_t swarm_size_;
};

template <int D>
Status CheckRecord(const Checker& check, const KeyframeRecord<D>& record) {
  BDPGO_RETURN_IF_ERROR(check.Keyframe(record.id, "a keyframe id"));
  BDPGO_RETURN_IF_ERROR(check.PoseValue<D>(record.pose, "a keyframe pose"));
  BDPGO_RETURN_IF_ERROR(check.Robot(record.part, "a keyframe's part"));
  BDPGO_RETURN_IF_ERROR(check.Robot(record.stamp.main, "a keyframe's partition stamp"));
  for (const EdgeRecord<D>& edge : record.edges) {
    BDPGO_RETURN_IF_ERROR(check.Keyframe(edge.from, "an edge end"));
    BDPGO_RETURN_IF_ERROR(check.Keyframe(edge.to, "an edge end"));
    if (edge.from == edge.to || (edge.from != record.id && edge.to != record.id)) {
      return Checker::Fail(
          fmt::format("keyframe {} carries an edge {} -> {} that does not "
                      "join it to another keyframe",
                      record.id.ToString(),
                      edge.from.ToString(),
                      edge.to.ToString()));
    }
    BDPGO_RETURN_IF_ERROR(check.PoseValue<D>(edge.measurement, "an edge measurement"));
    BDPGO_RETURN_IF_ERROR(check.InformationValue<D>(edge.information));
  }
  return Status::Ok();
}

template <int D>
struct PayloadChecker {
  const Checker& check;

  Status operator()(const Heartbeat& m) const {
    BDPGO_RETURN_IF_ERROR(check.Robots(m.neighbours, "heartbeat neighbours"));
    BDPGO_RETURN_IF_ERROR(check.VersionVector(m.known, "heartbeat version vector"));
    return check.Robot(m.partition.main, "heartbeat partition stamp");
  }
  Status operator()(const KeyframeBatch<D>& m) const {
    for (const KeyframeRecord<D>& record : m.keyframes)
      BDPGO_RETURN_IF_ERROR(CheckRecord(check, record));
    return Status::Ok();
  }
  Status operator()(const PullRequest& m) const {
    return check.VersionVector(m.known, "pull version vector");
  }
  Status operator()(const PartitionUpdate& m) const {
    BDPGO_RETURN_IF_ERROR(check.Robot(m.stamp.main, "partition stamp"));
    BDPGO_RETURN_IF_ERROR(check.Robots(m.members, "partition members"));
    if (m.keyframes.size() != m.parts.size()) {
      return Checker::Fail(fmt::format(
          "partition has {} keyframes but {} parts", m.keyframes.size(), m.parts.size()));
    }
    for (std::size_t k = 0; k < m.parts.size(); ++k) {
      BDPGO_RETURN_IF_ERROR(check.Keyframe(m.keyframes[k], "a partition keyframe"));
      if (!std::binary_search(m.members.begin(), m.members.end(), m.parts[k])) {
        return Checker::Fail(fmt::format("partition gives keyframe {} to robot {}, not a member",
                                         m.keyframes[k].ToString(),
                                         m.parts[k]));
      }
    }
    return Status::Ok();
  }
  Status operator()(const DpgoStart& m) const {
    BDPGO_RETURN_IF_ERROR(check.Robot(m.stamp.main, "session partition stamp"));
    BDPGO_RETURN_IF_ERROR(check.Robots(m.members, "session members"));
    if (m.members.empty()) return Checker::Fail("a session without members");
    BDPGO_RETURN_IF_ERROR(check.VersionVector(m.known, "session snapshot"));
    if (m.solver != SessionSolver::kDgs && m.solver != SessionSolver::kAsapp) {
      return Checker::Fail("session names an unknown solver");
    }
    return Status::Ok();
  }
  Status operator()(const PoseShare<D>& m) const {
    if (m.stage == SessionStage::kDone || static_cast<int>(m.stage) > 4) {
      return Checker::Fail("pose share of an unknown stage");
    }
    if (m.values.size() != m.keyframes.size() * ValuesPerPose<D>(m.stage)) {
      return Checker::Fail(fmt::format("pose share has {} values for {} keyframes of stage {}",
                                       m.values.size(),
                                       m.keyframes.size(),
                                       ToString(m.stage)));
    }
    for (KeyframeId id : m.keyframes) BDPGO_RETURN_IF_ERROR(check.Keyframe(id, "a shared pose"));
    const bool finite =
        std::all_of(m.values.begin(), m.values.end(), [](double x) { return std::isfinite(x); });
    if (!finite || !std::isfinite(m.change)) {
      return Checker::Fail("pose share holds a non-finite number");
    }
    return Status::Ok();
  }
  Status operator()(const DpgoDone<D>& m) const {
    if (m.keyframes.size() != m.poses.size()) {
      return Checker::Fail(fmt::format(
          "session result has {} keyframes but {} poses", m.keyframes.size(), m.poses.size()));
    }
    for (std::size_t k = 0; k < m.poses.size(); ++k) {
      BDPGO_RETURN_IF_ERROR(check.Keyframe(m.keyframes[k], "a result keyframe"));
      BDPGO_RETURN_IF_ERROR(check.PoseValue<D>(m.poses[k], "a result pose"));
    }
    return Status::Ok();
  }
};

template <int D>
std::size_t RecordSize(const KeyframeRecord<D>& record) {
  constexpr std::size_t pose = D * (D + 1);
  constexpr std::size_t information = (3 * (D - 1)) * (3 * (D - 1) + 1) / 2;  // upper triangle
  return kNumber * (1 + pose + 2 + record.edges.size() * (2 + pose + information));
}

template <int D>
struct PayloadSize {
  std::size_t operator()(const Heartbeat& m) const {
    return kNumber * (2 + m.neighbours.size() + m.known.size() + 2) + 1;
  }
  std::size_t operator()(const KeyframeBatch<D>& m) const {
    std::size_t bytes = kNumber;
    for (const auto& record : m.keyframes) bytes += RecordSize(record);
    return bytes;
  }
  std::size_t operator()(const PullRequest& m) const { return kNumber * m.known.size() + 2; }
  std::size_t operator()(const PartitionUpdate& m) const {
    return kNumber * (2 + m.members.size() + m.keyframes.size() * 2);
  }
  std::size_t operator()(const DpgoStart& m) const {
    return kNumber * (4 + m.members.size() + m.known.size()) + 1;
  }
  std::size_t operator()(const PoseShare<D>& m) const {
    return kNumber * (3 + m.keyframes.size() + m.values.size()) + 1;
  }
  std::size_t operator()(const DpgoDone<D>& m) const {
    return kNumber * (1 + m.keyframes.size() * (1 + D * (D + 1))) + 1;
  }
};

}  // namespace

bool IsNewer(const PartitionStamp& candidate, const PartitionStamp& current) {
  if (candidate.epoch != current.epoch) return candidate.epoch > current.epoch;
  return candidate.main < current.main;
}

const char* ToString(SessionSolver solver) { return NameOf(kSolverNames, solver); }
bool FromString(std::string_view name, SessionSolver* solver) {
  return ValueOf(kSolverNames, name, solver);
}
const char* ToString(SessionStage stage) { return NameOf(kStageNames, stage); }

template <int D>
std::size_t ValuesPerPose(SessionStage stage) {
  switch (stage) {
    case SessionStage::kRotation:
      return D * D;
    case SessionStage::kPose:
      return Tangent<D>::RowsAtCompileTime;
    case SessionStage::kExchange:
    case SessionStage::kAsapp:
      return D * D + D;
    case SessionStage::kDone:
      break;
  }
  return 0;
}

template <int D>
const char* TypeName(const Message<D>& message) {
  static constexpr const char* kNames[] = {
      "heartbeat", "keyframes", "pull", "partition", "dpgo_start", "pose_share", "dpgo_done"};
  return kNames[message.payload.index()];
}

template <int D>
std::size_t WireSize(const Message<D>& message) {
  return 2 * kNumber + std::visit(PayloadSize<D>{}, message.payload);
}

template <int D>
Status ValidateMessage(const Message<D>& message, std::size_t swarm_size) {
  const Checker check(swarm_size);
  BDPGO_RETURN_IF_ERROR(check.Robot(message.sender, "the sender"));
  if (message.target != kBroadcast)
    BDPGO_RETURN_IF_ERROR(check.Robot(message.target, "the target"));
  return std::visit(PayloadChecker<D>{check}, message.payload);
}

#define BDPGO_INSTANTIATE_MESSAGES(D)                  \
  template std::size_t ValuesPerPose<D>(SessionStage); \
  template const char* TypeName<D>(const Message<D>&); \
  template std::size_t WireSize<D>(const Message<D>&); \
  template Status ValidateMessage<D>(const Message<D>&, std::size_t);
BDPGO_INSTANTIATE_MESSAGES(2)
BDPGO_INSTANTIATE_MESSAGES(3)
#undef BDPGO_INSTANTIATE_MESSAGES

}  // namespace bdpgo::swarm

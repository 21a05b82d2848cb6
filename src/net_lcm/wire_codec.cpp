#include <fmt/format.h>

#include <bdpgo/net_lcm/wire_codec.hpp>

#include "net_lcm/byte_stream.hpp"

namespace bdpgo::net_lcm {
namespace {

using swarm::DpgoDone;
using swarm::DpgoStart;
using swarm::EdgeRecord;
using swarm::Heartbeat;
using swarm::KeyframeBatch;
using swarm::KeyframeRecord;
using swarm::PartitionStamp;
using swarm::PartitionUpdate;
using swarm::Payload;
using swarm::PoseShare;
using swarm::PullRequest;

constexpr const char* kSuffixes[kNumWireKinds] = {
    "HB", "KF", "PULL", "PART", "START", "POSE", "DONE", "NACK", "FE_KF", "FE_END"};

template <int D>
constexpr std::size_t kPoseNumbers = D* D + D;
template <int D>
constexpr std::size_t kInformationNumbers = kTangentDim<D>*(kTangentDim<D> + 1) / 2;

// --- Writing ---

void Write(ByteWriter& w, const std::vector<std::uint64_t>& values) {
  w.PutCount(values.size());
  for (std::uint64_t v : values) w.Put(v);
}
void Write(ByteWriter& w, const std::vector<RobotId>& robots) {
  w.PutCount(robots.size());
  for (RobotId r : robots) w.Put(r);
}
void Write(ByteWriter& w, const std::vector<KeyframeId>& ids) {
  w.PutCount(ids.size());
  for (KeyframeId id : ids) w.Put(id.raw());
}
void Write(ByteWriter& w, const PartitionStamp& stamp) {
  w.Put(stamp.epoch);
  w.Put(stamp.main);
}
template <int D>
void Write(ByteWriter& w, const Pose<D>& pose) {
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) w.Put(pose.rotation()(r, c));
  for (int r = 0; r < D; ++r) w.Put(pose.translation()(r));
}
template <int D>
void Write(ByteWriter& w, const Information<D>& information) {
  for (int r = 0; r < kTangentDim<D>; ++r)
    for (int c = r; c < kTangentDim<D>; ++c) w.Put(information(r, c));
}
template <int D>
void Write(ByteWriter& w, const std::vector<EdgeRecord<D>>& edges) {
  w.PutCount(edges.size());
  for (const EdgeRecord<D>& e : edges) {
    w.Put(e.from.raw());
    w.Put(e.to.raw());
    Write<D>(w, e.measurement);
    Write<D>(w, e.information);
  }
}
template <int D>
void WriteDimension(ByteWriter& w) {
  w.Put(static_cast<std::uint8_t>(D));
}

template <int D>
struct PayloadWriter {
  ByteWriter& w;
  void operator()(const Heartbeat& m) const {
    w.Put(m.incarnation);
    Write(w, m.neighbours);
    Write(w, m.known);
    Write(w, m.partition);
    w.Put(m.result_session);
    w.Put(static_cast<std::uint8_t>(m.front_end_done));
  }
  void operator()(const KeyframeBatch<D>& m) const {
    WriteDimension<D>(w);
    w.PutCount(m.keyframes.size());
    for (const KeyframeRecord<D>& k : m.keyframes) {
      w.Put(k.id.raw());
      Write<D>(w, k.pose);
      Write<D>(w, k.edges);
      w.Put(k.part);
      Write(w, k.stamp);
    }
  }
  void operator()(const PullRequest& m) const {
    Write(w, m.known);
    w.Put(static_cast<std::uint8_t>(m.partition));
    w.Put(static_cast<std::uint8_t>(m.result));
  }
  void operator()(const PartitionUpdate& m) const {
    Write(w, m.stamp);
    Write(w, m.members);
    Write(w, m.keyframes);
    Write(w, m.parts);
  }
  void operator()(const DpgoStart& m) const {
    w.Put(m.session);
    Write(w, m.stamp);
    Write(w, m.members);
    Write(w, m.known);
    w.Put(m.ownership_digest);
    w.Put(static_cast<std::uint8_t>(m.solver));
  }
  void operator()(const PoseShare<D>& m) const {
    WriteDimension<D>(w);
    w.Put(m.session);
    w.Put(static_cast<std::uint8_t>(m.stage));
    w.Put(m.iteration);
    w.Put(m.change);
    Write(w, m.keyframes);
    w.PutCount(m.values.size());
    for (double v : m.values) w.Put(v);
  }
  void operator()(const DpgoDone<D>& m) const {
    WriteDimension<D>(w);
    w.Put(m.session);
    w.Put(static_cast<std::uint8_t>(m.declined));
    Write(w, m.keyframes);
    for (const Pose<D>& pose : m.poses) Write<D>(w, pose);
  }
};

// --- Reading ---

bool Read(ByteReader& r, std::vector<std::uint64_t>* values, const char* field) {
  std::size_t n = 0;
  if (!r.GetCount(&n, sizeof(std::uint64_t), field)) return false;
  values->resize(n);
  for (std::uint64_t& v : *values) r.Get(&v, field);
  return r.ok();
}
bool Read(ByteReader& r, std::vector<RobotId>* robots, const char* field) {
  std::size_t n = 0;
  if (!r.GetCount(&n, sizeof(RobotId), field)) return false;
  robots->resize(n);
  for (RobotId& v : *robots) r.Get(&v, field);
  return r.ok();
}
bool Read(ByteReader& r, KeyframeId* id, const char* field) {
  std::uint64_t raw = 0;
  if (!r.Get(&raw, field)) return false;
  *id = KeyframeId::FromRaw(raw);
  return true;
}
bool Read(ByteReader& r, std::vector<KeyframeId>* ids, const char* field) {
  std::size_t n = 0;
  if (!r.GetCount(&n, sizeof(std::uint64_t), field)) return false;
  ids->resize(n);
  for (KeyframeId& id : *ids) Read(r, &id, field);
  return r.ok();
}
bool Read(ByteReader& r, PartitionStamp* stamp, const char* field) {
  return r.Get(&stamp->epoch, field) && r.Get(&stamp->main, field);
}
bool ReadFlag(ByteReader& r, bool* flag, const char* field) {
  std::uint8_t value = 0;
  if (!r.Get(&value, field)) return false;
  if (value > 1) return r.Fail(fmt::format("{}: {} is not a flag", field, value));
  *flag = value == 1;
  return true;
}
template <int D>
bool Read(ByteReader& r, Pose<D>* pose, const char* field) {
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) r.Get(&pose->mutable_rotation()(i, j), field);
  for (int i = 0; i < D; ++i) r.Get(&pose->mutable_translation()(i), field);
  return r.ok();
}
template <int D>
bool Read(ByteReader& r, Information<D>* information, const char* field) {
  for (int i = 0; i < kTangentDim<D>; ++i) {
    for (int j = i; j < kTangentDim<D>; ++j) {
      r.Get(&(*information)(i, j), field);
      (*information)(j, i) = (*information)(i, j);
    }
  }
  return r.ok();
}
template <int D>
bool Read(ByteReader& r, std::vector<EdgeRecord<D>>* edges, const char* field) {
  constexpr std::size_t kEdgeBytes = 8 * (2 + kPoseNumbers<D> + kInformationNumbers<D>);
  std::size_t n = 0;
  if (!r.GetCount(&n, kEdgeBytes, field)) return false;
  edges->resize(n);
  for (EdgeRecord<D>& e : *edges) {
    Read(r, &e.from, field);
    Read(r, &e.to, field);
    Read<D>(r, &e.measurement, field);
    Read<D>(r, &e.information, field);
  }
  return r.ok();
}
template <int D>
bool ReadDimension(ByteReader& r) {
  std::uint8_t dimension = 0;
  if (!r.Get(&dimension, "dimension")) return false;
  if (dimension == D) return true;
  return r.Fail(fmt::format("the poses are {}D, the swarm's are {}D", dimension, D));
}
template <typename Enum>
bool ReadEnum(ByteReader& r, Enum* value, Enum last, const char* field) {
  std::uint8_t raw = 0;
  if (!r.Get(&raw, field)) return false;
  if (raw > static_cast<std::uint8_t>(last))
    return r.Fail(fmt::format("{}: {} is not a known value", field, raw));
  *value = static_cast<Enum>(raw);
  return true;
}

template <int D>
bool Read(ByteReader& r, Heartbeat* m) {
  return r.Get(&m->incarnation, "incarnation") && Read(r, &m->neighbours, "neighbours") &&
         Read(r, &m->known, "known") && Read(r, &m->partition, "partition") &&
         r.Get(&m->result_session, "result_session") &&
         ReadFlag(r, &m->front_end_done, "front_end_done");
}
template <int D>
bool Read(ByteReader& r, KeyframeBatch<D>* m) {
  constexpr std::size_t kRecordBytes = 8 + 8 * kPoseNumbers<D> + 4 + 4 + 12;
  std::size_t n = 0;
  if (!ReadDimension<D>(r) || !r.GetCount(&n, kRecordBytes, "keyframes")) return false;
  m->keyframes.resize(n);
  for (KeyframeRecord<D>& k : m->keyframes) {
    if (!Read(r, &k.id, "keyframe id") || !Read<D>(r, &k.pose, "keyframe pose") ||
        !Read<D>(r, &k.edges, "keyframe edges") || !r.Get(&k.part, "keyframe part") ||
        !Read(r, &k.stamp, "keyframe stamp"))
      return false;
  }
  return true;
}
template <int D>
bool Read(ByteReader& r, PullRequest* m) {
  return Read(r, &m->known, "known") && ReadFlag(r, &m->partition, "partition") &&
         ReadFlag(r, &m->result, "result");
}
template <int D>
bool Read(ByteReader& r, PartitionUpdate* m) {
  return Read(r, &m->stamp, "stamp") && Read(r, &m->members, "members") &&
         Read(r, &m->keyframes, "keyframes") && Read(r, &m->parts, "parts");
}
template <int D>
bool Read(ByteReader& r, DpgoStart* m) {
  return r.Get(&m->session, "session") && Read(r, &m->stamp, "stamp") &&
         Read(r, &m->members, "members") && Read(r, &m->known, "known") &&
         r.Get(&m->ownership_digest, "ownership_digest") &&
         ReadEnum(r, &m->solver, swarm::SessionSolver::kAsapp, "solver");
}
template <int D>
bool Read(ByteReader& r, PoseShare<D>* m) {
  std::size_t n = 0;
  if (!ReadDimension<D>(r) || !r.Get(&m->session, "session") ||
      !ReadEnum(r, &m->stage, swarm::SessionStage::kDone, "stage") ||
      !r.Get(&m->iteration, "iteration") || !r.Get(&m->change, "change") ||
      !Read(r, &m->keyframes, "keyframes") || !r.GetCount(&n, sizeof(double), "values"))
    return false;
  m->values.resize(n);
  for (double& v : m->values) r.Get(&v, "values");
  return r.ok();
}
template <int D>
bool Read(ByteReader& r, DpgoDone<D>* m) {
  if (!ReadDimension<D>(r) || !r.Get(&m->session, "session") ||
      !ReadFlag(r, &m->declined, "declined") || !Read(r, &m->keyframes, "keyframes"))
    return false;
  if (m->keyframes.size() * 8 * kPoseNumbers < D >> r.remaining())
    return r.Fail("poses: fewer than one per keyframe");
  m->poses.resize(m->keyframes.size());
  for (Pose<D>& pose : m->poses) Read<D>(r, &pose, "poses");
  return r.ok();
}

template <typename T>
Result<T> Finish(ByteReader& reader, T value, WireKind kind) {
  if (reader.Finish("message")) return value;
  return Status::InvalidArgument(
      fmt::format("a {} message does not decode: {}", ChannelSuffix(kind), reader.error()));
}

template <int D, typename T>
Result<Payload<D>> DecodeAs(std::span<const std::uint8_t> bytes, WireKind kind) {
  ByteReader reader(bytes);
  T value{};
  Read<D>(reader, &value);
  Result<T> decoded = Finish(reader, std::move(value), kind);
  if (!decoded.ok()) return decoded.status();
  return Payload<D>(std::move(*decoded));
}

}  // namespace

const char* ChannelSuffix(WireKind kind) {
  const int index = static_cast<int>(kind) - 1;
  return index >= 0 && index < kNumWireKinds ? kSuffixes[index] : "UNKNOWN";
}

std::optional<WireKind> KindFromByte(int value) {
  if (value < 1 || value > kNumWireKinds) return std::nullopt;
  return static_cast<WireKind>(value);
}

template <int D>
WireKind KindOf(const Payload<D>& payload) {
  // The variant's order is the kinds' order.
  return static_cast<WireKind>(payload.index() + 1);
}

template <int D>
std::vector<std::uint8_t> EncodePayload(const Payload<D>& payload) {
  ByteWriter writer;
  std::visit(PayloadWriter<D>{writer}, payload);
  return writer.Take();
}

template <int D>
Result<Payload<D>> DecodePayload(WireKind kind, std::span<const std::uint8_t> bytes) {
  switch (kind) {
    case WireKind::kHeartbeat:
      return DecodeAs<D, Heartbeat>(bytes, kind);
    case WireKind::kKeyframes:
      return DecodeAs<D, KeyframeBatch<D>>(bytes, kind);
    case WireKind::kPull:
      return DecodeAs<D, PullRequest>(bytes, kind);
    case WireKind::kPartition:
      return DecodeAs<D, PartitionUpdate>(bytes, kind);
    case WireKind::kDpgoStart:
      return DecodeAs<D, DpgoStart>(bytes, kind);
    case WireKind::kPoseShare:
      return DecodeAs<D, PoseShare<D>>(bytes, kind);
    case WireKind::kDpgoDone:
      return DecodeAs<D, DpgoDone<D>>(bytes, kind);
    default:
      break;
  }
  return Status::InvalidArgument(
      fmt::format("a {} message is not an agent's message", ChannelSuffix(kind)));
}

std::vector<std::uint8_t> EncodeNack(const Nack& nack) {
  ByteWriter w;
  w.Put(nack.origin);
  w.Put(nack.origin_role);
  w.Put(nack.origin_incarnation);
  w.Put(nack.message_id);
  w.PutCount(nack.missing.size());
  for (std::uint32_t index : nack.missing) w.Put(index);
  return w.Take();
}

Result<Nack> DecodeNack(std::span<const std::uint8_t> bytes) {
  ByteReader r(bytes);
  Nack nack;
  std::size_t n = 0;
  if (r.Get(&nack.origin, "origin") && r.Get(&nack.origin_role, "origin_role") &&
      r.Get(&nack.origin_incarnation, "origin_incarnation") &&
      r.Get(&nack.message_id, "message_id") && r.GetCount(&n, 4, "missing")) {
    nack.missing.resize(n);
    for (std::uint32_t& index : nack.missing) r.Get(&index, "missing");
  }
  return Finish(r, std::move(nack), WireKind::kNack);
}

template <int D>
std::vector<std::uint8_t> EncodeFrontEndKeyframe(const FrontEndKeyframe<D>& keyframe) {
  ByteWriter w;
  WriteDimension<D>(w);
  w.Put(keyframe.id.raw());
  Write<D>(w, keyframe.pose);
  Write<D>(w, keyframe.edges);
  return w.Take();
}

template <int D>
Result<FrontEndKeyframe<D>> DecodeFrontEndKeyframe(std::span<const std::uint8_t> bytes) {
  ByteReader r(bytes);
  FrontEndKeyframe<D> keyframe;
  if (ReadDimension<D>(r)) {
    Read(r, &keyframe.id, "id") && Read<D>(r, &keyframe.pose, "pose") &&
        Read<D>(r, &keyframe.edges, "edges");
  }
  return Finish(r, std::move(keyframe), WireKind::kFrontEndKeyframe);
}

std::vector<std::uint8_t> EncodeFrontEndEnd(const FrontEndEnd& end) {
  ByteWriter w;
  w.Put(end.keyframes);
  return w.Take();
}

Result<FrontEndEnd> DecodeFrontEndEnd(std::span<const std::uint8_t> bytes) {
  ByteReader r(bytes);
  FrontEndEnd end;
  r.Get(&end.keyframes, "keyframes");
  return Finish(r, end, WireKind::kFrontEndEnd);
}

#define BDPGO_INSTANTIATE(D)                                                                \
  template WireKind KindOf<D>(const Payload<D>&);                                           \
  template std::vector<std::uint8_t> EncodePayload<D>(const Payload<D>&);                   \
  template Result<Payload<D>> DecodePayload<D>(WireKind, std::span<const std::uint8_t>);    \
  template std::vector<std::uint8_t> EncodeFrontEndKeyframe<D>(const FrontEndKeyframe<D>&); \
  template Result<FrontEndKeyframe<D>> DecodeFrontEndKeyframe<D>(std::span<const std::uint8_t>);
BDPGO_INSTANTIATE(2)
BDPGO_INSTANTIATE(3)
#undef BDPGO_INSTANTIATE

}  // namespace bdpgo::net_lcm

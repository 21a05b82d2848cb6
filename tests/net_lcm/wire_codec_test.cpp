#include <set>

#include <gtest/gtest.h>

#include <bdpgo/net_lcm/wire_codec.hpp>

#include "swarm/swarm_testing.hpp"

namespace bdpgo::net_lcm {
namespace {

using swarm::Payload;

template <int D>
Payload<D> RoundTrip(const Payload<D>& payload) {
  const std::vector<std::uint8_t> bytes = EncodePayload<D>(payload);
  Result<Payload<D>> decoded = DecodePayload<D>(KindOf<D>(payload), bytes);
  EXPECT_TRUE(decoded.ok()) << decoded.status().ToString();
  return decoded.ok() ? *decoded : Payload<D>{};
}

TEST(WireCodecTest, HeartbeatRoundTrips) {
  const swarm::Heartbeat sent{7, {0, 2, 3}, {5, 0, 9, 1}, {4, 2}, 123, true};
  const auto got = std::get<swarm::Heartbeat>(RoundTrip<2>(sent));
  EXPECT_EQ(got.incarnation, 7u);
  EXPECT_EQ(got.neighbours, sent.neighbours);
  EXPECT_EQ(got.known, sent.known);
  EXPECT_EQ(got.partition, sent.partition);
  EXPECT_EQ(got.result_session, 123u);
  EXPECT_TRUE(got.front_end_done);
}

TEST(WireCodecTest, KeyframesRoundTripWithTheirEdgesAndInformation) {
  swarm::KeyframeBatch<2> batch;
  batch.keyframes = {testing::LadderKeyframe(1, 3), testing::LadderKeyframe(0, 0)};
  batch.keyframes[0].edges[0].information(0, 2) = batch.keyframes[0].edges[0].information(2, 0) =
      0.25;
  batch.keyframes[0].part = 3;
  batch.keyframes[0].stamp = {6, 1};
  const auto got = std::get<swarm::KeyframeBatch<2>>(RoundTrip<2>(batch));
  ASSERT_EQ(got.keyframes.size(), 2u);
  const auto& k = got.keyframes[0];
  EXPECT_EQ(k.id, KeyframeId(1, 3));
  EXPECT_TRUE(k.pose.rotation().isApprox(batch.keyframes[0].pose.rotation(), 0.0));
  EXPECT_EQ(k.pose.translation(), batch.keyframes[0].pose.translation());
  ASSERT_EQ(k.edges.size(), batch.keyframes[0].edges.size());
  EXPECT_EQ(k.edges[0].from, batch.keyframes[0].edges[0].from);
  EXPECT_EQ(k.edges[0].information, batch.keyframes[0].edges[0].information);
  EXPECT_EQ(k.part, 3u);
  EXPECT_EQ(k.stamp, (swarm::PartitionStamp{6, 1}));
  EXPECT_TRUE(got.keyframes[1].edges.empty());
}

TEST(WireCodecTest, SessionMessagesRoundTripIn3D) {
  swarm::DpgoStart start{9, {2, 0}, {0, 1}, {4, 4}, 0xfeedbeefcafe, swarm::SessionSolver::kAsapp};
  const auto s = std::get<swarm::DpgoStart>(RoundTrip<3>(start));
  EXPECT_EQ(s.session, 9u);
  EXPECT_EQ(s.members, start.members);
  EXPECT_EQ(s.known, start.known);
  EXPECT_EQ(s.ownership_digest, start.ownership_digest);
  EXPECT_EQ(s.solver, swarm::SessionSolver::kAsapp);

  swarm::PoseShare<3> share{9, swarm::SessionStage::kPose, 17, 0.125, {KeyframeId(1, 2)}, {}};
  for (int i = 0; i < 12; ++i) share.values.push_back(0.5 * i);
  const auto p = std::get<swarm::PoseShare<3>>(RoundTrip<3>(share));
  EXPECT_EQ(p.stage, swarm::SessionStage::kPose);
  EXPECT_EQ(p.iteration, 17u);
  EXPECT_EQ(p.change, 0.125);
  EXPECT_EQ(p.values, share.values);

  swarm::DpgoDone<3> done{9, false, {KeyframeId(1, 2), KeyframeId(1, 3)}, {}};
  done.poses = {Pose<3>(), Pose<3>(RotationMatrix<3>::Identity(), Vector<3>(1, 2, 3))};
  const auto d = std::get<swarm::DpgoDone<3>>(RoundTrip<3>(done));
  ASSERT_EQ(d.poses.size(), 2u);
  EXPECT_EQ(d.poses[1].translation(), Vector<3>(1, 2, 3));

  swarm::PartitionUpdate update{{3, 0}, {0, 1}, {KeyframeId(0, 0), KeyframeId(1, 0)}, {1, 0}};
  const auto u = std::get<swarm::PartitionUpdate>(RoundTrip<3>(update));
  EXPECT_EQ(u.keyframes, update.keyframes);
  EXPECT_EQ(u.parts, update.parts);
  const auto pull =
      std::get<swarm::PullRequest>(RoundTrip<3>(swarm::PullRequest{{1, 2}, true, false}));
  EXPECT_TRUE(pull.partition);
  EXPECT_FALSE(pull.result);
}

TEST(WireCodecTest, TruncatedMessagesNameTheFieldThatEnds) {
  swarm::KeyframeBatch<2> batch;
  batch.keyframes = {testing::LadderKeyframe(1, 3)};
  std::vector<std::uint8_t> bytes = EncodePayload<2>(Payload<2>(batch));
  for (std::size_t cut : {std::size_t{0}, std::size_t{3}, bytes.size() / 2, bytes.size() - 1}) {
    const std::span<const std::uint8_t> part(bytes.data(), cut);
    Result<Payload<2>> decoded = DecodePayload<2>(WireKind::kKeyframes, part);
    ASSERT_FALSE(decoded.ok()) << cut;
    EXPECT_NE(decoded.status().message().find("KF message"), std::string::npos);
  }
}

TEST(WireCodecTest, AForgedHugeCountIsRefusedBeforeAnyAllocation) {
  std::vector<std::uint8_t> bytes =
      EncodePayload<2>(Payload<2>(swarm::PullRequest{{1, 2}, false, false}));
  bytes[0] = bytes[1] = bytes[2] = bytes[3] = 0xff;  // 4 294 967 295 entries of `known`
  Result<Payload<2>> decoded = DecodePayload<2>(WireKind::kPull, bytes);
  ASSERT_FALSE(decoded.ok());
  EXPECT_NE(decoded.status().message().find("known: 4294967295 elements do not fit"),
            std::string::npos)
      << decoded.status().message();
}

TEST(WireCodecTest, WrongDimensionTrailingBytesAndBadFlagsAreErrors) {
  swarm::DpgoDone<2> done{1, false, {KeyframeId(0, 0)}, {Pose<2>()}};
  const std::vector<std::uint8_t> bytes = EncodePayload<2>(Payload<2>(done));
  Result<Payload<3>> as3d = DecodePayload<3>(WireKind::kDpgoDone, bytes);
  ASSERT_FALSE(as3d.ok());
  EXPECT_NE(as3d.status().message().find("the poses are 2D, the swarm's are 3D"),
            std::string::npos);

  std::vector<std::uint8_t> longer = bytes;
  longer.push_back(0);
  Result<Payload<2>> trailing = DecodePayload<2>(WireKind::kDpgoDone, longer);
  ASSERT_FALSE(trailing.ok());
  EXPECT_NE(trailing.status().message().find("1 bytes left over"), std::string::npos);

  std::vector<std::uint8_t> flag = bytes;
  flag[9] = 7;  // `declined`, after the dimension and the session
  EXPECT_FALSE(DecodePayload<2>(WireKind::kDpgoDone, flag).ok());
  EXPECT_FALSE(DecodePayload<2>(WireKind::kNack, bytes).ok());
}

// A keyframe with two edges, off the identity in every value.
template <int D>
swarm::KeyframeRecord<D> TurnedKeyframe() {
  const Tangent<D> turn = Tangent<D>::LinSpaced(0.1, 0.6);
  swarm::KeyframeRecord<D> record;
  record.id = KeyframeId(1, 3);
  record.pose = Exp<D>(turn);
  Information<D> information = Information<D>::Identity();
  information(0, 1) = information(1, 0) = 0.25;
  record.edges = {{KeyframeId(1, 2), record.id, Exp<D>(-turn), information},
                  {KeyframeId(0, 3), record.id, Exp<D>(2 * turn), information}};
  record.part = 2;
  record.stamp = {6, 1};
  return record;
}

// One message of every kind, with every field set.
template <int D>
std::vector<Payload<D>> OneOfEveryKind() {
  swarm::KeyframeBatch<D> batch;
  batch.keyframes = {TurnedKeyframe<D>(), swarm::KeyframeRecord<D>{}};
  const KeyframeId a(0, 4);
  const KeyframeId b(2, 9);
  return {swarm::Heartbeat{7, {0, 2, 3}, {5, 0, 9, 1}, {4, 2}, 123, true},
          batch,
          swarm::PullRequest{{1, 2, 0}, true, false},
          swarm::PartitionUpdate{{3, 1}, {0, 2}, {a, b}, {2, 0}},
          swarm::DpgoStart{9, {2, 0}, {0, 1}, {4, 4}, 0xfeedbeefcafe, swarm::SessionSolver::kAsapp},
          swarm::PoseShare<D>{
              5,
              swarm::SessionStage::kPose,
              3,
              0.25,
              {a},
              std::vector<double>(swarm::ValuesPerPose<D>(swarm::SessionStage::kPose), 0.5)},
          swarm::DpgoDone<D>{4, false, {a, b}, {Pose<D>(), batch.keyframes[0].pose}}};
}

// A message from another robot may come corrupted (or forged past the signature by a robot that
// holds the key): every byte set to other values, and every prefix, must decode to a message or
// to an error that names the problem, never read past the bytes (the ASan build checks that).
// Whatever decodes encodes again to the same bytes: the decoder reads only what the encoder can
// write, so the agent's checks of a message's values (swarm/messages.hpp) see all of it.
template <int D>
void ExpectEveryCorruptionDecodesOrIsNamed() {
  for (const Payload<D>& payload : OneOfEveryKind<D>()) {
    const WireKind kind = KindOf<D>(payload);
    const std::vector<std::uint8_t> bytes = EncodePayload<D>(payload);
    for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
      Result<Payload<D>> decoded =
          DecodePayload<D>(kind, std::span<const std::uint8_t>(bytes.data(), cut));
      ASSERT_FALSE(decoded.ok()) << ChannelSuffix(kind) << " cut at " << cut;
      EXPECT_FALSE(decoded.status().message().empty());
    }
    std::size_t accepted = 0;
    for (std::size_t at = 0; at < bytes.size(); ++at) {
      for (const std::uint8_t value : {0x00, 0x01, 0x02, 0x7f, 0x80, 0xfe, 0xff}) {
        if (value == bytes[at]) continue;
        std::vector<std::uint8_t> corrupt = bytes;
        corrupt[at] = value;
        Result<Payload<D>> decoded = DecodePayload<D>(kind, corrupt);
        if (!decoded.ok()) {
          EXPECT_FALSE(decoded.status().message().empty());
          continue;
        }
        ++accepted;
        EXPECT_EQ(EncodePayload<D>(*decoded), corrupt) << ChannelSuffix(kind) << " byte " << at;
      }
    }
    // Most corruptions change a value, and a value is a message still.
    EXPECT_GT(accepted, 0u) << ChannelSuffix(kind);
  }
}

TEST(WireCodecTest, EveryCorruptionOfA2dMessageDecodesOrIsNamed) {
  ExpectEveryCorruptionDecodesOrIsNamed<2>();
}

TEST(WireCodecTest, EveryCorruptionOfA3dMessageDecodesOrIsNamed) {
  ExpectEveryCorruptionDecodesOrIsNamed<3>();
}

TEST(WireCodecTest, NacksAndFrontEndMessagesRoundTrip) {
  const Nack nack{3, 1, 99, 12, {0, 5, 7}};
  Result<Nack> n = DecodeNack(EncodeNack(nack));
  ASSERT_TRUE(n.ok());
  EXPECT_EQ(n->origin, 3u);
  EXPECT_EQ(n->origin_role, 1);
  EXPECT_EQ(n->origin_incarnation, 99u);
  EXPECT_EQ(n->message_id, 12u);
  EXPECT_EQ(n->missing, nack.missing);

  const swarm::KeyframeRecord<2> record = testing::LadderKeyframe(2, 4);
  Result<FrontEndKeyframe<2>> k = DecodeFrontEndKeyframe<2>(
      EncodeFrontEndKeyframe<2>(FrontEndKeyframe<2>{record.id, record.pose, record.edges}));
  ASSERT_TRUE(k.ok());
  EXPECT_EQ(k->id, record.id);
  EXPECT_EQ(k->edges.size(), record.edges.size());
  Result<FrontEndEnd> end = DecodeFrontEndEnd(EncodeFrontEndEnd({41}));
  ASSERT_TRUE(end.ok());
  EXPECT_EQ(end->keyframes, 41u);
  EXPECT_FALSE(DecodeFrontEndEnd({}).ok());
}

TEST(WireCodecTest, EveryKindHasItsOwnChannel) {
  std::set<std::string> suffixes;
  for (int k = 1; k <= kNumWireKinds; ++k) {
    ASSERT_TRUE(KindFromByte(k).has_value());
    suffixes.insert(ChannelSuffix(*KindFromByte(k)));
  }
  EXPECT_EQ(suffixes.size(), static_cast<std::size_t>(kNumWireKinds));
  EXPECT_FALSE(KindFromByte(0).has_value());
  EXPECT_FALSE(KindFromByte(kNumWireKinds + 1).has_value());
}

}  // namespace
}  // namespace bdpgo::net_lcm

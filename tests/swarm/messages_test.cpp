#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <bdpgo/swarm/messages.hpp>

#include "swarm/swarm_testing.hpp"

namespace bdpgo::swarm {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Message<2> Keyframe(KeyframeRecord<2> record, RobotId sender = 1) {
  return {sender, kBroadcast, KeyframeBatch<2>{{std::move(record)}}};
}

// Every kind of bad message, each with a word its error must contain.
std::vector<std::pair<Message<2>, std::string>> BadMessages() {
  std::vector<std::pair<Message<2>, std::string>> bad;
  const KeyframeRecord<2> good = testing::LadderKeyframe(1, 3);
  bad.push_back({Keyframe(good, 9), "robot 9"});
  KeyframeRecord<2> r = good;
  r.pose.mutable_translation().x() = kNaN;
  bad.push_back({Keyframe(r), "non-finite"});
  r = good;
  r.pose.mutable_rotation() *= 2.0;
  bad.push_back({Keyframe(r), "not a rotation"});
  r = good;
  r.edges[0].to = KeyframeId(2, 7);
  bad.push_back({Keyframe(r), "does not join"});
  r = good;
  r.edges[0].information(0, 0) = -1.0;
  bad.push_back({Keyframe(r), "positive definite"});
  r = good;
  r.part = 200;
  bad.push_back({Keyframe(r), "part"});
  bad.push_back({{1, kBroadcast, Heartbeat{1, {0}, {0, 0}, {}}}, "entries"});
  bad.push_back({{1, kBroadcast, Heartbeat{1, {2, 0}, {0, 0, 0}, {}}}, "ascending"});
  bad.push_back(
      {{1, kBroadcast, PartitionUpdate{{3, 0}, {0, 1}, {KeyframeId(0, 0)}, {}}}, "parts"});
  bad.push_back(
      {{1, kBroadcast, PartitionUpdate{{3, 0}, {0, 1}, {KeyframeId(0, 0)}, {2}}}, "not a member"});
  PoseShare<2> share{1, SessionStage::kRotation, 0, 0.0, {KeyframeId(0, 0)}, {1, 0, 0}};
  bad.push_back({{1, kBroadcast, share}, "values"});
  share.values = {1, 0, 0, kNaN};
  bad.push_back({{1, kBroadcast, share}, "non-finite"});
  bad.push_back({{1, kBroadcast, DpgoStart{1, {}, {}, {0, 0, 0}, 0, SessionSolver::kDgs}},
                 "without members"});
  bad.push_back({{1, 5, PullRequest{{0, 0, 0}, false}}, "target"});
  return bad;
}

TEST(MessagesTest, BadMessagesAreNamedByWhatIsWrong) {
  for (const auto& [message, word] : BadMessages()) {
    const Status s = ValidateMessage(message, 3);
    EXPECT_FALSE(s.ok()) << word;
    EXPECT_NE(s.message().find(word), std::string::npos) << s.message();
  }
  EXPECT_TRUE(ValidateMessage(Keyframe(testing::LadderKeyframe(1, 3)), 3).ok());
}

TEST(MessagesTest, AnAgentDropsBadMessagesWithItsStateUnchanged) {
  testing::AgentSwarm<2> swarm(3, AgentOptions{});
  swarm.Run(1.0);
  for (SequenceId s = 0; s < 3; ++s) {
    const KeyframeRecord<2> k = testing::LadderKeyframe(0, s);
    ASSERT_TRUE(swarm.agent(0).AddLocalKeyframe(k.id, k.pose, k.edges).ok());
  }
  swarm.Run(1.0);
  const Agent<2>& agent = swarm.agent(0);
  const std::vector<KeyframeId> keyframes = agent.store().Keyframes();
  const std::vector<std::size_t> parts = agent.store().part_sizes();
  const PartitionStamp stamp = agent.partition_stamp();
  const std::vector<RobotId> members = agent.membership().members();
  std::size_t sent = 0;
  for (const auto& [message, word] : BadMessages()) {
    swarm.Inject(0, message);
    ++sent;
  }
  EXPECT_EQ(agent.statistics().dropped_invalid, sent);
  EXPECT_EQ(agent.store().Keyframes(), keyframes);
  EXPECT_EQ(agent.store().part_sizes(), parts);
  EXPECT_EQ(agent.partition_stamp(), stamp);
  EXPECT_EQ(agent.membership().members(), members);
}

TEST(MessagesTest, ALocalKeyframeOutOfSequenceIsRefused) {
  testing::AgentSwarm<2> swarm(2, AgentOptions{});
  const KeyframeRecord<2> k = testing::LadderKeyframe(0, 1);
  const Status s = swarm.agent(0).AddLocalKeyframe(k.id, k.pose, k.edges);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("not the next"), std::string::npos) << s.message();
  EXPECT_EQ(swarm.agent(0).store().size(), 0u);
}

}  // namespace
}  // namespace bdpgo::swarm

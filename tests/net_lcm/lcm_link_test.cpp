// LcmLink and LcmTransport over real LCM UDP multicast. ctest runs this binary inside a private
// network namespace (in_private_netns.sh), where multicast goes through loopback.
#include <chrono>
#include <lcm/lcm-cpp.hpp>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

#include <bdpgo/net_lcm/lcm_link.hpp>
#include <bdpgo/net_lcm/lcm_transport.hpp>

#include "swarm/swarm_testing.hpp"

namespace bdpgo::net_lcm {
namespace {

using std::chrono::milliseconds;

// Each test on its own port, so a late packet of one never reaches the next.
std::string NextUrl() {
  static int port = 7801;
  return "udpm://239.255.76.67:" + std::to_string(port++) + "?ttl=0";
}

LinkOptions Options(const std::string& url, RobotId robot) {
  LinkOptions o;
  o.url = url;
  o.robot = robot;
  o.swarm_size = 4;
  return o;
}

std::unique_ptr<LcmLink> Open(const LinkOptions& options) {
  return testing::ValueOrDie(LcmLink::Create(options));
}

std::vector<std::uint8_t> Bytes(std::size_t size, std::uint8_t seed) {
  std::vector<std::uint8_t> bytes(size);
  for (std::size_t i = 0; i < size; ++i) bytes[i] = static_cast<std::uint8_t>(i * 13 + seed);
  return bytes;
}

// Takes deliveries until `count` arrived or `timeout` passed.
std::vector<Delivery> Collect(LcmLink& link, std::size_t count, double timeout_s = 5.0) {
  std::vector<Delivery> got;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (got.size() < count && std::chrono::steady_clock::now() < end) {
    for (Delivery& d : link.Take(milliseconds(20))) got.push_back(std::move(d));
  }
  return got;
}

// Waits until `done` holds or 5 s passed (statistics are updated by the handler thread).
template <typename Condition>
bool Eventually(Condition done) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(milliseconds(10));
  }
  return true;
}

TEST(LcmLinkTest, SmallAndChunkedMessagesArriveWholeAndOwnOnesAreIgnored) {
  const std::string url = NextUrl();
  auto a = Open(Options(url, 0));
  auto b = Open(Options(url, 1));
  const auto small = Bytes(200, 1);
  const auto large = Bytes(300000, 2);  // 231 chunks
  a->Publish(WireKind::kHeartbeat, swarm::kBroadcast, small);
  a->Publish(WireKind::kKeyframes, 1, large);
  const std::vector<Delivery> got = Collect(*b, 2);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].kind, WireKind::kHeartbeat);
  EXPECT_EQ(got[0].bytes, small);
  EXPECT_EQ(got[0].target, swarm::kBroadcast);
  EXPECT_EQ(got[1].kind, WireKind::kKeyframes);
  EXPECT_EQ(got[1].bytes, large);
  EXPECT_EQ(got[1].sender, 0u);
  EXPECT_EQ(got[1].incarnation, a->incarnation());
  EXPECT_TRUE(Collect(*a, 1, 0.3).empty());
  // The heartbeat is A's own; the chunks of the large message are for robot 1 only.
  EXPECT_TRUE(Eventually([&] {
    return a->statistics().ignored_own == 1 && a->statistics().ignored_other_target == 231;
  }));
  EXPECT_EQ(b->statistics().rejected(), 0u);
}

TEST(LcmLinkTest, AMessageForOneRobotReachesOnlyIt) {
  const std::string url = NextUrl();
  auto a = Open(Options(url, 0));
  auto b = Open(Options(url, 1));
  auto c = Open(Options(url, 2));
  a->Publish(WireKind::kPull, 2, Bytes(50, 3));
  EXPECT_EQ(Collect(*c, 1).size(), 1u);
  EXPECT_TRUE(Collect(*b, 1, 0.3).empty());
  EXPECT_EQ(b->statistics().ignored_other_target, 1u);
}

TEST(LcmLinkTest, LostChunksAreRepairedByNacks) {
  const std::string url = NextUrl();
  LinkOptions lossy = Options(url, 0);
  lossy.send_loss = 0.05;
  auto a = Open(lossy);
  auto b = Open(Options(url, 1));
  const auto state = Bytes(2000000, 4);  // a 2 MB state sync: 1539 chunks
  a->Publish(WireKind::kKeyframes, swarm::kBroadcast, state);
  const std::vector<Delivery> got = Collect(*b, 1, 10.0);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].bytes, state);
  EXPECT_GT(a->statistics().packets_dropped_on_purpose, 40u);
  EXPECT_GT(b->statistics().nacks_sent, 0u);
  EXPECT_GT(a->statistics().chunks_resent, 40u);
}

TEST(LcmLinkTest, WithAKeyUnsignedAndWronglySignedPacketsAreRejected) {
  const std::string url = NextUrl();
  const auto secret = Bytes(32, 5);
  const auto other_secret = Bytes(32, 6);
  LinkOptions keyed = Options(url, 0);
  keyed.key = testing::ValueOrDie(SwarmKey::FromSecret(secret));
  LinkOptions receiver = keyed;
  receiver.robot = 1;
  LinkOptions wrong = Options(url, 2);
  wrong.key = testing::ValueOrDie(SwarmKey::FromSecret(other_secret));
  auto a = Open(keyed);
  auto b = Open(receiver);
  auto intruder = Open(wrong);
  auto open = Open(Options(url, 3));
  intruder->Publish(WireKind::kHeartbeat, swarm::kBroadcast, Bytes(40, 7));
  open->Publish(WireKind::kHeartbeat, swarm::kBroadcast, Bytes(40, 8));
  a->Publish(WireKind::kHeartbeat, swarm::kBroadcast, Bytes(40, 9));
  const std::vector<Delivery> got = Collect(*b, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].sender, 0u);
  EXPECT_TRUE(Eventually([&] { return b->statistics().rejected_unauthenticated == 2; }));
  EXPECT_TRUE(Collect(*b, 1, 0.3).empty());
  // A receiver without a key takes signed packets: the swarm is open to it anyway.
  EXPECT_EQ(Collect(*open, 2).size(), 2u);
}

// Records every datagram on the group, as an intruder would, and sends them again.
class Recorder {
 public:
  explicit Recorder(const std::string& url) : lcm_(url) {
    lcm_.subscribeFunction(
        "BDPGO_.*",
        +[](const lcm::ReceiveBuffer* buffer, const std::string& channel, Recorder* self) {
          const auto* bytes = static_cast<const std::uint8_t*>(buffer->data);
          const std::lock_guard lock(self->mutex_);
          self->packets_.emplace_back(channel,
                                      std::vector<std::uint8_t>(bytes, bytes + buffer->data_size));
        },
        this);
    thread_ = std::thread([this] {
      while (!stop_) lcm_.handleTimeout(10);
    });
  }
  ~Recorder() {
    stop_ = true;
    thread_.join();
  }
  std::size_t Recorded() {
    const std::lock_guard lock(mutex_);
    return packets_.size();
  }
  std::size_t Replay() {
    const std::lock_guard lock(mutex_);
    for (const auto& [channel, bytes] : packets_)
      lcm_.publish(channel, bytes.data(), static_cast<unsigned>(bytes.size()));
    return packets_.size();
  }
  void Publish(const std::string& channel, const std::vector<std::uint8_t>& bytes) {
    lcm_.publish(channel, bytes.data(), static_cast<unsigned>(bytes.size()));
  }

 private:
  lcm::LCM lcm_;
  std::mutex mutex_;
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> packets_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

TEST(LcmLinkTest, RecordedPacketsSentAgainAreRejectedAsReplays) {
  const std::string url = NextUrl();
  LinkOptions keyed = Options(url, 0);
  keyed.key = testing::ValueOrDie(SwarmKey::FromSecret(Bytes(32, 5)));
  LinkOptions receiver = keyed;
  receiver.robot = 1;
  auto b = Open(receiver);
  Recorder recorder(url);
  {
    auto a = Open(keyed);
    a->Publish(WireKind::kHeartbeat, swarm::kBroadcast, Bytes(40, 1));
    a->Publish(WireKind::kKeyframes, swarm::kBroadcast, Bytes(5000, 2));  // 4 chunks
    ASSERT_EQ(Collect(*b, 2).size(), 2u);
  }
  // The recorder's thread takes the datagrams from its socket on its own time.
  ASSERT_TRUE(Eventually([&] { return recorder.Recorded() == 5; }));
  const std::size_t replayed = recorder.Replay();
  EXPECT_EQ(replayed, 5u);
  EXPECT_TRUE(Eventually([&] { return b->statistics().rejected_replayed == 5; }));
  EXPECT_TRUE(Collect(*b, 1, 0.3).empty());
}

TEST(LcmLinkTest, GarbageAndForgedSizesAreCountedAndTheLinkGoesOn) {
  const std::string url = NextUrl();
  auto a = Open(Options(url, 0));
  auto b = Open(Options(url, 1));
  Recorder raw(url);
  raw.Publish("BDPGO_HB", Bytes(7, 1));  // shorter than a packet header
  std::vector<std::uint8_t> forged(200, 0);
  forged[8 + 4 + 4 + 1 + 8 + 8 + 1 + 8 + 4 + 4 + 4] = 0x7f;  // `size` = 2 GB
  raw.Publish("BDPGO_KF", forged);
  EXPECT_TRUE(Eventually([&] { return b->statistics().rejected_malformed == 2; }));
  a->Publish(WireKind::kHeartbeat, swarm::kBroadcast, Bytes(40, 2));
  EXPECT_EQ(Collect(*b, 1).size(), 1u);
}

TEST(LcmLinkTest, AnotherProcessSendingAsThisRobotIsRejected) {
  const std::string url = NextUrl();
  auto a = Open(Options(url, 1));
  auto impostor = Open(Options(url, 1));  // a second process started with the same --id
  impostor->Publish(WireKind::kHeartbeat, swarm::kBroadcast, Bytes(40, 1));
  EXPECT_TRUE(Eventually([&] { return a->statistics().rejected_malformed == 1; }));
  EXPECT_NE(a->statistics().last_rejected.find("another process sends as robot 1"),
            std::string::npos);
  EXPECT_TRUE(Collect(*a, 1, 0.3).empty());
}

TEST(LcmLinkTest, BadOptionsAreNamed) {
  LinkOptions o = Options(NextUrl(), 5);
  Result<std::unique_ptr<LcmLink>> link = LcmLink::Create(o);
  ASSERT_FALSE(link.ok());
  EXPECT_NE(link.status().message().find("--id 5"), std::string::npos);
  o.robot = 0;
  o.channel_prefix = "BAD.*";
  EXPECT_FALSE(LcmLink::Create(o).ok());
  EXPECT_EQ(WithReceiveBuffer("udpm://239.255.76.67:7667?ttl=1"),
            "udpm://239.255.76.67:7667?ttl=1&recv_buf_size=4194304");
  EXPECT_EQ(WithReceiveBuffer("udpm://239.255.76.67:7667"),
            "udpm://239.255.76.67:7667?recv_buf_size=4194304");
  EXPECT_EQ(*WithPortAndTtl("udpm://239.255.76.67:7667?ttl=0&recv_buf_size=9", 7700, 1),
            "udpm://239.255.76.67:7700?ttl=1&recv_buf_size=9");
  EXPECT_EQ(*WithPortAndTtl("udpm://239.255.76.67", 0, 2), "udpm://239.255.76.67?ttl=2");
  EXPECT_EQ(*WithPortAndTtl("udpm://239.255.76.67:7667?ttl=1", 0, -1),
            "udpm://239.255.76.67:7667?ttl=1");
  EXPECT_FALSE(WithPortAndTtl("memq://", 7700, 1).ok());
  EXPECT_FALSE(WithPortAndTtl("udpm://239.255.76.67", 70000, 1).ok());
}

TEST(LcmTransportTest, AgentsGetMessagesAndOnlyTheirOwnFrontEndsKeyframes) {
  const std::string url = NextUrl();
  LcmTransport<2> zero(Open(Options(url, 0)));
  LcmTransport<2> one(Open(Options(url, 1)));
  LinkOptions front_end = Options(url, 1);
  front_end.role = kFrontEndRole;
  auto front = Open(front_end);

  zero.Send(swarm::Message<2>{
      0, swarm::kBroadcast, swarm::Heartbeat{3, {1}, {1, 0, 0, 0}, {}, 0, false}});
  const swarm::KeyframeRecord<2> k = testing::LadderKeyframe(1, 0);
  front->Publish(WireKind::kFrontEndKeyframe,
                 1,
                 EncodeFrontEndKeyframe<2>(FrontEndKeyframe<2>{k.id, k.pose, k.edges}));
  front->Publish(WireKind::kFrontEndEnd, 1, EncodeFrontEndEnd({1}));
  Inbox<2> inbox;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while ((inbox.messages.empty() || inbox.keyframes.empty() || !inbox.end) &&
         std::chrono::steady_clock::now() < end) {
    Inbox<2> more = one.Take(milliseconds(20));
    for (auto& m : more.messages) inbox.messages.push_back(std::move(m));
    for (auto& f : more.keyframes) inbox.keyframes.push_back(std::move(f));
    if (more.end) inbox.end = more.end;
  }
  ASSERT_EQ(inbox.messages.size(), 1u);
  EXPECT_EQ(inbox.messages[0].sender, 0u);
  EXPECT_EQ(std::get<swarm::Heartbeat>(inbox.messages[0].payload).incarnation, 3u);
  ASSERT_EQ(inbox.keyframes.size(), 1u);
  EXPECT_EQ(inbox.keyframes[0].id, k.id);
  ASSERT_TRUE(inbox.end.has_value());
  EXPECT_EQ(inbox.end->keyframes, 1u);
  // Robot 0 is not the target of robot 1's front end.
  EXPECT_TRUE(zero.Take(milliseconds(300)).keyframes.empty());
  EXPECT_EQ(one.rejected(), 0u);
}

}  // namespace
}  // namespace bdpgo::net_lcm

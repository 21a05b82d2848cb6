#include <gtest/gtest.h>

#include <bdpgo/swarm/membership.hpp>

namespace bdpgo::swarm {
namespace {

using Robots = std::vector<RobotId>;

TEST(MembershipTest, TheComponentOfTheNeighbourListsIsTheSubSwarm) {
  Membership m(2, 5, {});
  m.OnHeartbeat(1, 1, {0, 2}, 0.0);
  m.OnHeartbeat(3, 1, {2}, 0.0);
  m.Update(0.0);
  // Robot 0 is reached through robot 1's list only: it is in the sub-swarm, 4 is not.
  EXPECT_EQ(m.alive(), (Robots{1, 3}));
  EXPECT_EQ(m.members(), (Robots{0, 1, 2, 3}));
  EXPECT_EQ(m.main(), 0u);
}

TEST(MembershipTest, SilentPeersLeaveAfterTheTimeout) {
  Membership m(0, 3, {.peer_timeout_s = 0.5, .stable_s = 0.5});
  m.OnHeartbeat(1, 1, {0}, 0.0);
  m.OnHeartbeat(2, 1, {0}, 0.0);
  m.Update(0.4);
  EXPECT_EQ(m.members(), (Robots{0, 1, 2}));
  m.OnHeartbeat(1, 1, {0}, 0.45);
  m.Update(0.6);
  EXPECT_EQ(m.members(), (Robots{0, 1}));
}

TEST(MembershipTest, TheMainActsOnlyAfterMembershipHasBeenStableForOneTimeout) {
  Membership m(0, 3, {.peer_timeout_s = 0.5, .stable_s = 0.5});
  m.Update(0.0);
  m.OnHeartbeat(1, 1, {0}, 1.0);
  m.Update(1.0);
  const std::uint64_t version = m.version();
  EXPECT_FALSE(m.stable(1.2));
  // A stale list flickers robot 2 in and out: each change restarts the wait.
  m.OnHeartbeat(1, 1, {0, 2}, 1.3);
  m.Update(1.3);
  EXPECT_EQ(m.members(), (Robots{0, 1, 2}));
  m.OnHeartbeat(1, 1, {0}, 1.4);
  m.Update(1.4);
  EXPECT_EQ(m.members(), (Robots{0, 1}));
  EXPECT_EQ(m.version(), version + 2);
  EXPECT_FALSE(m.stable(1.8));
  m.OnHeartbeat(1, 1, {0}, 1.85);
  m.Update(1.9);
  EXPECT_TRUE(m.stable(1.9));
}

TEST(MembershipTest, ARestartedPeerIsAChange) {
  Membership m(0, 2, {});
  m.OnHeartbeat(1, 7, {0}, 0.0);
  m.Update(0.0);
  const std::uint64_t version = m.version();
  m.OnHeartbeat(1, 7, {0}, 0.1);
  m.Update(0.1);
  EXPECT_EQ(m.version(), version);
  m.OnHeartbeat(1, 8, {}, 0.2);  // a new incarnation, which knows nobody yet
  m.Update(0.2);
  EXPECT_EQ(m.version(), version + 1);
  EXPECT_EQ(m.members(), (Robots{0, 1}));
}

}  // namespace
}  // namespace bdpgo::swarm

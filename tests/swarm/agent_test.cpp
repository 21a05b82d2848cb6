#include <cmath>
#include <variant>

#include <gtest/gtest.h>

#include <bdpgo/swarm/agent.hpp>

#include "swarm/swarm_testing.hpp"

namespace bdpgo::swarm {
namespace {

using testing::AgentSwarm;
using Robots = std::vector<RobotId>;

AgentOptions Quick() {
  AgentOptions options;
  options.solve_period_s = 2.0;
  options.repartition_interval = 10;
  return options;
}

// `rounds` ladder keyframes per live robot, one round every 0.5 s, then `settle` seconds.
void Grow(AgentSwarm<2>* swarm,
          std::size_t robots,
          SequenceId from,
          SequenceId to,
          const std::vector<bool>& alive,
          double settle = 5.0) {
  for (SequenceId s = from; s < to; ++s) {
    testing::AddLadderRound(swarm, robots, s, alive);
    swarm->Run(0.5);
  }
  swarm->Run(settle);
}

std::size_t PartsOf(const Agent<2>& agent, RobotId part) {
  return agent.store().part_sizes()[part];
}

TEST(AgentTest, EveryAgentEndsWithEveryKeyframeAndTheMainsPartition) {
  constexpr std::size_t kRobots = 4;
  AgentSwarm<2> swarm(kRobots, Quick());
  Grow(&swarm, kRobots, 0, 30, std::vector<bool>(kRobots, true));
  const Agent<2>& main = swarm.agent(0);
  EXPECT_EQ(main.store().size(), 120u);
  EXPECT_GT(main.statistics().repartitions, 0u);
  EXPECT_GT(main.statistics().sessions_started, 0u);
  EXPECT_EQ(main.partition_stamp().main, 0u);
  EXPECT_EQ(main.partition_members(), (Robots{0, 1, 2, 3}));
  for (RobotId r = 1; r < kRobots; ++r) {
    const Agent<2>& agent = swarm.agent(r);
    EXPECT_EQ(agent.store().Keyframes(), main.store().Keyframes());
    EXPECT_EQ(agent.partition_stamp(), main.partition_stamp());
    EXPECT_EQ(agent.store().part_sizes(), main.store().part_sizes());
    EXPECT_GT(agent.statistics().sessions_joined, 0u);
    EXPECT_EQ(agent.statistics().repartitions, 0u);  // only the main repartitions
  }
  // Balanced parts, and the sessions moved the estimates to the truth (the ladder's x).
  for (RobotId r = 0; r < kRobots; ++r) EXPECT_NEAR(PartsOf(main, r), 30.0, 4.0);
  const Pose<2> far = *main.store().Estimate(KeyframeId(3, 20));
  EXPECT_NEAR(far.translation().x(), 20.0, 1e-3);
  EXPECT_NEAR(far.translation().y(), 3.0, 1e-3);
}

TEST(AgentTest, AFailedRobotsPartsGoToTheSurvivorsAndItsKeyframesStay) {
  constexpr std::size_t kRobots = 3;
  AgentSwarm<2> swarm(kRobots, Quick());
  std::vector<bool> alive(kRobots, true);
  Grow(&swarm, kRobots, 0, 20, alive);
  ASSERT_GT(PartsOf(swarm.agent(0), 1), 0u);
  swarm.Kill(1);
  alive[1] = false;
  Grow(&swarm, kRobots, 20, 30, alive);
  for (RobotId r : {0u, 2u}) {
    const Agent<2>& agent = swarm.agent(r);
    EXPECT_EQ(agent.membership().members(), (Robots{0, 2}));
    EXPECT_EQ(agent.partition_members(), (Robots{0, 2}));
    EXPECT_EQ(PartsOf(agent, 1), 0u);          // redistributed
    EXPECT_EQ(agent.store().known()[1], 20u);  // its keyframes that reached us are kept
    EXPECT_EQ(agent.GraphKeyframes().size(), 80u);
  }
  EXPECT_EQ(swarm.agent(0).store().part_sizes(), swarm.agent(2).store().part_sizes());
  // DPGO went on after the failure, over robot 1's keyframes too.
  const Pose<2> orphan = *swarm.agent(2).store().Estimate(KeyframeId(1, 19));
  EXPECT_NEAR(orphan.translation().x(), 19.0, 1e-3);
}

TEST(AgentTest, PartitionEpochsResolveAfterASplitAndAMerge) {
  constexpr std::size_t kRobots = 4;
  AgentSwarm<2> swarm(kRobots, Quick());
  const std::vector<bool> alive(kRobots, true);
  Grow(&swarm, kRobots, 0, 10, alive);
  swarm.Split({0, 1});
  Grow(&swarm, kRobots, 10, 20, alive);
  const PartitionStamp left = swarm.agent(1).partition_stamp();
  const PartitionStamp right = swarm.agent(3).partition_stamp();
  EXPECT_EQ(left.main, 0u);
  EXPECT_EQ(right.main, 2u);  // robot 2 became the main of {2, 3}
  EXPECT_EQ(swarm.agent(3).partition_members(), (Robots{2, 3}));
  swarm.Merge();
  Grow(&swarm, kRobots, 20, 22, alive);
  const PartitionStamp merged = swarm.agent(0).partition_stamp();
  EXPECT_EQ(merged.main, 0u);
  EXPECT_GT(merged.epoch, std::max(left.epoch, right.epoch));
  for (RobotId r = 0; r < kRobots; ++r) {
    EXPECT_EQ(swarm.agent(r).partition_stamp(), merged);
    EXPECT_EQ(swarm.agent(r).store().size(), 88u);  // the halves pulled each other's keyframes
    EXPECT_EQ(swarm.agent(r).store().part_sizes(), swarm.agent(0).store().part_sizes());
  }
}

TEST(AgentTest, BaselineKeepsEveryKeyframeInItsRobotsPart) {
  constexpr std::size_t kRobots = 3;
  AgentOptions options = Quick();
  options.method = AgentMethod::kBaseline;
  AgentSwarm<2> swarm(kRobots, options);
  Grow(&swarm, kRobots, 0, 15, std::vector<bool>(kRobots, true));
  for (RobotId r = 0; r < kRobots; ++r) {
    EXPECT_EQ(swarm.agent(r).store().part_sizes(), (std::vector<std::size_t>{15, 15, 15}));
    EXPECT_EQ(swarm.agent(r).statistics().repartitions, 0u);
  }
  EXPECT_GT(swarm.agent(0).statistics().sessions_started, 0u);
}

}  // namespace
}  // namespace bdpgo::swarm

namespace bdpgo::swarm {
namespace {

TEST(AgentIdleTest, TheSwarmIsIdleOnlyOnceEveryFrontEndIsDoneAndASessionCoveredAll) {
  constexpr std::size_t kRobots = 3;
  AgentSwarm<2> swarm(kRobots, Quick());
  Grow(&swarm, kRobots, 0, 10, std::vector<bool>(kRobots, true));
  for (RobotId r = 0; r < kRobots; ++r) EXPECT_FALSE(swarm.agent(r).SwarmIdle());
  swarm.agent(0).FinishFrontEnd();
  swarm.agent(1).FinishFrontEnd();
  swarm.Run(5.0);
  for (RobotId r = 0; r < kRobots; ++r) EXPECT_FALSE(swarm.agent(r).SwarmIdle()) << r;
  swarm.agent(2).FinishFrontEnd();
  swarm.Run(0.5);  // heartbeats carry it
  for (RobotId r = 0; r < kRobots; ++r) {
    EXPECT_TRUE(swarm.agent(r).SwarmIdle()) << r;
    EXPECT_EQ(swarm.agent(r).last_completed_session_keyframes(), 30u);
  }
  // A new keyframe (a late one of a front end) makes work again until a session covers it.
  const KeyframeRecord<2> late = testing::LadderKeyframe(0, 10);
  ASSERT_TRUE(swarm.agent(0).AddLocalKeyframe(late.id, late.pose, late.edges).ok());
  EXPECT_FALSE(swarm.agent(0).SwarmIdle());
  swarm.Run(5.0);
  for (RobotId r = 0; r < kRobots; ++r) {
    EXPECT_TRUE(swarm.agent(r).SwarmIdle()) << r;
    EXPECT_EQ(swarm.agent(r).last_completed_session_keyframes(), 31u);
  }
}

TEST(AgentIdleTest, ARobotMissingAPeersLastResultIsNotIdleUntilItHasIt) {
  constexpr std::size_t kRobots = 3;
  AgentSwarm<2> swarm(kRobots, Quick());
  Grow(&swarm, kRobots, 0, 10, std::vector<bool>(kRobots, true));
  // Robot 1's results, repeats and answers to pulls alike, stop reaching robot 0; heartbeats
  // still tell robot 0 that robot 1 has finished the session.
  swarm.LoseWhere([](const swarm::Message<2>& m, RobotId to) {
    return m.sender == 1 && to == 0 && std::holds_alternative<swarm::DpgoDone<2>>(m.payload);
  });
  const KeyframeRecord<2> late = testing::LadderKeyframe(1, 10);
  ASSERT_TRUE(swarm.agent(1).AddLocalKeyframe(late.id, late.pose, late.edges).ok());
  for (RobotId r = 0; r < kRobots; ++r) swarm.agent(r).FinishFrontEnd();
  swarm.Run(5.0);
  ASSERT_EQ(swarm.agent(0).last_completed_session_keyframes(), 31u);
  EXPECT_FALSE(swarm.agent(0).SwarmIdle()) << "robot 0 would stop with robot 1's older poses";
  EXPECT_TRUE(swarm.agent(2).SwarmIdle());
  swarm.LoseWhere({});
  swarm.Run(2.0);  // the next heartbeat's pull fetches the result
  EXPECT_TRUE(swarm.agent(0).SwarmIdle());
  for (SequenceId s = 0; s <= 10; ++s) {
    const KeyframeId id(1, s);
    const Pose<2> at_robot0 = *swarm.agent(0).store().Estimate(id);
    const Pose<2> at_robot1 = *swarm.agent(1).store().Estimate(id);
    EXPECT_EQ(at_robot0.translation(), at_robot1.translation()) << id.ToString();
    EXPECT_EQ(at_robot0.rotation(), at_robot1.rotation()) << id.ToString();
  }
}

TEST(AgentIdleTest, NoSessionRepeatsAnUnchangedGraph) {
  constexpr std::size_t kRobots = 3;
  AgentSwarm<2> swarm(kRobots, Quick());
  Grow(&swarm, kRobots, 0, 10, std::vector<bool>(kRobots, true));
  const std::size_t started = swarm.agent(0).statistics().sessions_started;
  swarm.Run(10.0);  // five solve periods with nothing new
  EXPECT_EQ(swarm.agent(0).statistics().sessions_started, started);
  const KeyframeRecord<2> late = testing::LadderKeyframe(0, 10);
  ASSERT_TRUE(swarm.agent(0).AddLocalKeyframe(late.id, late.pose, late.edges).ok());
  swarm.Run(3.0);
  EXPECT_EQ(swarm.agent(0).statistics().sessions_started, started + 1);
}

TEST(AgentOptionsTest, FennelWorkCapIsRefusedWithTheAlternative) {
  AgentOptions options;
  ASSERT_TRUE(options.Validate().ok());
  options.fennel.max_work_imbalance = 1.05;
  const Status status = options.Validate();
  EXPECT_NE(status.message().find("max_work_imbalance"), std::string::npos);
  EXPECT_NE(status.message().find("work_tolerance"), std::string::npos);
}

TEST(AgentOptionsTest, AFactorToleranceOutsideZeroToOneIsRefused) {
  AgentOptions options;
  options.factor_balance.tolerance = 1.5;
  const Status status = options.Validate();
  EXPECT_NE(status.message().find("factor balance tolerance = 1.5"), std::string::npos)
      << status.message();
}

TEST(AgentOptionsTest, WorkSizedPartsAreRefusedWithTheAlternative) {
  AgentOptions options;
  options.repartition.part_size = partition::PartSize::kWork;
  const Status status = options.Validate();
  EXPECT_NE(status.message().find("part_size work"), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("work_tolerance"), std::string::npos) << status.message();
}

}  // namespace
}  // namespace bdpgo::swarm

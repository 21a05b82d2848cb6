#include <gtest/gtest.h>

#include <bdpgo/io/generators.hpp>
#include <bdpgo/sim/swarm_simulation.hpp>

#include "testing/testing.hpp"

namespace bdpgo::sim {
namespace {

using testing::ValueOrDie;

Scenario<2> CityScenario(int robots, int poses = 400) {
  io::ManhattanOptions city;
  city.poses = poses;
  ScenarioOptions options;
  options.robots = robots;
  options.rate = 2.0;
  return ValueOrDie(MakeScenario(ValueOrDie(io::GenerateManhattan(city)).noisy, options));
}

SimulationReport Simulate(const Scenario<2>& scenario, const SimulationOptions& options) {
  return ValueOrDie(SimulateSwarm(scenario, options));
}

TEST(SwarmSimulationTest, OnARouterEveryAgentEndsWithEveryKeyframeAndOnePartition) {
  const Scenario<2> scenario = CityScenario(5);
  const SimulationReport r = Simulate(scenario, SimulationOptions{});
  EXPECT_EQ(r.total_keyframes, 400u);
  EXPECT_EQ(r.coverage_min, 1.0);
  ASSERT_EQ(r.subswarms.size(), 1u);
  const SubswarmReport& s = r.subswarms[0];
  EXPECT_EQ(s.members, (std::vector<RobotId>{0, 1, 2, 3, 4}));
  EXPECT_TRUE(s.connected);
  EXPECT_TRUE(s.members_agree);  // the same keyframes and the same parts everywhere
  EXPECT_GT(r.dpgo_sessions, 0u);
  EXPECT_GT(s.optimum_cost, 0.0);
  EXPECT_GE(s.final_cost, s.optimum_cost * (1.0 - 1e-9));  // no estimate beats the optimum
  EXPECT_LT(s.relative_gap, 0.05);
  for (const AgentReport& a : r.agents) EXPECT_EQ(a.partition, r.agents[0].partition);
}

TEST(SwarmSimulationTest, RandomLossIsRepairedByAntiEntropy) {
  const Scenario<2> scenario = CityScenario(5);
  SimulationOptions options;
  options.network.loss = 0.1;
  const SimulationReport r = Simulate(scenario, options);
  EXPECT_EQ(r.coverage_min, 1.0);
  EXPECT_GT(r.traffic.at("keyframes").lost, 0u);
  EXPECT_GT(r.traffic.at("pull").messages, 0u);
  ASSERT_EQ(r.subswarms.size(), 1u);
  EXPECT_GE(r.subswarms[0].final_cost, r.subswarms[0].optimum_cost * (1.0 - 1e-9));
  EXPECT_LT(r.subswarms[0].relative_gap, 0.05);
}

TEST(SwarmSimulationTest, TheSameSeedGivesTheSameReport) {
  const Scenario<2> scenario = CityScenario(4, 250);
  SimulationOptions options;
  options.network.loss = 0.05;
  options.failures.push_back({2, 30.0});
  const SimulationReport a = Simulate(scenario, options);
  const SimulationReport b = Simulate(scenario, options);
  EXPECT_EQ(a.simulated_s, b.simulated_s);
  EXPECT_EQ(a.total_keyframes, b.total_keyframes);
  ASSERT_EQ(a.agents.size(), b.agents.size());
  for (std::size_t k = 0; k < a.agents.size(); ++k) {
    EXPECT_EQ(a.agents[k].keyframes_digest, b.agents[k].keyframes_digest);
    EXPECT_EQ(a.agents[k].partition_digest, b.agents[k].partition_digest);
    EXPECT_EQ(a.agents[k].statistics.received, b.agents[k].statistics.received);
  }
  ASSERT_EQ(a.subswarms.size(), b.subswarms.size());
  for (std::size_t k = 0; k < a.subswarms.size(); ++k)
    EXPECT_EQ(a.subswarms[k].final_cost, b.subswarms[k].final_cost);
  for (const auto& [type, count] : a.traffic) EXPECT_EQ(count.bytes, b.traffic.at(type).bytes);
  options.network.seed = 2;
  EXPECT_NE(Simulate(scenario, options).traffic.at("heartbeat").lost,
            a.traffic.at("heartbeat").lost);
}

TEST(SwarmSimulationTest, ACutRobotRejoinsAndCatchesUp) {
  const Scenario<2> scenario = CityScenario(4, 300);
  SimulationOptions options;
  options.cuts.push_back({3, 20.0, 60.0});
  const SimulationReport r = Simulate(scenario, options);
  ASSERT_EQ(r.subswarms.size(), 1u);
  EXPECT_EQ(r.coverage_min, 1.0);
  EXPECT_TRUE(r.subswarms[0].members_agree);
}

TEST(SwarmSimulationTest, TheMainEvensThePartsPredictedDgsWork) {
  const Scenario<2> scenario = CityScenario(5);
  SimulationOptions options;  // the agents' default: no factor balance
  const SimulationReport by_count = Simulate(scenario, options);
  options.agent.factor_balance.tolerance = 0.03;
  const SimulationReport balanced = Simulate(scenario, options);
  ASSERT_EQ(by_count.subswarms.size(), 1u);
  ASSERT_EQ(balanced.subswarms.size(), 1u);
  EXPECT_EQ(by_count.agents[0].statistics.factor_refinements, 0u);
  EXPECT_GT(balanced.agents[0].statistics.factor_refinements, 0u);
  const SubswarmReport& s = balanced.subswarms[0];
  EXPECT_TRUE(s.members_agree);
  EXPECT_LT(s.predicted_work_balance, by_count.subswarms[0].predicted_work_balance);
  EXPECT_LE(s.predicted_work_balance, 1.05);
  EXPECT_LT(s.relative_gap, 0.05);
}

TEST(SwarmSimulationTest, BadOptionsAreRefusedByName) {
  const Scenario<2> scenario = CityScenario(3, 60);
  SimulationOptions options;
  options.failures.push_back({7, 1.0});
  const auto r = SimulateSwarm(scenario, options);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("robot 7"), std::string::npos);
  options.failures.clear();
  options.network.loss = 1.0;
  EXPECT_FALSE(SimulateSwarm(scenario, options).ok());
}

}  // namespace
}  // namespace bdpgo::sim

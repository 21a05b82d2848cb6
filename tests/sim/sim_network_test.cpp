#include <gtest/gtest.h>

#include <bdpgo/sim/sim_network.hpp>

namespace bdpgo::sim {
namespace {

using Robots = std::vector<RobotId>;

// Robots on the x axis at fixed places; records every delivery with its time.
struct Line {
  explicit Line(std::vector<double> positions) : x(std::move(positions)) {}

  std::vector<double> x;
  EventQueue queue;
  std::vector<std::pair<RobotId, double>> deliveries;

  SimNetwork<2> Network(const NetworkOptions& options) {
    return SimNetwork<2>(
        x.size(),
        options,
        queue,
        [this](RobotId r, double) { return Vector<3>(x[r], 0.0, 0.0); },
        [this](RobotId to, const swarm::Message<2>&) { deliveries.emplace_back(to, queue.now()); });
  }
  void Drain() {
    while (queue.RunNext(1e9)) {
    }
  }
};

swarm::Message<2> Beat(RobotId sender) {
  return {sender, swarm::kBroadcast, swarm::Heartbeat{1, {}, {0, 0, 0}, {}, 0}};
}

TEST(SimNetworkTest, AdHocReachIsTheMeshComponentWithALatencyPerHop) {
  Line line({0.0, 8.0, 16.0, 40.0});
  NetworkOptions options;
  options.mode = NetworkMode::kAdhoc;
  options.range_m = 10.0;
  SimNetwork<2> network = line.Network(options);
  EXPECT_EQ(network.Components(0.0), (std::vector<Robots>{{0, 1, 2}, {3}}));
  network.endpoint(0).Send(Beat(0));
  line.Drain();
  // Robot 2 is out of robot 0's range but one robot away: two hops.
  ASSERT_EQ(line.deliveries.size(), 2u);
  EXPECT_EQ(line.deliveries[0].first, 1u);
  EXPECT_DOUBLE_EQ(line.deliveries[0].second, 0.02);
  EXPECT_EQ(line.deliveries[1].first, 2u);
  EXPECT_DOUBLE_EQ(line.deliveries[1].second, 0.04);
  EXPECT_EQ(network.traffic().at("heartbeat").messages, 1u);
}

TEST(SimNetworkTest, FailuresAndCutsRemoveRobotsFromReach) {
  Line line({0.0, 1.0, 2.0});
  SimNetwork<2> network = line.Network(NetworkOptions{});
  EXPECT_EQ(network.Components(0.0), (std::vector<Robots>{{0, 1, 2}}));
  network.Isolate(1, true);
  EXPECT_EQ(network.Components(0.0), (std::vector<Robots>{{0, 2}, {1}}));
  network.Isolate(1, false);
  network.Fail(2);
  EXPECT_EQ(network.Components(0.0), (std::vector<Robots>{{0, 1}}));
  network.endpoint(2).Send(Beat(2));  // a failed robot sends nothing
  network.endpoint(0).Send(Beat(0));
  line.Drain();
  EXPECT_EQ(line.deliveries, (std::vector<std::pair<RobotId, double>>{{1, 0.02}}));
}

TEST(SimNetworkTest, LossAndBandwidthAreDeterministicForASeed) {
  const auto run = [](std::uint64_t seed) {
    Line line({0.0, 1.0, 2.0});
    NetworkOptions options;
    options.loss = 0.3;
    options.bandwidth = 1000.0;  // bytes per second
    options.seed = seed;
    SimNetwork<2> network = line.Network(options);
    for (int k = 0; k < 200; ++k) network.endpoint(0).Send(Beat(0));
    line.Drain();
    return std::make_pair(line.deliveries, network.traffic().at("heartbeat").lost);
  };
  const auto a = run(1);
  EXPECT_EQ(a, run(1));
  EXPECT_NE(a.second, run(2).second);
  EXPECT_NEAR(static_cast<double>(a.second) / 400.0, 0.3, 0.07);
  // Messages leave one after another: the last one waits for the 199 before it.
  const double bytes = static_cast<double>(swarm::WireSize(Beat(0)));
  EXPECT_NEAR(a.first.back().second, 200.0 * bytes / 1000.0 + 0.02, 1e-9);
}

TEST(SimNetworkTest, BadOptionsAreNamed) {
  NetworkOptions options;
  options.loss = 1.0;
  EXPECT_NE(options.Validate().message().find("loss"), std::string::npos);
  options = {};
  options.range_m = 0.0;
  EXPECT_NE(options.Validate().message().find("range"), std::string::npos);
}

}  // namespace
}  // namespace bdpgo::sim

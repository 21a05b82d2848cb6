// A collaborative SLAM front end feeding BDPGO: two robots drive a square each and the second
// sees the first now and then (inter-robot loop closures). Each robot's keyframes, odometry and
// loop closures go to its own swarm::Agent, which partitions the shared graph and optimizes it
// with the other agent (DGS sessions); the front end then reads the optimized poses back.
//
// Here both agents run in one process on a simulated clock and a perfect in-memory radio. On
// robots, each agent runs in its own process over LCM instead: net_lcm::LcmTransport is the
// Transport, SteadyClock the clock (see `bdpgo agent` and docs/net_lcm.md).
#include <cmath>
#include <deque>
#include <iostream>
#include <memory>
#include <vector>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/swarm/agent.hpp>

using bdpgo::KeyframeId;
using bdpgo::Pose;
using bdpgo::RobotId;

namespace {

constexpr int kRobots = 2;
constexpr int kKeyframes = 40;

// Every message reaches the other robot at the next delivery.
class Radio {
 public:
  class Port final : public bdpgo::swarm::Transport<2> {
   public:
    explicit Port(Radio* radio) : radio_(radio) {}
    void Send(const bdpgo::swarm::Message<2>& message) override {
      radio_->mail_.push_back(message);
    }

   private:
    Radio* radio_;
  };
  void Deliver(std::vector<std::unique_ptr<bdpgo::swarm::Agent<2>>>& agents) {
    while (!mail_.empty()) {
      const bdpgo::swarm::Message<2> message = std::move(mail_.front());
      mail_.pop_front();
      for (auto& agent : agents) agent->Receive(message);  // an agent ignores its own
    }
  }

 private:
  std::deque<bdpgo::swarm::Message<2>> mail_;
};

// Where robot r truly is at keyframe k: around a 10 m square, robot 1 two metres beside robot 0.
Pose<2> Truth(RobotId r, int k) {
  const double side = 10.0;
  const int leg = k / 10;
  const double along = side * (k % 10) / 10.0;
  const double x[] = {along, side, side - along, 0.0};
  const double y[] = {0.0, along, side, side - along};
  const double angle = leg * M_PI / 2.0;
  return Pose<2>(Eigen::Rotation2Dd(angle).toRotationMatrix(),
                 bdpgo::Vector<2>(x[leg], y[leg] + 2.0 * r));
}

double RmsError(const std::vector<std::unique_ptr<bdpgo::swarm::Agent<2>>>& agents,
                bool after,
                const std::vector<std::vector<Pose<2>>>& front_end) {
  double sum = 0.0;
  for (RobotId r = 0; r < kRobots; ++r) {
    for (int k = 0; k < kKeyframes; ++k) {
      const Pose<2> estimate =
          after ? *agents[0]->store().Estimate(KeyframeId(r, k)) : front_end[r][k];
      sum += (estimate.translation() - Truth(r, k).translation()).squaredNorm();
    }
  }
  return std::sqrt(sum / (kRobots * kKeyframes));
}

}  // namespace

int main() {
  bdpgo::ManualClock clock;
  Radio radio;
  std::vector<std::unique_ptr<Radio::Port>> ports;
  std::vector<std::unique_ptr<bdpgo::swarm::Agent<2>>> agents;
  for (RobotId r = 0; r < kRobots; ++r) {
    bdpgo::swarm::AgentOptions options;
    options.id = r;
    options.swarm_size = kRobots;
    options.solve_period_s = 5.0;
    ports.push_back(std::make_unique<Radio::Port>(&radio));
    agents.push_back(std::make_unique<bdpgo::swarm::Agent<2>>(options, *ports.back(), clock));
  }
  const auto run = [&](double seconds) {
    for (double t = 0.0; t < seconds; t += 0.05) {
      clock.Advance(0.05);
      for (auto& agent : agents) agent->Tick();
      radio.Deliver(agents);
    }
  };

  // The front ends: odometry with a small heading bias, so the estimates drift; exact loop
  // closures from robot 0's keyframe k to robot 1's every 5 keyframes, and each square closed.
  const Pose<2> bias(Eigen::Rotation2Dd(0.02).toRotationMatrix(), bdpgo::Vector<2>::Zero());
  std::vector<std::vector<Pose<2>>> front_end(kRobots);
  for (int k = 0; k < kKeyframes; ++k) {
    for (RobotId r = 0; r < kRobots; ++r) {
      std::vector<bdpgo::swarm::EdgeRecord<2>> edges;
      Pose<2> estimate = Truth(r, 0);
      if (k > 0) {
        const Pose<2> odometry = Truth(r, k - 1).Between(Truth(r, k)) * bias;
        edges.push_back({KeyframeId(r, k - 1), KeyframeId(r, k), odometry});
        estimate = front_end[r][k - 1] * odometry;
      }
      if (r == 1 && k % 5 == 0)
        edges.push_back({KeyframeId(0, k), KeyframeId(1, k), Truth(0, k).Between(Truth(1, k))});
      if (k == kKeyframes - 1)
        edges.push_back({KeyframeId(r, k), KeyframeId(r, 0), Truth(r, k).Between(Truth(r, 0))});
      front_end[r].push_back(estimate);
      const bdpgo::Status added = agents[r]->AddLocalKeyframe(KeyframeId(r, k), estimate, edges);
      if (!added.ok()) {
        std::cerr << added.ToString() << '\n';
        return 1;
      }
    }
    run(0.5);
  }
  for (auto& agent : agents) agent->FinishFrontEnd();
  for (int waited = 0; !(agents[0]->SwarmIdle() && agents[1]->SwarmIdle()); ++waited) {
    if (waited > 1200) {
      std::cerr << "the swarm did not settle\n";
      return 1;
    }
    run(0.1);
  }
  std::cout << "keyframes " << agents[0]->store().size() << ", DPGO sessions "
            << agents[0]->statistics().sessions_completed << ", position error (RMS): front end "
            << RmsError(agents, false, front_end) << " m, optimized "
            << RmsError(agents, true, front_end) << " m\n";
  const Pose<2> last = *agents[1]->store().Estimate(KeyframeId(1, kKeyframes - 1));
  std::cout << "robot 1's last keyframe: (" << last.translation().x() << ", "
            << last.translation().y() << ")\n";
  return 0;
}

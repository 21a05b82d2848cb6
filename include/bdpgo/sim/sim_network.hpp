// The simulated radio between the robots of a swarm simulation, on the discrete-event queue.
//  - router: every robot reaches every other (one hop), as through an access point;
//  - adhoc: a mesh: robots within `range_m` of each other (at their current positions) are
//    linked, and a message reaches every robot of the sender's connected component, one latency
//    per hop.
// Each delivery is lost with probability `loss`; a sender's messages leave one after another at
// `bandwidth` bytes per second (0: unlimited); failed robots neither send nor receive, and an
// isolated robot (a cut link) reaches nobody until restored. Random draws come from one seeded
// generator in the order of the sends, so a simulation is deterministic for a seed.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <bdpgo/core/event_queue.hpp>
#include <bdpgo/core/rng.hpp>
#include <bdpgo/swarm/transport.hpp>

namespace bdpgo::sim {

enum class NetworkMode { kRouter, kAdhoc };
const char* ToString(NetworkMode mode);
bool FromString(std::string_view name, NetworkMode* mode);

struct NetworkOptions {
  NetworkMode mode = NetworkMode::kRouter;
  double range_m = 10.0;    // adhoc only, > 0
  double latency_s = 0.02;  // per hop, ≥ 0 (the paper's scripts: 20 ms)
  double loss = 0.0;        // per delivery, in [0, 1)
  double bandwidth = 0.0;   // bytes per second per sender; 0: unlimited
  std::uint64_t seed = 1;
  [[nodiscard]] Status Validate() const;
};

struct TrafficCount {
  std::size_t messages = 0;  // sent (a broadcast counts once)
  std::size_t bytes = 0;     // sent
  std::size_t deliveries = 0;
  std::size_t lost = 0;  // deliveries dropped by random loss
};

template <int D>
class SimNetwork {
 public:
  using Deliver = std::function<void(RobotId to, const swarm::Message<D>& message)>;
  // The position of a robot at a time (adhoc mode).
  using Position = std::function<Vector<3>(RobotId robot, double time)>;

  // `queue` must outlive the network; `deliver` is called at each delivery's time.
  SimNetwork(std::size_t robots,
             const NetworkOptions& options,
             EventQueue& queue,
             Position position,
             Deliver deliver);
  ~SimNetwork();
  SimNetwork(const SimNetwork&) = delete;
  SimNetwork& operator=(const SimNetwork&) = delete;

  // The transport robot r's agent sends through.
  [[nodiscard]] swarm::Transport<D>& endpoint(RobotId robot);
  // From now on the robot neither sends nor receives.
  void Fail(RobotId robot);
  [[nodiscard]] bool alive(RobotId robot) const { return alive_[robot]; }
  // Cuts (true) or restores (false) all of a robot's links.
  void Isolate(RobotId robot, bool isolated);
  // The groups of live robots that reach each other at `time`, each ascending, by first robot.
  [[nodiscard]] std::vector<std::vector<RobotId>> Components(double time) const;
  // By message type (swarm::TypeName).
  [[nodiscard]] const std::map<std::string, TrafficCount>& traffic() const { return traffic_; }

 private:
  class Endpoint;
  void Send(RobotId from, const swarm::Message<D>& message);
  // Hops from `from` to every robot (−1: out of reach) at `time`.
  [[nodiscard]] std::vector<int> Hops(RobotId from, double time) const;
  [[nodiscard]] bool Linked(RobotId a, RobotId b, double time) const;

  NetworkOptions options_;
  EventQueue& queue_;
  Position position_;
  Deliver deliver_;
  Rng rng_;
  std::vector<std::unique_ptr<Endpoint>> endpoints_;
  std::vector<bool> alive_;
  std::vector<bool> isolated_;
  std::vector<double> busy_until_;
  std::map<std::string, TrafficCount> traffic_;
};

}  // namespace bdpgo::sim

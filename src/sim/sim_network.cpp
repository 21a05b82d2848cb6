#include <algorithm>
#include <cmath>
#include <deque>

#include <fmt/format.h>

#include <bdpgo/core/enum_names.hpp>
#include <bdpgo/sim/sim_network.hpp>

namespace bdpgo::sim {
namespace {

constexpr EnumNames<NetworkMode, 2> kModeNames = {{
    {NetworkMode::kRouter, "router"},
    {NetworkMode::kAdhoc, "adhoc"},
}};

}  // namespace

const char* ToString(NetworkMode mode) { return NameOf(kModeNames, mode); }
bool FromString(std::string_view name, NetworkMode* mode) {
  return ValueOf(kModeNames, name, mode);
}

Status NetworkOptions::Validate() const {
  if (!(range_m > 0.0) || !std::isfinite(range_m)) {
    return Status::InvalidArgument(fmt::format("range {:g} m must be > 0", range_m));
  }
  if (!(latency_s >= 0.0) || !std::isfinite(latency_s)) {
    return Status::InvalidArgument(fmt::format("latency {:g} s must be >= 0", latency_s));
  }
  if (!(loss >= 0.0 && loss < 1.0)) {
    return Status::InvalidArgument(fmt::format("loss {:g} must be in [0, 1)", loss));
  }
  if (!(bandwidth >= 0.0) || !std::isfinite(bandwidth)) {
    return Status::InvalidArgument(fmt::format("bandwidth {:g} B/s must be >= 0", bandwidth));
  }
  return Status::Ok();
}

template <int D>
class SimNetwork<D>::Endpoint final : public swarm::Transport<D> {
 public:
  Endpoint(SimNetwork& network, RobotId robot) : network_(network), robot_(robot) {}
  void Send(const swarm::Message<D>& message) override { network_.Send(robot_, message); }

 private:
  SimNetwork& network_;
  RobotId robot_;
};

template <int D>
SimNetwork<D>::SimNetwork(std::size_t robots,
                          const NetworkOptions& options,
                          EventQueue& queue,
                          Position position,
                          Deliver deliver)
    : options_(options),
      queue_(queue),
      position_(std::move(position)),
      deliver_(std::move(deliver)),
      rng_(options.seed),
      alive_(robots, true),
      isolated_(robots, false),
      busy_until_(robots, 0.0) {
  BDPGO_ASSERT(options.Validate().ok(), "network options are validated by the caller");
  for (RobotId r = 0; r < robots; ++r) endpoints_.push_back(std::make_unique<Endpoint>(*this, r));
}

template <int D>
SimNetwork<D>::~SimNetwork() = default;

template <int D>
swarm::Transport<D>& SimNetwork<D>::endpoint(RobotId robot) {
  return *endpoints_.at(robot);
}

template <int D>
void SimNetwork<D>::Fail(RobotId robot) {
  alive_.at(robot) = false;
}

template <int D>
void SimNetwork<D>::Isolate(RobotId robot, bool isolated) {
  isolated_.at(robot) = isolated;
}

template <int D>
bool SimNetwork<D>::Linked(RobotId a, RobotId b, double time) const {
  if (!alive_[a] || !alive_[b] || isolated_[a] || isolated_[b]) return false;
  if (options_.mode == NetworkMode::kRouter) return true;
  return (position_(a, time) - position_(b, time)).norm() <= options_.range_m;
}

template <int D>
std::vector<int> SimNetwork<D>::Hops(RobotId from, double time) const {
  const std::size_t n = alive_.size();
  std::vector<int> hops(n, -1);
  hops[from] = 0;
  std::deque<RobotId> frontier{from};
  while (!frontier.empty()) {
    const RobotId r = frontier.front();
    frontier.pop_front();
    for (RobotId s = 0; s < n; ++s) {
      if (hops[s] < 0 && Linked(r, s, time)) {
        hops[s] = hops[r] + 1;
        frontier.push_back(s);
      }
    }
  }
  return hops;
}

template <int D>
std::vector<std::vector<RobotId>> SimNetwork<D>::Components(double time) const {
  std::vector<std::vector<RobotId>> components;
  std::vector<bool> placed(alive_.size(), false);
  for (RobotId r = 0; r < alive_.size(); ++r) {
    if (!alive_[r] || placed[r]) continue;
    const std::vector<int> hops = Hops(r, time);
    std::vector<RobotId> component;
    for (RobotId s = 0; s < alive_.size(); ++s) {
      if (hops[s] >= 0) {
        placed[s] = true;
        component.push_back(s);
      }
    }
    components.push_back(std::move(component));
  }
  return components;
}

template <int D>
void SimNetwork<D>::Send(RobotId from, const swarm::Message<D>& message) {
  if (!alive_[from]) return;
  const double now = queue_.now();
  const std::size_t bytes = swarm::WireSize(message);
  TrafficCount& count = traffic_[swarm::TypeName(message)];
  ++count.messages;
  count.bytes += bytes;
  double departure = now;
  if (options_.bandwidth > 0.0) {
    departure = std::max(now, busy_until_[from]) + static_cast<double>(bytes) / options_.bandwidth;
    busy_until_[from] = departure;
  }
  const std::vector<int> hops = Hops(from, now);
  auto shared = std::make_shared<const swarm::Message<D>>(message);
  for (RobotId to = 0; to < alive_.size(); ++to) {
    if (to == from || hops[to] < 0) continue;
    if (message.target != swarm::kBroadcast && message.target != to) continue;
    if (options_.loss > 0.0 && rng_.Uniform() < options_.loss) {
      ++count.lost;
      continue;
    }
    ++count.deliveries;
    queue_.Schedule(departure + options_.latency_s * hops[to], [this, to, shared] {
      if (alive_[to]) deliver_(to, *shared);
    });
  }
}

template class SimNetwork<2>;
template class SimNetwork<3>;

}  // namespace bdpgo::sim

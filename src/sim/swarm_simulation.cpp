#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/partition/factor_work.hpp>
#include <bdpgo/sim/swarm_simulation.hpp>
#include <bdpgo/solver/central.hpp>
#include <bdpgo/solver/chordal_initialization.hpp>
#include <bdpgo/solver/summary.hpp>

namespace bdpgo::sim {
namespace {

// The agents' clock: the event queue's simulated time.
class QueueClock final : public Clock {
 public:
  explicit QueueClock(const EventQueue& queue) : queue_(queue) {}
  [[nodiscard]] double Now() const override { return queue_.now(); }

 private:
  const EventQueue& queue_;
};

// Where each robot is over time: at its latest keyframe (its first before it starts), at the
// reference poses (the chordal initialization, close to the optimum: where the robot really was).
template <int D>
class Trajectories {
 public:
  Trajectories(const Scenario<D>& scenario, const std::vector<Pose<D>>& reference) {
    track_.resize(scenario.path_lengths.size());
    for (const KeyframeEvent& event : scenario.stream) {
      const RobotId robot = scenario.graph.vertex(event.vertex).id.robot();
      Vector<3> position = Vector<3>::Zero();
      position.template head<D>() = reference[event.vertex].translation();
      track_[robot].emplace_back(event.time, position);
    }
  }
  [[nodiscard]] Vector<3> At(RobotId robot, double time) const {
    const auto& track = track_[robot];
    if (track.empty()) return Vector<3>::Zero();
    auto it = std::upper_bound(track.begin(), track.end(), time, [](double t, const auto& sample) {
      return t < sample.first;
    });
    return it == track.begin() ? track.front().second : std::prev(it)->second;
  }

 private:
  std::vector<std::vector<std::pair<double, Vector<3>>>> track_;
};

template <int D>
AgentReport ReportAgent(const swarm::Agent<D>& agent, bool alive) {
  AgentReport report;
  report.robot = agent.id();
  report.alive = alive;
  const std::vector<KeyframeId> ids = agent.GraphKeyframes();
  report.keyframes = ids.size();
  std::vector<std::uint64_t> words;
  for (KeyframeId id : ids) words.push_back(id.raw());
  report.keyframes_digest = swarm::Digest(words);
  for (KeyframeId id : ids) words.push_back(*agent.store().PartOf(id));
  report.partition_digest = swarm::Digest(words);
  report.partition = agent.partition_stamp();
  report.statistics = agent.statistics();
  return report;
}

// The heaviest member part's predicted DGS work over the members' mean, in `main`'s graph.
template <int D>
double PredictedWorkBalance(const swarm::Agent<D>& main,
                            const PoseGraph<D>& graph,
                            const std::vector<RobotId>& members) {
  std::vector<partition::PartId> labels;
  labels.reserve(graph.num_vertices());
  for (const Vertex<D>& vertex : graph.vertices()) {
    const RobotId part = *main.store().PartOf(vertex.id);
    const auto it = std::lower_bound(members.begin(), members.end(), part);
    labels.push_back(it != members.end() && *it == part
                         ? static_cast<partition::PartId>(it - members.begin())
                         : partition::kNoPart);
  }
  return partition::HeaviestOverMean(
      partition::PartFactorWork(BuildAdjacency(graph), labels, members.size(), true, D));
}

template <int D>
SubswarmReport ReportSubswarm(const swarm::Agent<D>& main,
                              const std::vector<RobotId>& members,
                              const std::vector<AgentReport>& agents,
                              bool central_reference) {
  SubswarmReport report;
  report.members = members;
  PoseGraph<D> graph = main.Graph();
  report.keyframes = graph.num_vertices();
  report.keyframe_ids = main.GraphKeyframes();
  report.edges = graph.num_edges();
  report.connected = ConnectedComponents(BuildAdjacency(graph)).count <= 1;
  report.members_agree = std::all_of(members.begin(), members.end(), [&](RobotId r) {
    return agents[r].keyframes_digest == agents[members.front()].keyframes_digest &&
           agents[r].partition_digest == agents[members.front()].partition_digest;
  });
  report.predicted_work_balance = PredictedWorkBalance(main, graph, members);
  const std::vector<Pose<D>> estimates = graph.Poses();
  report.final_cost = solver::EvaluateCosts<D>(graph, estimates).chordal;
  if (central_reference && graph.num_edges() > 0) {
    solver::CentralOptions central;
    central.cost = solver::CostType::kChordal;
    const Result<solver::Summary> optimum = solver::SolveCentral(&graph, central);
    if (optimum.ok()) {
      report.optimum_cost = optimum->final.chordal;
      report.relative_gap = report.optimum_cost > 0.0
                                ? (report.final_cost - report.optimum_cost) / report.optimum_cost
                                : 0.0;
    }
  }
  return report;
}

template <int D>
class SwarmRun {
 public:
  SwarmRun(const Scenario<D>& scenario,
           const SimulationOptions& options,
           const std::vector<Pose<D>>& reference)
      : scenario_(scenario),
        options_(options),
        clock_(queue_),
        trajectories_(scenario, reference),
        robots_(scenario.path_lengths.size()),
        network_(
            robots_,
            options.network,
            queue_,
            [this](RobotId r, double t) { return trajectories_.At(r, t); },
            [this](RobotId to, const swarm::Message<D>& m) { agents_[to]->Receive(m); }),
        alive_(robots_, true) {
    for (RobotId r = 0; r < robots_; ++r) {
      swarm::AgentOptions agent = options.agent;
      agent.id = r;
      agent.swarm_size = robots_;
      agents_.push_back(std::make_unique<swarm::Agent<D>>(agent, network_.endpoint(r), clock_));
    }
  }

  Status Run(const std::function<void(double)>& progress) {
    last_keyframe_ = scenario_.stream.empty() ? 0.0 : scenario_.stream.back().time;
    end_ = last_keyframe_ + options_.settle_s + options_.settle_limit_s;
    for (const KeyframeEvent& event : scenario_.stream)
      queue_.Schedule(event.time, [this, &event] { Feed(event); });
    for (RobotId r = 0; r < robots_; ++r) {
      const double offset = options_.tick_s * static_cast<double>(r) / static_cast<double>(robots_);
      queue_.Schedule(offset, [this, r] { Tick(r); });
    }
    for (const RobotFailure& f : options_.failures) {
      queue_.Schedule(f.time_s, [this, f] {
        alive_[f.robot] = false;
        network_.Fail(f.robot);
      });
    }
    for (const LinkCut& cut : options_.cuts) {
      queue_.Schedule(cut.from_s, [this, cut] { network_.Isolate(cut.robot, true); });
      queue_.Schedule(cut.to_s, [this, cut] { network_.Isolate(cut.robot, false); });
    }
    const double settled = last_keyframe_ + options_.settle_s;
    double next_report = 0.0;
    double next_check = settled;
    while (failure_.ok() && queue_.RunNext(end_)) {
      if (progress && queue_.now() >= next_report) {
        progress(std::min(1.0, queue_.now() / settled));
        next_report = queue_.now() + settled / 100.0;
      }
      if (queue_.now() >= next_check) {
        // Once settled, one more second delivers the last results.
        if (Settled()) end_ = std::min(end_, queue_.now() + 1.0);
        next_check = queue_.now() + options_.tick_s;
      }
    }
    end_ = queue_.now();
    return failure_;
  }

  SimulationReport Report() const {
    SimulationReport report;
    report.robots = robots_;
    report.simulated_s = end_;
    for (RobotId r = 0; r < robots_; ++r)
      report.agents.push_back(ReportAgent(*agents_[r], alive_[r]));
    report.total_keyframes = made_;
    report.coverage_min = 1.0;
    for (const AgentReport& a : report.agents) {
      report.dropped_invalid_messages += a.statistics.dropped_invalid;
      report.dpgo_sessions += a.statistics.sessions_started;
      report.repartitions += a.statistics.repartitions;
      if (a.alive && made_ > 0) {
        report.coverage_min = std::min(
            report.coverage_min, static_cast<double>(a.keyframes) / static_cast<double>(made_));
      }
    }
    for (const std::vector<RobotId>& members : network_.Components(end_)) {
      report.subswarms.push_back(ReportSubswarm(
          *agents_[members.front()], members, report.agents, options_.central_reference));
    }
    report.traffic = network_.traffic();
    return report;
  }

 private:
  // Every member of every sub-swarm has completed a session over all its main holds, started
  // after the last keyframe (it may be in the next one already).
  [[nodiscard]] bool Settled() const {
    for (const std::vector<RobotId>& members : network_.Components(queue_.now())) {
      const std::size_t held = agents_[members.front()]->GraphKeyframes().size();
      for (RobotId r : members) {
        const swarm::Agent<D>& agent = *agents_[r];
        if (agent.last_completed_session_start() <= last_keyframe_ ||
            agent.last_completed_session_keyframes() != held)
          return false;
      }
    }
    return true;
  }

  void Feed(const KeyframeEvent& event) {
    const Vertex<D>& vertex = scenario_.graph.vertex(event.vertex);
    if (!alive_[vertex.id.robot()]) return;
    ++made_;
    const Status added = agents_[vertex.id.robot()]->AddLocalKeyframe(
        vertex.id, vertex.pose, EventEdges(scenario_, event));
    if (!added.ok() && failure_.ok()) failure_ = added;
  }

  void Tick(RobotId r) {
    if (!alive_[r]) return;
    agents_[r]->Tick();
    if (queue_.now() + options_.tick_s <= end_)
      queue_.Schedule(queue_.now() + options_.tick_s, [this, r] { Tick(r); });
  }

  const Scenario<D>& scenario_;
  SimulationOptions options_;
  EventQueue queue_;
  QueueClock clock_;
  Trajectories<D> trajectories_;
  std::size_t robots_;
  SimNetwork<D> network_;
  std::vector<std::unique_ptr<swarm::Agent<D>>> agents_;
  std::vector<bool> alive_;
  std::size_t made_ = 0;
  double end_ = 0.0;
  double last_keyframe_ = 0.0;
  Status failure_ = Status::Ok();
};

}  // namespace

Status SimulationOptions::Validate(std::size_t robots) const {
  swarm::AgentOptions probe = agent;
  probe.id = 0;
  probe.swarm_size = robots;
  BDPGO_RETURN_IF_ERROR(probe.Validate());
  BDPGO_RETURN_IF_ERROR(network.Validate());
  if (!(tick_s > 0.0) || !(settle_s >= 0.0)) {
    return Status::InvalidArgument("tick must be > 0 and settle time >= 0");
  }
  for (const RobotFailure& f : failures) {
    if (f.robot >= robots || !(f.time_s >= 0.0)) {
      return Status::InvalidArgument(fmt::format(
          "failure of robot {} at {:g} s: the swarm has robots 0..{} and times are >= 0",
          f.robot,
          f.time_s,
          robots - 1));
    }
  }
  for (const LinkCut& c : cuts) {
    if (c.robot >= robots || !(c.from_s >= 0.0) || !(c.to_s >= c.from_s)) {
      return Status::InvalidArgument(fmt::format(
          "cut of robot {} from {:g} s to {:g} s: the swarm has robots 0..{}, 0 <= from <= to",
          c.robot,
          c.from_s,
          c.to_s,
          robots - 1));
    }
  }
  return Status::Ok();
}

template <int D>
Result<SimulationReport> SimulateSwarm(const Scenario<D>& scenario,
                                       const SimulationOptions& options,
                                       const std::function<void(double)>& progress) {
  const std::size_t robots = scenario.path_lengths.size();
  BDPGO_RETURN_IF_ERROR(options.Validate(robots));
  // Positions matter to the ad hoc network only.
  Result<std::vector<Pose<D>>> reference =
      options.network.mode == NetworkMode::kAdhoc
          ? solver::ChordalInitialization(scenario.graph)
          : Result<std::vector<Pose<D>>>(scenario.graph.Poses());
  if (!reference.ok()) return reference.status();
  const Stopwatch wall;
  SwarmRun<D> run(scenario, options, *reference);
  BDPGO_RETURN_IF_ERROR(run.Run(progress));
  SimulationReport report = run.Report();
  report.method = swarm::ToString(options.agent.method);
  report.solver = swarm::ToString(options.agent.solver);
  report.network = ToString(options.network.mode);
  report.wall_s = wall.ElapsedSeconds();
  return report;
}

template Result<SimulationReport> SimulateSwarm<2>(const Scenario<2>&,
                                                   const SimulationOptions&,
                                                   const std::function<void(double)>&);
template Result<SimulationReport> SimulateSwarm<3>(const Scenario<3>&,
                                                   const SimulationOptions&,
                                                   const std::function<void(double)>&);

template <int D>
std::vector<swarm::EdgeRecord<D>> EventEdges(const Scenario<D>& scenario,
                                             const KeyframeEvent& event) {
  std::vector<swarm::EdgeRecord<D>> edges;
  for (EdgeIndex e : event.edges) {
    const Edge<D>& edge = scenario.graph.edge(e);
    edges.push_back({scenario.graph.vertex(edge.from).id,
                     scenario.graph.vertex(edge.to).id,
                     edge.measurement,
                     edge.information});
  }
  return edges;
}
template std::vector<swarm::EdgeRecord<2>> EventEdges(const Scenario<2>&, const KeyframeEvent&);
template std::vector<swarm::EdgeRecord<3>> EventEdges(const Scenario<3>&, const KeyframeEvent&);

}  // namespace bdpgo::sim

// Helpers of the swarm tests: sessions and agents wired to each other in-process, with every
// message delivered in order and nothing lost unless a test says what to lose, so their runs are
// exact and repeatable.
#pragma once

#include <algorithm>
#include <deque>
#include <functional>
#include <memory>
#include <vector>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/swarm/agent.hpp>
#include <bdpgo/swarm/dpgo_session.hpp>

#include "testing/testing.hpp"

namespace bdpgo::testing {

// The graph of a session over `graph`, each vertex owned as `owner` says.
template <int D>
swarm::SessionGraph<D> SessionOver(const PoseGraph<D>& graph, const std::vector<RobotId>& owner) {
  swarm::SessionGraph<D> session;
  session.graph = graph;
  session.owner = owner;
  return session;
}

// How the robots of RunSession reach each other: each delivery lost with probability `loss`,
// `latency_s` late; the robots tick every `tick_s`.
struct LinkModel {
  double loss = 0.0;
  double latency_s = 0.0;
  double tick_s = 0.01;
};

// Runs one DPGO session on `robots` robots; returns the poses of the whole graph from each
// owner's result.
template <int D>
std::vector<Pose<D>> RunSession(const PoseGraph<D>& graph,
                                const std::vector<RobotId>& owner,
                                std::size_t robots,
                                swarm::SessionSolver solver,
                                const swarm::SessionOptions& options,
                                const LinkModel& link = {}) {
  Rng rng(7);
  struct Mail {
    RobotId sender;
    double at;
    swarm::Payload<D> payload;
  };
  std::deque<Mail> mail;
  double now = 0.0;
  swarm::DpgoStart start;
  start.session = 1;
  start.known.assign(robots, 0);
  for (RobotId r = 0; r < robots; ++r) start.members.push_back(r);
  start.solver = solver;
  std::vector<std::unique_ptr<swarm::DpgoSession<D>>> sessions;
  for (RobotId r = 0; r < robots; ++r) {
    sessions.push_back(ValueOrDie(swarm::DpgoSession<D>::Create(
        start,
        r,
        SessionOver(graph, owner),
        options,
        [&, r](swarm::Payload<D> p) {
          mail.push_back({r, now + link.latency_s, std::move(p)});
        },
        0.0)));
  }
  const auto all_done = [&] {
    for (const auto& s : sessions) {
      if (!s->done()) return false;
    }
    return true;
  };
  constexpr double kStep = 0.001;
  double next_tick = link.tick_s;
  while (!all_done()) {
    while (!mail.empty() && mail.front().at <= now) {
      Mail m = std::move(mail.front());
      mail.pop_front();
      for (RobotId r = 0; r < robots; ++r) {
        if (r == m.sender) continue;
        if (link.loss > 0.0 && rng.Uniform() < link.loss) continue;
        if (const auto* share = std::get_if<swarm::PoseShare<D>>(&m.payload))
          sessions[r]->OnShare(m.sender, *share, now);
        if (const auto* done = std::get_if<swarm::DpgoDone<D>>(&m.payload))
          sessions[r]->OnDone(m.sender, done->declined, now);
      }
    }
    now += kStep;
    if (now >= next_tick) {
      next_tick += link.tick_s;
      for (auto& s : sessions) s->Tick(now);
    }
    if (now > 1e4) ADD_FAILURE() << "the session never ended";
    if (now > 1e4) break;
  }
  std::vector<Pose<D>> poses = graph.Poses();
  for (const auto& s : sessions) {
    const swarm::DpgoDone<D>& result = s->result();
    for (std::size_t k = 0; k < result.keyframes.size(); ++k)
      poses[*graph.FindVertex(result.keyframes[k])] = result.poses[k];
  }
  return poses;
}

}  // namespace bdpgo::testing

namespace bdpgo::testing {

// Agents over an in-process network on a manual clock: every message sent before a step is
// delivered in that step, between robots whose link is up.
template <int D>
class AgentSwarm {
 public:
  AgentSwarm(std::size_t robots, swarm::AgentOptions options)
      : up_(robots, std::vector<bool>(robots, true)), alive_(robots, true) {
    for (RobotId r = 0; r < robots; ++r) {
      options.id = r;
      options.swarm_size = robots;
      transports_.push_back(std::make_unique<Outbox>(&mail_));
      agents_.push_back(std::make_unique<swarm::Agent<D>>(options, *transports_.back(), clock_));
    }
  }

  swarm::Agent<D>& agent(RobotId r) { return *agents_[r]; }
  [[nodiscard]] double now() const { return clock_.Now(); }
  void SetLink(RobotId a, RobotId b, bool up) { up_[a][b] = up_[b][a] = up; }
  // Cuts every link between the two groups, or restores every link.
  void Split(const std::vector<RobotId>& group) {
    for (RobotId a = 0; a < up_.size(); ++a) {
      for (RobotId b = 0; b < up_.size(); ++b) {
        const bool in_a = std::find(group.begin(), group.end(), a) != group.end();
        const bool in_b = std::find(group.begin(), group.end(), b) != group.end();
        up_[a][b] = in_a == in_b;
      }
    }
  }
  void Merge() {
    for (auto& row : up_) row.assign(row.size(), true);
  }
  void Kill(RobotId r) { alive_[r] = false; }
  // Loses every delivery for which `lost(message, to)` holds, until set again (empty: none).
  using LossRule = std::function<bool(const swarm::Message<D>&, RobotId)>;
  void LoseWhere(LossRule lost) { lost_ = std::move(lost); }
  // Hands a message to a robot as if a peer had sent it.
  void Inject(RobotId to, const swarm::Message<D>& message) { agents_[to]->Receive(message); }

  // Advances the clock by `dt`, ticks every live agent and delivers all mail.
  void Step(double dt) {
    clock_.Advance(dt);
    for (RobotId r = 0; r < agents_.size(); ++r) {
      if (alive_[r]) agents_[r]->Tick();
    }
    while (!mail_.empty()) {
      const swarm::Message<D> m = std::move(mail_.front());
      mail_.pop_front();
      if (!alive_[m.sender]) continue;
      for (RobotId to = 0; to < agents_.size(); ++to) {
        if (to == m.sender || !alive_[to] || !up_[m.sender][to]) continue;
        if (m.target != swarm::kBroadcast && m.target != to) continue;
        if (lost_ && lost_(m, to)) continue;
        agents_[to]->Receive(m);
      }
    }
  }
  void Run(double seconds, double dt = 0.05) {
    for (double t = 0.0; t < seconds; t += dt) Step(dt);
  }

 private:
  class Outbox final : public swarm::Transport<D> {
   public:
    explicit Outbox(std::deque<swarm::Message<D>>* mail) : mail_(mail) {}
    void Send(const swarm::Message<D>& message) override { mail_->push_back(message); }

   private:
    std::deque<swarm::Message<D>>* mail_;
  };

  ManualClock clock_;
  std::deque<swarm::Message<D>> mail_;
  std::vector<std::unique_ptr<Outbox>> transports_;
  std::vector<std::unique_ptr<swarm::Agent<D>>> agents_;
  std::vector<std::vector<bool>> up_;
  std::vector<bool> alive_;
  LossRule lost_;
};

// Robot r's s-th keyframe is at (s, r) looking along x; its edges are odometry from (r, s − 1)
// and a loop closure from robot r − 1's s-th keyframe, which is made just before it.
inline swarm::KeyframeRecord<2> LadderKeyframe(RobotId r, SequenceId s) {
  const auto truth = [](RobotId robot, SequenceId seq) {
    return Pose<2>(RotationMatrix<2>::Identity(),
                   Vector<2>(static_cast<double>(seq), static_cast<double>(robot)));
  };
  swarm::KeyframeRecord<2> record;
  record.id = KeyframeId(r, s);
  // A deterministic error in the front end's estimate.
  const double angle = 0.02 * static_cast<double>((s * 7 + r * 3) % 5);
  record.pose = Pose<2>(Eigen::Rotation2Dd(angle).toRotationMatrix(), truth(r, s).translation());
  if (s > 0) {
    record.edges.push_back({KeyframeId(r, s - 1),
                            record.id,
                            truth(r, s - 1).Between(truth(r, s)),
                            Information<2>::Identity()});
  }
  if (r > 0) {
    record.edges.push_back({KeyframeId(r - 1, s),
                            record.id,
                            truth(r - 1, s).Between(truth(r, s)),
                            Information<2>::Identity()});
  }
  return record;
}

// Every live robot adds its next ladder keyframe; one round per call.
template <int D>
void AddLadderRound(AgentSwarm<D>* swarm,
                    std::size_t robots,
                    SequenceId s,
                    const std::vector<bool>& alive) {
  for (RobotId r = 0; r < robots; ++r) {
    if (!alive[r]) continue;
    swarm::KeyframeRecord<2> k = LadderKeyframe(r, s);
    const Status added = swarm->agent(r).AddLocalKeyframe(k.id, k.pose, k.edges);
    EXPECT_TRUE(added.ok()) << added.ToString();
  }
}

}  // namespace bdpgo::testing

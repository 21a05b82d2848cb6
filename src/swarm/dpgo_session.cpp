#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include <fmt/format.h>

#include <bdpgo/solver/asapp_local.hpp>
#include <bdpgo/solver/chordal_initialization.hpp>
#include <bdpgo/solver/dgs_local.hpp>
#include <bdpgo/swarm/dpgo_session.hpp>

namespace bdpgo::swarm {
namespace {

// Progress of a robot through a session: (stage, sweep), compared in that order.
struct Progress {
  int stage = -1;
  int iteration = -1;
  auto operator<=>(const Progress&) const = default;
};

Progress At(SessionStage stage, int iteration) { return {static_cast<int>(stage), iteration}; }

// The change a robot reports while some of its blocks still wait for fresh neighbours.
constexpr double kWaiting = -1.0;

// The order in which the robots take their turns in a sweep (as in-process DGS orders its
// blocks): from the robot holding the gauge anchor, repeatedly the robot with the most edges to
// those already ordered (ties: lower id); robots nothing reaches follow by id. `links[a][b]`
// counts the edges between robots a and b.
std::vector<int> TurnRanks(const std::vector<std::vector<std::size_t>>& links,
                           const std::vector<RobotId>& participants,
                           RobotId first) {
  std::vector<int> rank(links.size(), -1);
  std::vector<std::size_t> bordering(links.size(), 0);
  int next = 0;
  RobotId current = first;
  while (true) {
    rank[current] = next++;
    for (RobotId r : participants) bordering[r] += links[current][r];
    std::optional<RobotId> best;
    for (RobotId r : participants) {
      if (rank[r] >= 0) continue;
      if (!best || bordering[r] > bordering[*best]) best = r;
    }
    if (!best) return rank;
    current = *best;
  }
}

template <int D>
void AppendMatrix(const Eigen::Matrix<double, D, D>& m, std::vector<double>* out) {
  for (int i = 0; i < D; ++i) {
    for (int j = 0; j < D; ++j) out->push_back(m(i, j));
  }
}

template <int D>
Eigen::Matrix<double, D, D> ReadMatrix(const double* in) {
  Eigen::Matrix<double, D, D> m;
  for (int i = 0; i < D; ++i) {
    for (int j = 0; j < D; ++j) m(i, j) = in[i * D + j];
  }
  return m;
}

}  // namespace

Status SessionOptions::Validate() const {
  if (max_iterations < 1) return Status::InvalidArgument("session max_iterations must be >= 1");
  if (!(rotation_threshold >= 0.0) || !(pose_threshold >= 0.0))
    return Status::InvalidArgument("session change thresholds must be >= 0");
  if (!(relaxation > 0.0 && relaxation < 2.0))
    return Status::InvalidArgument("session relaxation must be in (0, 2)");
  if (!(round_timeout_s > 0.0) || absent_after < 1 || !(resend_s > 0.0))
    return Status::InvalidArgument(
        "session round timeout and resend period must be > 0, absent_after >= 1");
  if (!(asapp_duration_s >= 0.0) || asapp_steps_per_tick < 1 ||
      !(asapp_step_scale > 0.0 && asapp_step_scale < 2.0))
    return Status::InvalidArgument(
        "asapp duration must be >= 0, steps per tick >= 1, step scale in (0, 2)");
  return Status::Ok();
}

template <int D>
struct DpgoSession<D>::State {
  DpgoStart start;
  RobotId self = 0;
  SessionGraph<D> session;
  SessionOptions options;
  Broadcast broadcast;
  std::optional<solver::DgsLocal<D>> dgs;
  std::optional<solver::AsappLocal<D>> asapp;
  double asapp_step = 0.0;
  double asapp_end = 0.0;
  bool asapp_ready = false;
  std::unordered_map<VertexIndex, solver::AsappVariable<D>> early_asapp;  // before ours began

  std::vector<RobotId> participants;  // members owning poses, ascending
  std::vector<bool> participating;    // by robot id
  std::vector<int> rank;              // by robot id: the place in the turn order
  std::vector<RobotId> earlier_neighbours;
  std::vector<Progress> progress;               // by robot id
  std::vector<std::vector<double>> changes[2];  // [rotation|pose][robot][sweep], NaN: unknown
  std::vector<bool> absent;
  std::vector<bool> got_exchange;  // by robot: its linearization point arrived
  struct Resolved {
    std::vector<KeyframeId> keyframes;
    std::vector<VertexIndex> vertices;
  };
  std::vector<Resolved> resolved;  // by robot
  std::vector<int> misses;

  std::optional<PoseShare<D>> last_share;
  std::optional<PoseShare<D>> exchange_share;
  double last_sent = 0.0;
  double now_hint = 0.0;  // the time of the call being handled

  SessionStage stage = SessionStage::kRotation;
  int iteration = 0;  // sweeps done in this stage
  double wait_since = 0.0;
  DpgoDone<D> result;
  std::optional<std::string> failure;
  SessionStatistics statistics;

  [[nodiscard]] bool Reached(RobotId r, SessionStage s, int t) const {
    return progress[r] >= At(s, t);
  }

  // Whether every robot of `robots` (absent ones aside) has reached (s, t); after a timeout,
  // counts the missing ones and goes on.
  bool WaitFor(const std::vector<RobotId>& robots, SessionStage s, int t, double now) {
    return WaitUntil(
        robots, [&](RobotId r) { return Reached(r, s, t); }, now);
  }

  template <typename Ready>
  bool WaitUntil(const std::vector<RobotId>& robots, Ready ready, double now) {
    std::vector<RobotId> missing;
    for (RobotId r : robots) {
      if (r != self && !absent[r] && !ready(r)) missing.push_back(r);
    }
    if (missing.empty()) return true;
    if (now - wait_since < options.round_timeout_s) return false;
    ++statistics.timeouts;
    for (RobotId r : missing) {
      if (++misses[r] >= options.absent_after && !absent[r]) {
        absent[r] = true;
        ++statistics.absent_robots;
      }
    }
    wait_since = now;
    return true;
  }

  [[nodiscard]] std::vector<double>& ChangesOf(SessionStage s, RobotId r) {
    return changes[s == SessionStage::kRotation ? 0 : 1][r];
  }

  void RecordChange(SessionStage s, RobotId r, int t, double change) {
    std::vector<double>& list = ChangesOf(s, r);
    if (list.size() <= static_cast<std::size_t>(t))
      list.resize(static_cast<std::size_t>(t) + 1, std::numeric_limits<double>::quiet_NaN());
    list[static_cast<std::size_t>(t)] = change;
  }

  // After `iteration` sweeps of a DGS stage: whether it ends here for everyone.
  bool StageEnds() {
    if (iteration >= options.max_iterations) return true;
    for (RobotId r : participants) {
      if (r != self && !absent[r] && progress[r].stage > static_cast<int>(stage)) return true;
    }
    if (iteration < 2) return false;
    const double threshold =
        stage == SessionStage::kRotation ? options.rotation_threshold : options.pose_threshold;
    for (RobotId r : participants) {
      if (absent[r]) continue;
      const std::vector<double>& list = ChangesOf(stage, r);
      const auto t = static_cast<std::size_t>(iteration - 1);
      if (t >= list.size() || !(list[t] >= 0.0 && list[t] <= threshold)) return false;
    }
    return true;
  }

  void Share(SessionStage s, int t, double change) {
    PoseShare<D> share;
    share.session = start.session;
    share.stage = s;
    share.iteration = static_cast<std::uint32_t>(t);
    share.change = change;
    const auto add = [&](VertexIndex v) { share.keyframes.push_back(session.graph.vertex(v).id); };
    if (s == SessionStage::kAsapp) {
      for (const auto& [v, value] : asapp->BoundaryValues()) {
        add(v);
        AppendMatrix<D>(value.y, &share.values);
        share.values.insert(share.values.end(), value.p.data(), value.p.data() + D);
      }
    } else {
      // In the DGS stages only the values of blocks that have stepped: they are what marks a
      // block as updated at the receiver (flagged initialization).
      const std::vector<VertexIndex> values =
          s == SessionStage::kExchange ? dgs->boundary() : dgs->FreshBoundary();
      for (VertexIndex v : values) {
        add(v);
        if (s == SessionStage::kRotation) {
          AppendMatrix<D>(dgs->rotation(v), &share.values);
        } else if (s == SessionStage::kExchange) {
          AppendMatrix<D>(dgs->pose(v).rotation(), &share.values);
          const Vector<D>& t_v = dgs->pose(v).translation();
          share.values.insert(share.values.end(), t_v.data(), t_v.data() + D);
        } else {
          const Tangent<D>& inc = dgs->increment(v);
          share.values.insert(share.values.end(), inc.data(), inc.data() + inc.size());
        }
      }
    }
    last_share = share;
    last_sent = now_hint;
    if (s == SessionStage::kExchange) exchange_share = share;
    broadcast(std::move(share));
  }

  // Sends the last values again if this robot has been kept waiting (they may have been lost),
  // and its linearization point while a robot has not begun the pose stage.
  void ResendIfWaiting(double now) {
    if (!last_share || stage == SessionStage::kDone || now - last_sent < options.resend_s) return;
    const PoseShare<D> last = *last_share;
    if (exchange_share && stage != SessionStage::kExchange) {
      const bool someone_behind =
          std::any_of(participants.begin(), participants.end(), [&](RobotId r) {
            return r != self && !absent[r] && progress[r] < At(SessionStage::kPose, 0);
          });
      if (someone_behind) broadcast(*exchange_share);
    }
    broadcast(last);
    last_share = last;
    last_sent = now;
  }

  void Fail(const Status& status) {
    failure = status.message();
    Finish();
  }

  // One DGS sweep of this robot.
  void Act(double now) {
    const bool flagged = options.flagged_initialization;
    Result<solver::DgsStep> step = stage == SessionStage::kRotation
                                       ? dgs->RotationStep(flagged, options.relaxation)
                                       : dgs->PoseStep(flagged, options.relaxation);
    if (!step.ok()) return Fail(step.status());
    if (!std::isfinite(step->change)) {
      return Fail(Status::FailedPrecondition(fmt::format(
          "robot {}: DGS diverged in sweep {} of session {}", self, iteration, start.session)));
    }
    // A robot with blocks still waiting has not converged, whatever the others did.
    const double change = step->waiting > 0 ? kWaiting : step->change;
    RecordChange(stage, self, iteration, change);
    Share(stage, iteration, change);
    ++iteration;
    (stage == SessionStage::kRotation ? statistics.rotation_iterations
                                      : statistics.pose_iterations) = iteration;
    wait_since = now;
  }

  void EndStage(double now) {
    wait_since = now;
    if (stage == SessionStage::kRotation) {
      dgs->ProjectRotations();
      stage = SessionStage::kExchange;
      Share(stage, 0, 0.0);
      return;
    }
    dgs->Retract();
    if (start.solver == SessionSolver::kAsapp) return StartAsapp(now);
    Finish();
  }

  void StartAsapp(double now) {
    std::vector<Pose<D>> initial;
    initial.reserve(session.graph.num_vertices());
    for (VertexIndex v = 0; v < session.graph.num_vertices(); ++v) initial.push_back(dgs->pose(v));
    Result<solver::AsappLocal<D>> local = solver::AsappLocal<D>::Create(session.graph,
                                                                        session.owner,
                                                                        participating.size(),
                                                                        self,
                                                                        ChordalWeighting::kSeSync,
                                                                        initial);
    if (!local.ok()) return Fail(local.status());
    asapp.emplace(std::move(*local));
    for (const auto& [v, value] : early_asapp) asapp->Receive(v, value);
    early_asapp.clear();
    asapp_step =
        solver::AsappStepSize(session.graph, ChordalWeighting::kSeSync, options.asapp_step_scale);
    asapp_end = now + options.asapp_duration_s;
    wait_since = now;
    stage = SessionStage::kAsapp;
    Share(stage, 0, 0.0);
  }

  void AsappTick(double now) {
    if (now >= asapp_end) return Finish();
    // Every robot first sends its DGS result, so the first steps read consistent copies.
    if (!asapp_ready) {
      if (!WaitFor(participants, SessionStage::kAsapp, 0, now)) return;
      asapp_ready = true;
    }
    for (int k = 0; k < options.asapp_steps_per_tick; ++k) asapp->Step(asapp_step);
    statistics.asapp_iterations += options.asapp_steps_per_tick;
    Share(stage, statistics.asapp_iterations, 0.0);
  }

  void Finish() {
    stage = SessionStage::kDone;
    result.session = start.session;
    result.declined = failure.has_value();
    for (VertexIndex v = 0; v < session.graph.num_vertices(); ++v) {
      if (session.owner[v] != self) continue;
      result.keyframes.push_back(session.graph.vertex(v).id);
    }
    if (asapp && !failure) {
      for (const auto& [v, pose] : asapp->OwnPoses()) result.poses.push_back(pose);
    } else {
      for (VertexIndex v = 0; v < session.graph.num_vertices(); ++v) {
        if (session.owner[v] != self) continue;
        result.poses.push_back(dgs && !failure ? dgs->pose(v) : session.graph.vertex(v).pose);
      }
    }
    broadcast(result);
  }

  void Advance(double now) {
    while (true) {
      switch (stage) {
        case SessionStage::kRotation:
        case SessionStage::kPose:
          if (iteration >= 1) {
            if (!WaitFor(participants, stage, iteration - 1, now)) return;
            if (StageEnds()) {
              EndStage(now);
              continue;
            }
          }
          if (!WaitFor(earlier_neighbours, stage, iteration, now)) return;
          Act(now);
          continue;
        case SessionStage::kExchange:
          // The linearization point itself, not just progress past it: a robot that lost
          // a neighbour's exchange would linearize its separators elsewhere.
          if (!WaitUntil(
                  participants, [&](RobotId r) { return got_exchange[r]; }, now))
            return;
          dgs->BeginPoseStage();
          stage = SessionStage::kPose;
          iteration = 0;
          wait_since = now;
          continue;
        case SessionStage::kAsapp:
        case SessionStage::kDone:
          return;
      }
    }
  }

  // The vertices of a share's keyframes (kInvalidVertex where the sender does not own one). A
  // robot sends the same keyframes sweep after sweep, so the last answer per sender is kept.
  // The robots owning poses of the session's graph, in a swarm as large as the start names or
  // its highest owner needs.
  void FindParticipants() {
    std::size_t swarm_size = start.known.size();
    for (RobotId r : session.owner) swarm_size = std::max<std::size_t>(swarm_size, r + 1);
    participating.assign(swarm_size, false);
    for (RobotId r : session.owner) participating[r] = true;
    for (RobotId r = 0; r < swarm_size; ++r) {
      if (participating[r]) participants.push_back(r);
    }
  }

  // Each participant's place in the turns (TurnRanks), from the robot of the gauge anchor.
  void RankTurns() {
    if (participants.empty()) return;
    const std::size_t swarm_size = participating.size();
    std::vector<std::vector<std::size_t>> links(swarm_size,
                                                std::vector<std::size_t>(swarm_size, 0));
    for (const Edge<D>& e : session.graph.edges()) {
      const RobotId a = session.owner[e.from];
      const RobotId b = session.owner[e.to];
      if (a != b) {
        ++links[a][b];
        ++links[b][a];
      }
    }
    rank = TurnRanks(links, participants, session.owner[solver::FirstGaugeAnchor(session.graph)]);
  }

  // What the session records per robot, empty, and its clock at `now`.
  void ResetRobotRecords(double now) {
    const std::size_t swarm_size = participating.size();
    progress.assign(swarm_size, Progress{});
    changes[0].resize(swarm_size);
    changes[1].resize(swarm_size);
    absent.assign(swarm_size, false);
    got_exchange.assign(swarm_size, false);
    resolved.resize(swarm_size);
    misses.assign(swarm_size, 0);
    wait_since = now;
    now_hint = now;
  }

  // Builds this robot's DGS sub-problem and begins the rotation stage.
  Status StartLocalSolve(double now) {
    Result<solver::DgsLocal<D>> local = solver::DgsLocal<D>::Create(
        session.graph, session.owner, participating.size(), self, options.weighting);
    if (!local.ok()) return local.status();
    dgs.emplace(std::move(*local));
    for (RobotId r : dgs->neighbours()) {
      if (rank[r] < rank[self]) earlier_neighbours.push_back(r);
    }
    dgs->BeginRotationStage();
    Advance(now);
    return Status::Ok();
  }

  const std::vector<VertexIndex>& Resolve(RobotId sender, const std::vector<KeyframeId>& ids) {
    Resolved& cached = resolved[sender];
    if (cached.keyframes == ids) return cached.vertices;
    cached.keyframes = ids;
    cached.vertices.clear();
    for (KeyframeId id : ids) {
      const std::optional<VertexIndex> v = session.graph.FindVertex(id);
      cached.vertices.push_back(v && session.owner[*v] == sender ? *v : kInvalidVertex);
    }
    return cached.vertices;
  }

  void Apply(RobotId share_sender, const PoseShare<D>& share, std::size_t k, VertexIndex v) {
    const double* values = share.values.data() + k * ValuesPerPose<D>(share.stage);
    switch (share.stage) {
      case SessionStage::kRotation:
        dgs->SetBorrowedRotation(v, ReadMatrix<D>(values));
        break;
      case SessionStage::kExchange:
        dgs->SetBorrowedPose(v,
                             Pose<D>(ProjectToRotation<D>(ReadMatrix<D>(values)),
                                     Eigen::Map<const Vector<D>>(values + D * D)));
        break;
      case SessionStage::kPose:
        // Increments mean nothing without the point they are taken at: separators to a robot
        // whose linearization never arrived stay out of this stage.
        if (got_exchange[share_sender]) {
          dgs->SetBorrowedIncrement(v, Eigen::Map<const Tangent<D>>(values));
        }
        break;
      case SessionStage::kAsapp: {
        const solver::AsappVariable<D> value{ReadMatrix<D>(values),
                                             Eigen::Map<const Vector<D>>(values + D * D)};
        if (asapp) {
          asapp->Receive(v, value);
        } else {
          early_asapp[v] = value;
        }
        break;
      }
      case SessionStage::kDone:
        break;
    }
  }
};

template <int D>
Result<std::unique_ptr<DpgoSession<D>>> DpgoSession<D>::Create(const DpgoStart& start,
                                                               RobotId self,
                                                               SessionGraph<D> graph,
                                                               const SessionOptions& options,
                                                               Broadcast broadcast,
                                                               double now) {
  BDPGO_RETURN_IF_ERROR(options.Validate());
  auto s = std::make_unique<State>();
  s->start = start;
  s->self = self;
  s->session = std::move(graph);
  s->options = options;
  s->broadcast = std::move(broadcast);
  s->FindParticipants();
  s->RankTurns();
  s->ResetRobotRecords(now);
  auto session = std::unique_ptr<DpgoSession>(new DpgoSession(std::move(s)));
  State& st = *session->state_;
  if (self >= st.participating.size() || !st.participating[self]) {
    st.Finish();  // nothing of ours to optimize
    return session;
  }
  BDPGO_RETURN_IF_ERROR(st.StartLocalSolve(now));
  return session;
}

template <int D>
DpgoSession<D>::DpgoSession(std::unique_ptr<State> state) : state_(std::move(state)) {}
template <int D>
DpgoSession<D>::~DpgoSession() = default;

template <int D>
std::uint64_t DpgoSession<D>::id() const {
  return state_->start.session;
}

template <int D>
std::size_t DpgoSession<D>::keyframes() const {
  return state_->session.graph.num_vertices();
}

template <int D>
void DpgoSession<D>::OnShare(RobotId sender, const PoseShare<D>& share, double now) {
  State& s = *state_;
  if (s.stage == SessionStage::kDone || sender >= s.participating.size() ||
      !s.participating[sender] || sender == s.self) {
    return;
  }
  // A robot given up on that speaks again is back: its values count and it is waited for.
  s.absent[sender] = false;
  s.now_hint = now;
  const Progress at{static_cast<int>(share.stage), static_cast<int>(share.iteration)};
  const bool missed_exchange = share.stage == SessionStage::kExchange && !s.got_exchange[sender];
  if (at <= s.progress[sender] && !missed_exchange) return;  // late or repeated
  s.progress[sender] = std::max(s.progress[sender], at);
  s.misses[sender] = 0;
  if (share.stage == SessionStage::kExchange) {
    s.got_exchange[sender] = true;
    // The sender still waits at the exchange, perhaps for ours, which it may have lost.
    if (s.exchange_share && s.stage != SessionStage::kExchange) s.broadcast(*s.exchange_share);
  }
  if (share.stage == SessionStage::kRotation || share.stage == SessionStage::kPose)
    s.RecordChange(share.stage, sender, static_cast<int>(share.iteration), share.change);
  const std::vector<VertexIndex>& vertices = s.Resolve(sender, share.keyframes);
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    if (vertices[k] == kInvalidVertex) {
      ++s.statistics.ignored_values;
      continue;
    }
    if (s.dgs) s.Apply(sender, share, k, vertices[k]);
  }
  s.Advance(now);
}

template <int D>
void DpgoSession<D>::OnDone(RobotId sender, bool declined, double now) {
  State& s = *state_;
  s.now_hint = now;
  if (sender >= s.progress.size() || sender == s.self) return;
  if (declined) {
    if (!s.absent[sender]) ++s.statistics.absent_robots;
    s.absent[sender] = true;
  } else {
    s.progress[sender] = At(SessionStage::kDone, 0);
  }
  s.Advance(now);
}

template <int D>
void DpgoSession<D>::Tick(double now) {
  State& s = *state_;
  s.now_hint = now;
  if (s.stage == SessionStage::kAsapp) return s.AsappTick(now);
  s.Advance(now);
  s.ResendIfWaiting(now);
}

template <int D>
bool DpgoSession<D>::done() const {
  return state_->stage == SessionStage::kDone;
}
template <int D>
bool DpgoSession<D>::HeardFromEveryone() const {
  const State& s = *state_;
  return std::all_of(s.participants.begin(), s.participants.end(), [&](RobotId r) {
    return r == s.self || s.absent[r] || s.progress[r] >= At(SessionStage::kRotation, 0);
  });
}

template <int D>
const std::optional<std::string>& DpgoSession<D>::failure() const {
  return state_->failure;
}
template <int D>
const DpgoDone<D>& DpgoSession<D>::result() const {
  return state_->result;
}
template <int D>
const SessionStatistics& DpgoSession<D>::statistics() const {
  return state_->statistics;
}

template class DpgoSession<2>;
template class DpgoSession<3>;

}  // namespace bdpgo::swarm

#include <algorithm>
#include <limits>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <bdpgo/core/enum_names.hpp>
#include <bdpgo/swarm/agent.hpp>

namespace bdpgo::swarm {
namespace {

constexpr EnumNames<AgentMethod, 2> kMethodNames = {{
    {AgentMethod::kBaseline, "baseline"},
    {AgentMethod::kProposed, "proposed"},
}};

// Invalid messages are logged in full this many times per agent, then only counted.
constexpr std::size_t kLoggedInvalid = 5;
// A session id is (main robot << kSessionMainShift) | the main's session count.
constexpr int kSessionMainShift = 48;
// A robot's result goes out this many more times, this far apart.
constexpr int kResultRepeats = 4;
constexpr double kResultRepeatPeriod = 0.3;

std::size_t IndexOf(const std::vector<RobotId>& sorted, RobotId r) {
  auto it = std::lower_bound(sorted.begin(), sorted.end(), r);
  return it != sorted.end() && *it == r ? static_cast<std::size_t>(it - sorted.begin())
                                        : sorted.size();
}

// The repartitions' options at dimension D, which sets a pose's work (partition/work.hpp).
template <int D>
partition::RepartitionOptions AtDimension(partition::RepartitionOptions options) {
  options.dimension = D;
  return options;
}

}  // namespace

const char* ToString(AgentMethod method) { return NameOf(kMethodNames, method); }
bool FromString(std::string_view name, AgentMethod* method) {
  return ValueOf(kMethodNames, name, method);
}

Status AgentOptions::Validate() const {
  if (swarm_size < 1 || swarm_size > KeyframeId::kMaxRobot + 1) {
    return Status::InvalidArgument(
        fmt::format("swarm size {} must be in [1, {}]", swarm_size, KeyframeId::kMaxRobot + 1));
  }
  if (id >= swarm_size) {
    return Status::InvalidArgument(
        fmt::format("robot id {} is not one of the swarm's {} robots", id, swarm_size));
  }
  if (!(heartbeat_period_s > 0.0) || !(membership.peer_timeout_s > heartbeat_period_s) ||
      !(membership.stable_s >= 0.0)) {
    return Status::InvalidArgument(
        "heartbeat period must be > 0 and below the peer timeout; stable time >= 0");
  }
  if (!(pull_period_s > 0.0) || pull_batch < 1 || repartition_interval < 1 ||
      !(growth_trigger >= 0.0) || !(solve_period_s > 0.0) || !(session_timeout_s > 0.0)) {
    return Status::InvalidArgument(
        "pull period, pull batch, dn, solve period and session timeout must be positive");
  }
  BDPGO_RETURN_IF_ERROR(fennel.Validate());
  if (fennel.max_work_imbalance != 0.0) {
    // The agent's placement sees part sizes, not the degrees behind their work.
    return Status::InvalidArgument(
        "fennel max_work_imbalance: an agent's FENNEL balances pose counts only; balance the "
        "work with repartition.work_tolerance");
  }
  BDPGO_RETURN_IF_ERROR(repartition.Validate());
  BDPGO_RETURN_IF_ERROR(factor_balance.Validate());
  if (repartition.part_size == partition::PartSize::kWork) {
    // Its repartitions would size the parts by work and its placement by count, against each
    // other.
    return Status::InvalidArgument(
        "repartition part_size work: an agent's FENNEL sizes parts by their poses; balance the "
        "work with repartition.work_tolerance");
  }
  return session.Validate();
}

template <int D>
Agent<D>::Agent(const AgentOptions& options, Transport<D>& transport, const Clock& clock)
    : options_(options),
      transport_(transport),
      clock_(clock),
      store_(options.swarm_size),
      membership_(options.id, options.swarm_size, options.membership),
      repartitioner_(partition::CreateRepartitioner(AtDimension<D>(options.repartition))),
      stamp_{0, options.id},
      partition_members_{options.id},
      peer_known_(options.swarm_size, std::vector<std::uint64_t>(options.swarm_size, 0)),
      peer_stamp_(options.swarm_size),
      peer_result_session_(options.swarm_size, 0),
      peer_front_end_done_(options.swarm_size, false),
      adopted_session_(options.swarm_size, 0),
      next_result_pull_(options.swarm_size, 0.0) {
  BDPGO_ASSERT(options.Validate().ok(), "agent options are validated by the caller");
  next_heartbeat_ = clock.Now();
  next_solve_ = clock.Now() + options.solve_period_s;
}

template <int D>
Agent<D>::~Agent() = default;

template <int D>
bool Agent<D>::in_session() const {
  return session_ != nullptr && !session_->done();
}

template <int D>
bool Agent<D>::InGraph(KeyframeId id) const {
  if (options_.method == AgentMethod::kProposed) return true;
  const std::vector<RobotId>& members = membership_.members();
  return std::binary_search(members.begin(), members.end(), id.robot());
}

template <int D>
std::vector<KeyframeId> Agent<D>::GraphKeyframes() const {
  std::vector<KeyframeId> ids = store_.Keyframes();
  std::erase_if(ids, [&](KeyframeId id) { return !InGraph(id); });
  return ids;
}

template <int D>
PoseGraph<D> Agent<D>::Graph() const {
  return store_.GraphOf([&](KeyframeId id) { return InGraph(id); });
}

template <int D>
void Agent<D>::Send(RobotId target, Payload<D> payload) {
  transport_.Send(Message<D>{options_.id, target, std::move(payload)});
}

// --- HandleNewKeyframe ---

template <int D>
RobotId Agent<D>::PlaceNewKeyframe(const std::vector<EdgeRecord<D>>& edges, KeyframeId id) const {
  if (options_.method == AgentMethod::kBaseline) return options_.id;
  const std::vector<RobotId>& members = membership_.members();
  partition::Fennel fennel(members.size(), options_.fennel);
  fennel.SetExpectedSize(
      std::max(expected_vertices_, static_cast<double>(store_.size() + 1)),
      std::max(expected_edges_, static_cast<double>(store_.num_edges() + edges.size())));
  std::vector<partition::PartId> neighbour_parts;
  for (const EdgeRecord<D>& e : edges) {
    const std::optional<RobotId> part = store_.PartOf(e.from == id ? e.to : e.from);
    if (!part) continue;
    const std::size_t k = IndexOf(members, *part);
    neighbour_parts.push_back(k < members.size() ? static_cast<partition::PartId>(k)
                                                 : partition::kNoPart);
  }
  std::sort(neighbour_parts.begin(), neighbour_parts.end());
  neighbour_parts.erase(std::unique(neighbour_parts.begin(), neighbour_parts.end()),
                        neighbour_parts.end());
  std::vector<std::size_t> sizes;
  sizes.reserve(members.size());
  for (RobotId r : members) sizes.push_back(store_.part_sizes()[r]);
  return members[fennel.Choose(neighbour_parts, sizes)];
}

template <int D>
Status Agent<D>::AddLocalKeyframe(KeyframeId id,
                                  const Pose<D>& pose,
                                  std::vector<EdgeRecord<D>> edges) {
  if (id.robot() != options_.id || id.sequence() != store_.known()[options_.id]) {
    return Status::InvalidArgument(
        fmt::format("robot {}: new keyframe {} is not the next of this robot (r{}:{})",
                    options_.id,
                    id.ToString(),
                    options_.id,
                    store_.known()[options_.id]));
  }
  KeyframeRecord<D> record{id, pose, std::move(edges), options_.id, stamp_};
  KeyframeBatch<D> batch{{record}};
  const Message<D> check{options_.id, kBroadcast, batch};
  BDPGO_RETURN_IF_ERROR(ValidateMessage(check, options_.swarm_size));
  membership_.Update(clock_.Now());
  batch.keyframes[0].part = PlaceNewKeyframe(batch.keyframes[0].edges, id);
  store_.Add(batch.keyframes[0]);
  Send(kBroadcast, std::move(batch));
  return Status::Ok();
}

// --- Receiving ---

template <int D>
void Agent<D>::Receive(const Message<D>& message) {
  if (message.sender == options_.id) return;  // our own, looped back
  ++statistics_.received;
  const Status valid = ValidateMessage(message, options_.swarm_size);
  if (!valid.ok()) {
    ++statistics_.dropped_invalid;
    statistics_.last_invalid =
        fmt::format("{} from robot {}: {}", TypeName(message), message.sender, valid.message());
    if (statistics_.dropped_invalid <= kLoggedInvalid) {
      spdlog::warn("robot {}: dropped a {}", options_.id, statistics_.last_invalid);
    }
    return;
  }
  if (message.target != kBroadcast && message.target != options_.id) return;
  const double now = clock_.Now();
  std::visit([&](const auto& payload) { Handle(message.sender, payload, now); }, message.payload);
}

template <int D>
void Agent<D>::Handle(RobotId sender, const Heartbeat& m, double now) {
  membership_.OnHeartbeat(sender, m.incarnation, m.neighbours, now);
  peer_known_[sender] = m.known;
  peer_stamp_[sender] = m.partition;
  peer_result_session_[sender] = m.result_session;
  peer_front_end_done_[sender] = m.front_end_done;
  // Anti-entropy of results: a lost result would leave stale poses to start the next session
  // from, which DGS's change thresholds do not forgive.
  if (m.result_session != 0 && IsNewerResult(sender, m.result_session) &&
      now >= next_result_pull_[sender]) {
    next_result_pull_[sender] = now + options_.pull_period_s;
    Send(sender, PullRequest{PullVector(), false, true});
    ++statistics_.pulls_sent;
  }
  newest_epoch_seen_ = std::max(newest_epoch_seen_, m.partition.epoch);
}

template <int D>
void Agent<D>::Handle(RobotId /*sender*/, const KeyframeBatch<D>& m, double /*now*/) {
  for (const KeyframeRecord<D>& record : m.keyframes) {
    if (!store_.Add(record)) ++statistics_.duplicate_keyframes;
  }
}

template <int D>
void Agent<D>::Handle(RobotId sender, const PullRequest& m, double /*now*/) {
  const MissingKeyframes missing = Diff(m.known, store_.known());
  KeyframeBatch<D> batch;
  for (KeyframeId id : store_.Select(missing, options_.pull_batch))
    batch.keyframes.push_back(store_.Record(id));
  if (!batch.keyframes.empty()) Send(sender, std::move(batch));
  if (m.partition && options_.method == AgentMethod::kProposed) Send(sender, CurrentPartition());
  if (m.result && last_result_) Send(sender, *last_result_);
}

template <int D>
void Agent<D>::Handle(RobotId /*sender*/, const PartitionUpdate& m, double /*now*/) {
  if (options_.method == AgentMethod::kBaseline) return;
  newest_epoch_seen_ = std::max(newest_epoch_seen_, m.stamp.epoch);
  if (IsNewer(m.stamp, stamp_) || m.stamp == stamp_) Adopt(m);
}

template <int D>
void Agent<D>::Decline(std::uint64_t session) {
  ++statistics_.sessions_declined;
  DpgoDone<D> done;
  done.session = session;
  done.declined = true;
  Send(kBroadcast, std::move(done));
}

template <int D>
void Agent<D>::Handle(RobotId sender, const DpgoStart& m, double now) {
  if (!std::binary_search(m.members.begin(), m.members.end(), options_.id)) return;
  if (session_ && session_->id() == m.session) return;  // a repeat: we are in it already
  const bool same_partition = options_.method == AgentMethod::kBaseline || m.stamp == stamp_;
  std::optional<SessionGraph<D>> graph;
  if (same_partition) graph = store_.BuildSession(m.known, m.members);
  if (!graph || graph->ownership_digest != m.ownership_digest) {
    // Not the keyframes or the parts the main has: catch up, and join the next session.
    Send(sender, PullRequest{PullVector(), options_.method == AgentMethod::kProposed});
    ++statistics_.pulls_sent;
    return Decline(m.session);
  }
  if (BeginSession(m, std::move(*graph), now)) ++statistics_.sessions_joined;
}

template <int D>
void Agent<D>::Handle(RobotId sender, const PoseShare<D>& m, double now) {
  if (session_ && session_->id() == m.session) {
    session_->OnShare(sender, m, now);
    FinishSessionIfDone();
  }
}

template <int D>
void Agent<D>::Handle(RobotId sender, const DpgoDone<D>& m, double now) {
  // Results are repeated (they may be lost); a repeat, or an older session's result arriving
  // late, must not undo a newer one.
  if (!m.declined && IsNewerResult(sender, m.session)) {
    adopted_session_[sender] = m.session;
    for (std::size_t k = 0; k < m.keyframes.size(); ++k)
      store_.SetEstimate(m.keyframes[k], m.poses[k]);
  }
  if (session_ && session_->id() == m.session) {
    session_->OnDone(sender, m.declined, now);
    FinishSessionIfDone();
  }
}

// --- The partitioning tick ---

template <int D>
void Agent<D>::Tick() {
  const double now = clock_.Now();
  membership_.Update(now);
  if (now >= next_heartbeat_) {
    SendHeartbeat();
    next_heartbeat_ = now + options_.heartbeat_period_s;
  }
  Pull(now);
  if (options_.method == AgentMethod::kProposed) MaybeRepartition(now);
  MaybeStartSession(now);
  if (session_ && !session_->done()) {
    session_->Tick(now);
    FinishSessionIfDone();
  }
  RepeatStart(now);
  RepeatResult(now);
}

template <int D>
bool Agent<D>::IsNewerResult(RobotId robot, std::uint64_t session) const {
  const std::uint64_t adopted = adopted_session_[robot];
  return session > adopted || (session >> kSessionMainShift) != (adopted >> kSessionMainShift);
}

template <int D>
void Agent<D>::RepeatResult(double now) {
  if (!last_result_ || repeats_left_ == 0 || now < next_repeat_) return;
  --repeats_left_;
  next_repeat_ = now + kResultRepeatPeriod;
  Send(kBroadcast, *last_result_);
}

template <int D>
void Agent<D>::SendHeartbeat() {
  Send(kBroadcast,
       Heartbeat{options_.incarnation,
                 membership_.alive(),
                 store_.known(),
                 stamp_,
                 last_result_ ? last_result_->session : 0,
                 front_end_done_});
}

template <int D>
std::vector<std::uint64_t> Agent<D>::PullVector() const {
  std::vector<std::uint64_t> known = store_.known();
  if (options_.method == AgentMethod::kProposed) return known;
  // Baseline: only the keyframes of the robots in reach, which stand in for the boundary poses
  // and loop closures that DGS exchanges between them.
  const std::vector<RobotId>& members = membership_.members();
  for (RobotId r = 0; r < known.size(); ++r) {
    if (!std::binary_search(members.begin(), members.end(), r))
      known[r] = std::numeric_limits<std::uint64_t>::max();
  }
  return known;
}

template <int D>
void Agent<D>::Pull(double now) {
  if (now < next_pull_) return;
  const std::vector<std::uint64_t> known = PullVector();
  // From the one peer in reach that holds the most keyframes we lack (others answer later).
  std::size_t best_surplus = 0;
  RobotId best = options_.id;
  bool want_partition = false;
  for (RobotId peer : membership_.alive()) {
    std::size_t surplus = 0;
    const MissingKeyframes missing = Diff(known, peer_known_[peer]);
    for (std::size_t r = 0; r < missing.from.size(); ++r)
      surplus += missing.to[r] - missing.from[r];
    const bool newer = IsNewer(peer_stamp_[peer], stamp_);
    if (surplus > best_surplus || (best == options_.id && newer)) {
      best_surplus = surplus;
      best = peer;
      want_partition = newer;
    }
  }
  if (best == options_.id) return;
  const bool partition = options_.method == AgentMethod::kProposed &&
                         (want_partition || IsNewer(peer_stamp_[best], stamp_));
  Send(best, PullRequest{known, partition});
  ++statistics_.pulls_sent;
  next_pull_ = now + options_.pull_period_s;
}

template <int D>
void Agent<D>::MaybeRepartition(double now) {
  if (membership_.main() != options_.id || !membership_.stable(now) || in_session()) return;
  const bool topology_changed = partition_members_ != membership_.members() ||
                                membership_at_repartition_ != membership_.version();
  const std::size_t grown = store_.size() - std::min(store_.size(), size_at_repartition_);
  const bool enough_new = grown >= options_.repartition_interval ||
                          (options_.growth_trigger > 0.0 && grown >= membership_.members().size() &&
                           static_cast<double>(grown) >=
                               options_.growth_trigger * static_cast<double>(size_at_repartition_));
  if (store_.size() == 0 || (!topology_changed && !enough_new)) return;
  Repartition();
}

template <int D>
void Agent<D>::Repartition() {
  typename KeyframeStore<D>::Structure structure = store_.BuildStructure();
  partition::RepartitionResult result = repartitioner_->Repartition(
      structure.adjacency, MemberLabels(structure), membership_.members().size());
  BalanceFactorWork(structure, &result.labels);
  ++statistics_.repartitions;
  size_at_repartition_ = store_.size();
  membership_at_repartition_ = membership_.version();
  PublishPartition(std::move(structure), result.labels);
}

template <int D>
std::vector<partition::PartId> Agent<D>::MemberLabels(
    const typename KeyframeStore<D>::Structure& structure) const {
  const std::vector<RobotId>& members = membership_.members();
  std::vector<partition::PartId> labels;
  labels.reserve(structure.parts.size());
  for (RobotId part : structure.parts) {
    const std::size_t k = IndexOf(members, part);
    labels.push_back(k < members.size() ? static_cast<partition::PartId>(k) : partition::kNoPart);
  }
  return labels;
}

template <int D>
std::size_t Agent<D>::BalanceFactorWork(const typename KeyframeStore<D>::Structure& structure,
                                        std::vector<partition::PartId>* labels) const {
  if (options_.factor_balance.tolerance == 0.0) return 0;
  return partition::BalanceFactorWork(
             structure.adjacency, labels, membership_.members().size(), options_.factor_balance, D)
      .moved;
}

template <int D>
void Agent<D>::PublishPartition(typename KeyframeStore<D>::Structure structure,
                                const std::vector<partition::PartId>& labels) {
  const std::vector<RobotId>& members = membership_.members();
  PartitionUpdate update;
  update.stamp = {std::max(stamp_.epoch, newest_epoch_seen_) + 1, options_.id};
  update.members = members;
  update.keyframes = std::move(structure.keyframes);
  update.parts.reserve(labels.size());
  for (partition::PartId label : labels) update.parts.push_back(members[label]);
  newest_epoch_seen_ = update.stamp.epoch;
  Adopt(update);
  Send(kBroadcast, std::move(update));
}

template <int D>
bool Agent<D>::BalanceBeforeSession() {
  if (options_.method != AgentMethod::kProposed || options_.factor_balance.tolerance == 0.0 ||
      balanced_for_session_)
    return false;
  balanced_for_session_ = true;
  typename KeyframeStore<D>::Structure structure = store_.BuildStructure();
  std::vector<partition::PartId> labels = MemberLabels(structure);
  // A keyframe in the part of a robot outside the sub-swarm waits for the next repartition.
  if (std::find(labels.begin(), labels.end(), partition::kNoPart) != labels.end()) return false;
  const std::size_t moved = BalanceFactorWork(structure, &labels);
  if (moved == 0) return false;
  ++statistics_.factor_refinements;
  statistics_.factor_refinement_moves += moved;
  PublishPartition(std::move(structure), labels);
  return true;
}

template <int D>
void Agent<D>::Adopt(const PartitionUpdate& update) {
  store_.ApplyPartition(update);
  if (IsNewer(update.stamp, stamp_)) {
    stamp_ = update.stamp;
    partition_members_ = update.members;
  }
  UpdateFennelParameters();
}

template <int D>
void Agent<D>::UpdateFennelParameters() {
  // UpdateFENNELParam: n_v ← |V| + dn, n_e ← (|V| + dn)/|V| · |E|.
  const double vertices = static_cast<double>(store_.size());
  const double dn = static_cast<double>(options_.repartition_interval);
  expected_vertices_ = vertices + dn;
  expected_edges_ =
      vertices > 0.0 ? (vertices + dn) / vertices * static_cast<double>(store_.num_edges()) : 0.0;
}

template <int D>
PartitionUpdate Agent<D>::CurrentPartition() const {
  PartitionUpdate update;
  update.stamp = stamp_;
  update.members = partition_members_;
  for (KeyframeId id : store_.Keyframes()) {
    const RobotId part = *store_.PartOf(id);
    if (!std::binary_search(partition_members_.begin(), partition_members_.end(), part)) continue;
    update.keyframes.push_back(id);
    update.parts.push_back(part);
  }
  return update;
}

// --- NeedSolvePGO ---

template <int D>
std::vector<std::uint64_t> Agent<D>::Snapshot() const {
  // What every member holds, by the version vectors of their last heartbeats.
  const std::vector<RobotId>& members = membership_.members();
  std::vector<std::uint64_t> snapshot = store_.known();
  for (RobotId peer : members) {
    if (peer == options_.id) continue;
    for (std::size_t r = 0; r < snapshot.size(); ++r)
      snapshot[r] = std::min(snapshot[r], peer_known_[peer][r]);
  }
  if (options_.method == AgentMethod::kBaseline) {
    for (RobotId r = 0; r < snapshot.size(); ++r) {
      if (!std::binary_search(members.begin(), members.end(), r)) snapshot[r] = 0;
    }
  }
  return snapshot;
}

template <int D>
void Agent<D>::MaybeStartSession(double now) {
  if (membership_.main() != options_.id || !membership_.stable(now) || now < next_solve_) return;
  if (session_ && !session_->done() && now - session_started_ < options_.session_timeout_s) return;
  const std::vector<RobotId>& members = membership_.members();
  if (options_.method == AgentMethod::kProposed) {
    if (partition_members_ != members) return;
    if (BalanceBeforeSession()) return;
    // Every member must hold our partition (a lost push is pulled again), or it would decline.
    for (RobotId r : members) {
      if (r != options_.id && !(peer_stamp_[r] == stamp_)) return;
    }
  }
  DpgoStart start;
  start.session = (std::uint64_t{options_.id} << kSessionMainShift) | ++sessions_;
  start.stamp = stamp_;
  start.members = members;
  start.known = Snapshot();
  start.solver = options_.solver;
  next_solve_ = now + options_.solve_period_s;
  balanced_for_session_ = false;
  if (RepeatsLastSession(start)) return;
  std::optional<SessionGraph<D>> graph = store_.BuildSession(start.known, members);
  BDPGO_ASSERT(graph.has_value(), "the main holds every keyframe of its own snapshot");
  if (graph->graph.num_vertices() == 0) return;
  start.ownership_digest = graph->ownership_digest;
  // The start goes out before our first values, which the members need to have joined for.
  Send(kBroadcast, start);
  if (BeginSession(start, std::move(*graph), now)) {
    ++statistics_.sessions_started;
    start_ = start;
    last_start_ = start;
    next_start_repeat_ = now + options_.session.resend_s;
  }
}

template <int D>
bool Agent<D>::RepeatsLastSession(const DpgoStart& start) const {
  // DGS stops when a sweep changes less than its thresholds, so a session from its own result
  // over the same graph stops at once: it would cost the swarm a round of messages for nothing.
  if (!last_start_ || !last_result_ || last_result_->session != last_start_->session) return false;
  return last_start_->known == start.known && last_start_->members == start.members &&
         last_start_->stamp == start.stamp && last_start_->solver == start.solver;
}

template <int D>
bool Agent<D>::SwarmIdle() const {
  if (!front_end_done_ || in_session() || !last_result_) return false;
  if (!membership_.stable(clock_.Now())) return false;
  if (last_completed_keyframes_ != GraphKeyframes().size()) return false;
  for (RobotId peer : membership_.members()) {
    if (peer == options_.id) continue;
    if (!peer_front_end_done_[peer] || peer_known_[peer] != store_.known() ||
        !(peer_stamp_[peer] == stamp_) || peer_result_session_[peer] != last_result_->session)
      return false;
    // A peer's heartbeat can outrun its lost result: stopping then would keep its older poses.
    if (adopted_session_[peer] != last_result_->session) return false;
  }
  return true;
}

template <int D>
void Agent<D>::RepeatStart(double now) {
  // The start may have been lost; a member that never joins would hold up every round.
  if (!start_ || !in_session() || session_->id() != start_->session || now < next_start_repeat_)
    return;
  if (session_->HeardFromEveryone()) {
    start_.reset();
    return;
  }
  next_start_repeat_ = now + options_.session.resend_s;
  Send(kBroadcast, *start_);
}

template <int D>
bool Agent<D>::BeginSession(const DpgoStart& start, SessionGraph<D> graph, double now) {
  auto session = DpgoSession<D>::Create(
      start,
      options_.id,
      std::move(graph),
      options_.session,
      [this](Payload<D> payload) { Send(kBroadcast, std::move(payload)); },
      now);
  if (!session.ok()) {
    spdlog::warn("robot {}: cannot take part in DPGO session {}: {}",
                 options_.id,
                 start.session,
                 session.status().message());
    ++statistics_.session_failures;
    Decline(start.session);
    return false;
  }
  session_ = std::move(*session);
  session_started_ = now;
  session_collected_ = false;
  FinishSessionIfDone();
  return true;
}

template <int D>
void Agent<D>::FinishSessionIfDone() {
  if (!session_ || !session_->done() || session_collected_) return;
  session_collected_ = true;
  repeats_left_ = kResultRepeats;
  next_repeat_ = clock_.Now() + kResultRepeatPeriod;
  const SessionStatistics& run = session_->statistics();
  statistics_.session_timeouts += run.timeouts;
  statistics_.session_absent_robots += run.absent_robots;
  statistics_.session_iterations += static_cast<std::size_t>(
      run.rotation_iterations + run.pose_iterations + run.asapp_iterations);
  const DpgoDone<D>& result = session_->result();
  if (result.declined) {
    if (session_->failure()) {
      spdlog::warn("robot {}: DPGO session {} failed: {}",
                   options_.id,
                   session_->id(),
                   *session_->failure());
      ++statistics_.session_failures;
    }
  } else {
    last_result_ = result;
    last_completed_start_ = session_started_;
    last_completed_keyframes_ = session_->keyframes();
    ++statistics_.sessions_completed;
    statistics_.session_seconds += clock_.Now() - session_started_;
    for (std::size_t k = 0; k < result.keyframes.size(); ++k)
      store_.SetEstimate(result.keyframes[k], result.poses[k]);
  }
}

template class Agent<2>;
template class Agent<3>;

}  // namespace bdpgo::swarm

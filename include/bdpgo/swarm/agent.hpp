// The BDPGO agent that runs on every robot: the paper's Algorithm 1 (paper.md). It knows no
// middleware: it sends plain messages through a Transport, reads time from a Clock, and is driven
// by three calls: AddLocalKeyframe (the robot's own front end), Receive (every message from a
// peer) and Tick (often, e.g. every 50 ms).
//
//  - HandleNewKeyframe: FENNEL places the keyframe among the parts of the sub-swarm, and the
//    keyframe, its edges and its part are pushed to everyone in reach.
//  - HandleRemoteKeyframe / HandleRemotePartitions: keyframes take the part their sender chose;
//    a partition replaces the parts where its stamp (epoch, main) is newer, then
//    UpdateFENNELParam.
//  - The partitioning tick: heartbeats carry the version vector of keyframes held, and a robot
//    pulls what a peer holds and it lacks (anti-entropy, which also merges sub-swarms). The main
//    robot (smallest id of the sub-swarm, once membership has been stable for one timeout)
//    repartitions on a topology change or after dn new keyframes (or 5 % growth), with the
//    repartition backend (URA's role), and pushes the partition. On request it evens the parts'
//    predicted DGS work after each repartition and again before each session (AgentOptions::
//    factor_balance), since FENNEL's placements in between fill parts by their pose counts.
//  - NeedSolvePGO, at a fixed rate: the main starts a DPGO session (swarm/dpgo_session.hpp) over
//    the keyframes every member holds.
// Baseline mode is the old behaviour: every keyframe stays in its robot's part, and a sub-swarm's
// graph holds only the keyframes of its current members; robots pull only those (they stand in
// for the boundary poses and loop closures DGS exchanges).
//
// Every incoming message is validated first; a bad one is counted, logged and dropped without
// touching the agent's state.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/partition/factor_work.hpp>
#include <bdpgo/partition/fennel.hpp>
#include <bdpgo/partition/repartitioner.hpp>
#include <bdpgo/swarm/dpgo_session.hpp>
#include <bdpgo/swarm/keyframe_store.hpp>
#include <bdpgo/swarm/membership.hpp>
#include <bdpgo/swarm/transport.hpp>

namespace bdpgo::swarm {

enum class AgentMethod { kBaseline, kProposed };
const char* ToString(AgentMethod method);
bool FromString(std::string_view name, AgentMethod* method);

struct AgentOptions {
  RobotId id = 0;
  std::size_t swarm_size = 1;  // robots 0 … swarm_size − 1, ≤ 256
  AgentMethod method = AgentMethod::kProposed;
  SessionSolver solver = SessionSolver::kDgs;
  std::uint64_t incarnation = 1;  // new on every start of the process
  double heartbeat_period_s = 0.1;
  MembershipOptions membership;
  double pull_period_s = 0.5;             // at most one pull per period
  std::size_t pull_batch = 1000;          // keyframes per answer to a pull
  std::size_t repartition_interval = 50;  // dn
  double growth_trigger = 0.05;
  partition::FennelOptions fennel = {
      .nu = 1.03, .capacity_from_current_size = true, .max_imbalance = 1.10};
  partition::RepartitionOptions repartition = {.backend = partition::RepartitionBackend::kUraPick};
  // The main moves poses until every part's predicted DGS work (partition/factor_work.hpp) is
  // within the tolerance of the mean, after each repartition and before each session, as
  // `bench dgs` balances DGS's parts (docs/partition.md); tolerance 0 (the default) turns it
  // off. Off by default: at 0.03 it evened the parts' predicted work from 1.10–1.79 × the mean
  // to 1.02–1.03 on five datasets, but Cubicle's sessions then ended 38–118 % above the optimum
  // against 8–20 %, and Intel's with a failed robot 32 % against 2 % (docs/swarm.md).
  partition::FactorBalanceOptions factor_balance;
  // NeedSolvePGO's rate. Sessions of large graphs last longer than this, so it sets how much
  // of the robots' CPU DPGO takes: at 30 s the Grid (8000 keyframes, 10 robots) simulates in
  // 96–117 s, at 20 s in 128 s, at 10 s in 137 s. On Intel 20 s ended closer to F*
  // (0.02–1.3 % against 0.05–6.5 % at 30 s; docs/swarm.md).
  double solve_period_s = 30.0;
  // A safety net only: every wait of a session times out, so sessions end by themselves.
  double session_timeout_s = 600.0;  // the main starts afresh after this long
  SessionOptions session;
  [[nodiscard]] Status Validate() const;
};

struct AgentStatistics {
  std::size_t received = 0;
  std::size_t dropped_invalid = 0;
  std::string last_invalid;  // why the last one was dropped
  std::size_t duplicate_keyframes = 0;
  std::size_t pulls_sent = 0;
  std::size_t repartitions = 0;
  // As main: the factor balances before a session that moved poses, and the poses they moved.
  std::size_t factor_refinements = 0;
  std::size_t factor_refinement_moves = 0;
  std::size_t sessions_started = 0;  // as main
  std::size_t sessions_joined = 0;
  std::size_t sessions_declined = 0;
  std::size_t session_failures = 0;
  // Summed over the sessions this robot took part in.
  std::size_t session_timeouts = 0;
  std::size_t session_absent_robots = 0;
  std::size_t session_iterations = 0;  // DGS sweeps (both stages) and ASAPP steps
  double session_seconds = 0.0;        // from start to this robot's result
  std::size_t sessions_completed = 0;
};

template <int D>
class Agent {
 public:
  // Options must be valid; the transport and the clock must outlive the agent.
  Agent(const AgentOptions& options, Transport<D>& transport, const Clock& clock);
  ~Agent();
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  // HandleNewKeyframe: the next keyframe of this robot (sequence = keyframes made so far) with
  // its edges to earlier keyframes. A wrong id or bad values are an error and change nothing.
  Status AddLocalKeyframe(KeyframeId id, const Pose<D>& pose, std::vector<EdgeRecord<D>> edges);
  void Receive(const Message<D>& message);
  void Tick();
  // The robot's front end will make no more keyframes (the mission is over); heartbeats say so.
  void FinishFrontEnd() { front_end_done_ = true; }
  [[nodiscard]] bool front_end_done() const { return front_end_done_; }
  // Nothing is left to do in this robot's sub-swarm: every member's front end is done, all hold
  // the same keyframes and partition, no session runs, and the last one covered every keyframe,
  // ended on every member, and every member's result of it has reached this robot. Members see this
  // within a heartbeat of each other, so a process can exit on it without its leaving start a
  // repartition among the others.
  [[nodiscard]] bool SwarmIdle() const;

  [[nodiscard]] RobotId id() const { return options_.id; }
  [[nodiscard]] const KeyframeStore<D>& store() const { return store_; }
  [[nodiscard]] const Membership& membership() const { return membership_; }
  [[nodiscard]] const PartitionStamp& partition_stamp() const { return stamp_; }
  [[nodiscard]] const std::vector<RobotId>& partition_members() const { return partition_members_; }
  [[nodiscard]] const AgentStatistics& statistics() const { return statistics_; }
  [[nodiscard]] bool in_session() const;
  // When the last session this robot completed started (−∞ before the first).
  [[nodiscard]] double last_completed_session_start() const { return last_completed_start_; }
  // Keyframes in the graph of that session.
  [[nodiscard]] std::size_t last_completed_session_keyframes() const {
    return last_completed_keyframes_;
  }
  // The keyframes of this robot's sub-swarm graph: every keyframe held (proposed), or those made
  // by the robots in reach (baseline).
  [[nodiscard]] std::vector<KeyframeId> GraphKeyframes() const;
  // That graph, at this robot's estimates.
  [[nodiscard]] PoseGraph<D> Graph() const;

 private:
  // Whether a held keyframe belongs to this robot's sub-swarm graph (see GraphKeyframes).
  [[nodiscard]] bool InGraph(KeyframeId id) const;
  void Send(RobotId target, Payload<D> payload);
  void SendHeartbeat();
  // The version vector a pull sends: what this robot holds of the keyframes it wants.
  [[nodiscard]] std::vector<std::uint64_t> PullVector() const;
  void Pull(double now);
  void MaybeRepartition(double now);
  void Repartition();
  // Each held keyframe's part as an index into the sub-swarm's members, kNoPart for a part of a
  // robot outside it.
  [[nodiscard]] std::vector<partition::PartId> MemberLabels(
      const typename KeyframeStore<D>::Structure& structure) const;
  // The factor balance of `labels` (by member index) over `structure`; returns the poses moved.
  std::size_t BalanceFactorWork(const typename KeyframeStore<D>::Structure& structure,
                                std::vector<partition::PartId>* labels) const;
  // Adopts and pushes `labels` (by member index, one per keyframe of `structure`) as a
  // partition with a new stamp.
  void PublishPartition(typename KeyframeStore<D>::Structure structure,
                        const std::vector<partition::PartId>& labels);
  // As main, once per due session: evens the current parts' predicted work; true if that moved
  // poses and pushed a new partition, which the members must hold before the session starts.
  bool BalanceBeforeSession();
  void MaybeStartSession(double now);
  // Whether `start` is the last session this robot started, over the same graph, and it ended.
  [[nodiscard]] bool RepeatsLastSession(const DpgoStart& start) const;
  // Sets up this robot's side of a session; on failure declines it and returns false.
  bool BeginSession(const DpgoStart& start, SessionGraph<D> graph, double now);
  // Takes the own result of a session that has ended into the estimates, once.
  void FinishSessionIfDone();
  void Adopt(const PartitionUpdate& update);
  void UpdateFennelParameters();
  [[nodiscard]] RobotId PlaceNewKeyframe(const std::vector<EdgeRecord<D>>& edges,
                                         KeyframeId id) const;
  [[nodiscard]] std::vector<std::uint64_t> Snapshot() const;
  [[nodiscard]] PartitionUpdate CurrentPartition() const;

  void Handle(RobotId sender, const Heartbeat& m, double now);
  void Handle(RobotId sender, const KeyframeBatch<D>& m, double now);
  void Handle(RobotId sender, const PullRequest& m, double now);
  void Handle(RobotId sender, const PartitionUpdate& m, double now);
  void Handle(RobotId sender, const DpgoStart& m, double now);
  void Handle(RobotId sender, const PoseShare<D>& m, double now);
  void Handle(RobotId sender, const DpgoDone<D>& m, double now);
  void Decline(std::uint64_t session);
  // As main: sends the session's start again until every member has been heard from.
  void RepeatStart(double now);
  // Whether `session` is a later result of `robot` than the one adopted.
  [[nodiscard]] bool IsNewerResult(RobotId robot, std::uint64_t session) const;
  // Sends this robot's last result again, a few times after the session (results may be lost).
  void RepeatResult(double now);

  AgentOptions options_;
  Transport<D>& transport_;
  const Clock& clock_;
  KeyframeStore<D> store_;
  Membership membership_;
  std::unique_ptr<partition::Repartitioner> repartitioner_;
  PartitionStamp stamp_;
  std::vector<RobotId> partition_members_;
  std::uint64_t newest_epoch_seen_ = 0;
  double expected_vertices_ = 0.0;  // FENNEL's n_v and n_e after the last partition
  double expected_edges_ = 0.0;
  std::size_t size_at_repartition_ = 0;
  std::uint64_t membership_at_repartition_ = 0;
  std::vector<std::vector<std::uint64_t>> peer_known_;  // from heartbeats, by robot
  std::vector<PartitionStamp> peer_stamp_;
  std::vector<std::uint64_t> peer_result_session_;
  std::vector<bool> peer_front_end_done_;
  bool front_end_done_ = false;
  double next_heartbeat_ = 0.0;
  double next_pull_ = 0.0;
  double next_solve_ = 0.0;
  bool balanced_for_session_ = false;  // the due session's factor balance has run
  std::uint64_t sessions_ = 0;
  std::unique_ptr<DpgoSession<D>> session_;
  double session_started_ = 0.0;
  bool session_collected_ = false;
  std::optional<DpgoStart> start_;       // of the session this robot started, until all joined
  std::optional<DpgoStart> last_start_;  // of the last session this robot started
  double next_start_repeat_ = 0.0;
  int repeats_left_ = 0;
  double next_repeat_ = 0.0;
  std::vector<std::uint64_t> adopted_session_;  // by robot: the last session whose result we took
  std::vector<double> next_result_pull_;        // by robot
  std::optional<DpgoDone<D>> last_result_;      // this robot's latest completed result
  double last_completed_start_ = -std::numeric_limits<double>::infinity();
  std::size_t last_completed_keyframes_ = 0;
  AgentStatistics statistics_;
};

}  // namespace bdpgo::swarm

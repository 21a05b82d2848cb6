// `bdpgo agent`: one robot of a real swarm. The same Agent as the simulator, on a steady clock,
// talking to the other robots over LCM UDP multicast (net_lcm) and taking its own keyframes from
// its front end (`bdpgo replay`, or a SLAM front end publishing FE_KF packets). It writes its
// state to --out on SIGTERM/SIGINT, or once the swarm is idle after its front end is done.
#include <atomic>
#include <csignal>
#include <filesystem>
#include <map>
#include <memory>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/net_lcm/lcm_transport.hpp>

#include "agent_options.hpp"
#include "agent_state.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "link_options.hpp"

namespace bdpgo::cli {
namespace {

std::atomic<bool> g_stop_requested{false};

extern "C" void RequestStop(int /*signal*/) { g_stop_requested.store(true); }

struct AgentCommandOptions {
  RobotId id = 0;
  std::size_t robots = 10;
  int dimension = 3;
  LinkCliOptions link;
  std::size_t chunk_bytes = 1300;
  std::string out;
  double peer_timeout_s = swarm::MembershipOptions{}.peer_timeout_s;
  double heartbeat_period_s = swarm::AgentOptions{}.heartbeat_period_s;
  double idle_exit_s = 3.0;
  double status_period_s = 1.0;
  std::uint64_t seed = 1;
  AgentCliOptions agent;
};

// The front end's keyframes in their order: the agent needs sequence 0, 1, 2, …, and the front
// end resends what the agent's heartbeats have not acknowledged yet.
template <int D>
class FrontEndFeed {
 public:
  void Add(net_lcm::FrontEndKeyframe<D> keyframe) {
    const SequenceId sequence = keyframe.id.sequence();
    if (sequence >= next_) waiting_.emplace(sequence, std::move(keyframe));
  }
  // Hands the keyframes that are next in order to the agent.
  void Apply(swarm::Agent<D>* agent, AgentRun* run) {
    for (auto it = waiting_.begin(); it != waiting_.end() && it->first == next_;
         it = waiting_.erase(it), ++next_) {
      net_lcm::FrontEndKeyframe<D>& k = it->second;
      const Status added = agent->AddLocalKeyframe(k.id, k.pose, std::move(k.edges));
      if (added.ok()) {
        ++run->front_end_keyframes;
      } else {
        ++run->front_end_rejected;
        spdlog::error("robot {}: the front end's keyframe {} is refused: {}",
                      agent->id(),
                      k.id.sequence(),
                      added.message());
      }
    }
    if (end_ && next_ >= end_->keyframes && !agent->front_end_done()) {
      spdlog::info("robot {}: the front end is done after {} keyframes", agent->id(), next_);
      agent->FinishFrontEnd();
    }
  }
  void End(const net_lcm::FrontEndEnd& end) { end_ = end; }

 private:
  std::map<SequenceId, net_lcm::FrontEndKeyframe<D>> waiting_;
  SequenceId next_ = 0;
  std::optional<net_lcm::FrontEndEnd> end_;
};

Result<net_lcm::LinkOptions> LinkOptionsOf(const AgentCommandOptions& o) {
  Result<net_lcm::LinkOptions> link = MakeLinkOptions(o.link, o.id, o.robots, net_lcm::kAgentRole);
  if (!link.ok()) return link.status();
  link->chunk_bytes = o.chunk_bytes;
  BDPGO_RETURN_IF_ERROR(link->Validate());
  return link;
}

Status CheckOptions(const AgentCommandOptions& o) {
  if (o.out.empty()) return Status::Ok();
  std::error_code error;
  std::filesystem::create_directories(o.out, error);
  if (error) return Status::IoError(fmt::format("--out {}: {}", o.out, error.message()));
  if (!(o.idle_exit_s >= 0.0)) return Status::InvalidArgument("--idle-exit: must be ≥ 0");
  if (!(o.status_period_s >= 0.0)) return Status::InvalidArgument("--status-period: must be ≥ 0");
  return Status::Ok();
}

// The run's record from its start, and the start announced (with a warning for an open swarm).
AgentRun StartRun(const AgentCommandOptions& options,
                  const SteadyClock& clock,
                  bool authenticated,
                  int dimension,
                  std::uint64_t incarnation) {
  AgentRun run;
  run.started = clock.Now();
  run.unix_minus_steady =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count() -
      run.started;
  run.authenticated = authenticated;
  if (!authenticated) {
    spdlog::warn(
        "robot {}: NO --swarm-key: the swarm is open, anyone on {} can send keyframes "
        "and partitions",
        options.id,
        options.link.url);
  }
  spdlog::info("robot {} of {} ({}D) on {} (incarnation {})",
               options.id,
               options.robots,
               dimension,
               options.link.url,
               incarnation);
  return run;
}

// Feeds the agent the network's messages and its front end's keyframes, and ticks it, until a
// signal or (with --idle-exit) a swarm idle for long enough; writes the status report on the way.
template <int D>
void RunUntilExit(const AgentCommandOptions& options,
                  const SteadyClock& clock,
                  net_lcm::LcmTransport<D>& transport,
                  swarm::Agent<D>& agent,
                  AgentRun* run) {
  FrontEndFeed<D> feed;
  double idle_since = -1.0;
  double next_status = run->started;
  const std::filesystem::path out = options.out;
  while (true) {
    net_lcm::Inbox<D> inbox = transport.Take(std::chrono::milliseconds(10));
    for (const swarm::Message<D>& message : inbox.messages) agent.Receive(message);
    for (net_lcm::FrontEndKeyframe<D>& k : inbox.keyframes) feed.Add(std::move(k));
    if (inbox.end) feed.End(*inbox.end);
    feed.Apply(&agent, run);
    agent.Tick();
    const double now = clock.Now();
    if (run->partitions.empty() || !(run->partitions.back().stamp == agent.partition_stamp()))
      run->partitions.push_back(
          {agent.partition_stamp(), agent.partition_members(), now + run->unix_minus_steady});
    if (g_stop_requested.load()) {
      run->exit_reason = "signal";
      return;
    }
    idle_since = agent.SwarmIdle() ? (idle_since < 0.0 ? now : idle_since) : -1.0;
    if (options.idle_exit_s > 0.0 && idle_since >= 0.0 && now - idle_since >= options.idle_exit_s) {
      run->exit_reason = "idle";
      return;
    }
    if (!out.empty() && options.status_period_s > 0.0 && now >= next_status) {
      next_status = now + options.status_period_s;
      if (Status s = WriteReport(AgentReportJson(agent, transport, *run, now), out); !s.ok())
        spdlog::error("{}", s.message());
    }
  }
}

template <int D>
int RunAgent(AgentCommandOptions options, net_lcm::LinkOptions link_options) {
  Result<std::unique_ptr<net_lcm::LcmLink>> link = net_lcm::LcmLink::Create(link_options);
  if (!link.ok()) return ReportError(link.status());
  const std::uint64_t incarnation = (*link)->incarnation();
  net_lcm::LcmTransport<D> transport(std::move(*link));
  swarm::AgentOptions& agent_options = options.agent.agent;
  agent_options.incarnation = incarnation;
  const SteadyClock clock;
  swarm::Agent<D> agent(agent_options, transport, clock);
  AgentRun run = StartRun(options, clock, link_options.key.has_value(), D, incarnation);
  std::signal(SIGTERM, RequestStop);
  std::signal(SIGINT, RequestStop);
  RunUntilExit(options, clock, transport, agent, &run);
  const nlohmann::json report = AgentReportJson(agent, transport, run, clock.Now());
  spdlog::info(
      "robot {}: exits ({}): {} keyframes, epoch {}, {} sessions, cost {:.6g}, {} "
      "messages rejected",
      options.id,
      run.exit_reason,
      agent.store().size(),
      agent.partition_stamp().epoch,
      agent.statistics().sessions_completed,
      report["final_cost"].get<double>(),
      report["rejected_messages"].get<std::size_t>());
  if (!options.out.empty()) {
    if (Status s = WriteAgentState(agent, options.out); !s.ok()) return ReportError(s);
    if (Status s = WriteReport(report, options.out); !s.ok()) return ReportError(s);
  }
  return kExitOk;
}

int RunAgentCommand(AgentCommandOptions options) {
  if (Status s = CheckOptions(options); !s.ok()) return ReportError(s);
  FinishAgentOptions(&options.agent);
  swarm::AgentOptions& a = options.agent.agent;
  a.id = options.id;
  a.swarm_size = options.robots;
  a.heartbeat_period_s = options.heartbeat_period_s;
  a.membership.peer_timeout_s = options.peer_timeout_s;
  a.membership.stable_s = options.peer_timeout_s;
  a.repartition.seed = options.seed;
  // The link's checks first: they name the command's options (--id, --robots, …).
  Result<net_lcm::LinkOptions> link = LinkOptionsOf(options);
  if (!link.ok()) return ReportError(link.status());
  if (Status s = a.Validate(); !s.ok()) return ReportError(s);
  return options.dimension == 2 ? RunAgent<2>(options, *link) : RunAgent<3>(options, *link);
}

}  // namespace

void AddAgentCommand(CLI::App* app, int* exit_code) {
  auto options = std::make_shared<AgentCommandOptions>();
  CLI::App* command = app->add_subcommand(
      "agent",
      "Run one robot of a swarm over LCM UDP multicast (docs/net_lcm.md)\n"
      "  e.g. bdpgo agent --id 0 --robots 5 --url 'udpm://239.255.76.67:7667?ttl=1' \\\n"
      "         --swarm-key swarm.key --out run/r0");
  command->add_option("--id", options->id, "This robot's id, 0 … robots − 1")->required();
  command->add_option("--robots", options->robots, "Robots of the swarm")->capture_default_str();
  command->add_option("--dimension", options->dimension, "2 or 3: the poses of the swarm")
      ->check(CLI::IsMember({2, 3}))
      ->capture_default_str();
  AddLinkOptions(command, &options->link);
  command->add_option(
      "--out", options->out, "Folder for report.json, and graph.g2o and partition.csv at exit");
  command->add_option("--chunk-bytes", options->chunk_bytes, "Payload bytes per datagram")
      ->capture_default_str();
  command
      ->add_option("--peer-timeout",
                   options->peer_timeout_s,
                   "Seconds of silence before a peer is gone (also the membership hysteresis)")
      ->capture_default_str();
  command->add_option("--heartbeat-period", options->heartbeat_period_s, "Seconds")
      ->capture_default_str();
  command
      ->add_option("--idle-exit",
                   options->idle_exit_s,
                   "Exit after the swarm has been idle this long, the front end done; 0: never")
      ->capture_default_str();
  command
      ->add_option("--status-period",
                   options->status_period_s,
                   "Seconds between report.json updates; 0: only at exit")
      ->capture_default_str();
  AddSeedOption(command, &options->seed, "Seed of the repartitions");
  AddAgentOptions(command, &options->agent);
  command->callback([options, exit_code] { *exit_code = RunAgentCommand(*options); });
}

}  // namespace bdpgo::cli

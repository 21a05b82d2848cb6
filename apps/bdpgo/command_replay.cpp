// `bdpgo replay`: stands in for one robot's SLAM front end. It feeds the robot's agent (over the
// same LCM group) the keyframes and edges that robot makes in a scenario, at their scenario
// times divided by --speed, resends what the agent's heartbeats have not acknowledged, and ends
// once the agent's heartbeats say it took the end of the stream.
#include <chrono>
#include <memory>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/net_lcm/lcm_link.hpp>
#include <bdpgo/sim/swarm_simulation.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "link_options.hpp"
#include "partitioner_options.hpp"

namespace bdpgo::cli {
namespace {

struct ReplayCommandOptions {
  std::string path;
  RobotId robot = 0;
  int robots = 10;
  std::uint64_t seed = 1;
  LinkCliOptions link;
  double speed = 1.0;
  double resend_s = 1.0;          // silence on acknowledgements before resending
  double agent_timeout_s = 30.0;  // no heartbeat from the agent this long: give up
  sim::ScenarioOptions scenario;
  io::ReadOptions read;
  CommonOptions common;
};

// What the agent's heartbeats acknowledge.
struct Acknowledged {
  std::uint64_t keyframes = 0;
  bool end = false;
  double last_heard = -1.0;
};

template <int D>
class Replay {
 public:
  Replay(const sim::Scenario<D>& scenario,
         const ReplayCommandOptions& options,
         net_lcm::LcmLink& link)
      : scenario_(scenario), options_(options), link_(link) {
    for (const sim::KeyframeEvent& event : scenario.stream) {
      if (scenario.graph.vertex(event.vertex).id.robot() == options.robot)
        events_.push_back(&event);
    }
  }

  Status Run() {
    const SteadyClock clock;
    const double start = clock.Now();
    double last_progress = start;
    double next_end = start;
    std::uint64_t acked_before = 0;
    spdlog::info("replay: robot {} makes {} keyframes over {:.1f} s",
                 options_.robot,
                 events_.size(),
                 events_.empty() ? 0.0 : events_.back()->time / options_.speed);
    while (!acked_.end || acked_.keyframes < events_.size()) {
      Listen(clock.Now());
      const double now = clock.Now();
      while (sent_ < events_.size() && now >= start + events_[sent_]->time / options_.speed)
        Send(sent_++);
      if (acked_.keyframes != acked_before) {
        acked_before = acked_.keyframes;
        last_progress = now;
      }
      if (acked_.keyframes < sent_ && now - last_progress > options_.resend_s) {
        for (std::size_t k = acked_.keyframes; k < sent_; ++k) Send(k);
        ++resend_rounds_;
        last_progress = now;
      }
      if (sent_ == events_.size() && now >= next_end) {
        link_.Publish(net_lcm::WireKind::kFrontEndEnd,
                      options_.robot,
                      net_lcm::EncodeFrontEndEnd({events_.size()}));
        next_end = now + 0.5;
      }
      const double heard = acked_.last_heard < 0.0 ? start : acked_.last_heard;
      if (now - heard > options_.agent_timeout_s) {
        return Status::FailedPrecondition(fmt::format(
            "no heartbeat from robot {}'s agent on {} for {:.0f} s ({} of {} keyframes taken)",
            options_.robot,
            options_.link.url,
            options_.agent_timeout_s,
            acked_.keyframes,
            events_.size()));
      }
    }
    spdlog::info("replay: robot {}'s agent took all {} keyframes ({} resend rounds)",
                 options_.robot,
                 events_.size(),
                 resend_rounds_);
    return Status::Ok();
  }

  [[nodiscard]] std::size_t keyframes() const { return events_.size(); }
  [[nodiscard]] std::size_t resend_rounds() const { return resend_rounds_; }

 private:
  void Send(std::size_t k) {
    const sim::KeyframeEvent& event = *events_[k];
    const Vertex<D>& vertex = scenario_.graph.vertex(event.vertex);
    const net_lcm::FrontEndKeyframe<D> keyframe{
        vertex.id, vertex.pose, sim::EventEdges(scenario_, event)};
    link_.Publish(net_lcm::WireKind::kFrontEndKeyframe,
                  options_.robot,
                  net_lcm::EncodeFrontEndKeyframe<D>(keyframe));
  }

  void Listen(double now) {
    for (const net_lcm::Delivery& d : link_.Take(std::chrono::milliseconds(5))) {
      if (d.sender != options_.robot || d.role != net_lcm::kAgentRole ||
          d.kind != net_lcm::WireKind::kHeartbeat)
        continue;
      Result<swarm::Payload<D>> payload = net_lcm::DecodePayload<D>(d.kind, d.bytes);
      if (!payload.ok()) continue;
      const auto& heartbeat = std::get<swarm::Heartbeat>(*payload);
      if (heartbeat.known.size() <= options_.robot) continue;
      acked_.keyframes = heartbeat.known[options_.robot];
      acked_.end = heartbeat.front_end_done;
      acked_.last_heard = now;
    }
  }

  const sim::Scenario<D>& scenario_;
  const ReplayCommandOptions& options_;
  net_lcm::LcmLink& link_;
  std::vector<const sim::KeyframeEvent*> events_;
  std::size_t sent_ = 0;
  std::size_t resend_rounds_ = 0;
  Acknowledged acked_;
};

int RunReplay(ReplayCommandOptions options) {
  if (!(options.speed > 0.0)) return ReportError(Status::InvalidArgument("--speed: must be > 0"));
  PartitionerOptions loading;
  options.scenario.robots = options.robots;
  options.scenario.seed = options.seed;
  loading.scenario = options.scenario;
  loading.incremental.num_parts = static_cast<std::size_t>(options.robots);
  Result<sim::AnyScenario> scenario = LoadScenario(options.path, options.read, &loading);
  if (!scenario.ok()) return ReportError(scenario.status());
  Result<net_lcm::LinkOptions> link_options =
      MakeLinkOptions(options.link,
                      options.robot,
                      static_cast<std::size_t>(options.robots),
                      net_lcm::kFrontEndRole);
  if (!link_options.ok()) return ReportError(link_options.status());
  link_options->kinds = {net_lcm::WireKind::kHeartbeat};
  Result<std::unique_ptr<net_lcm::LcmLink>> link = net_lcm::LcmLink::Create(*link_options);
  if (!link.ok()) return ReportError(link.status());
  const auto run = [&](const auto& sc) {
    Replay replay(sc, options, **link);
    if (Status s = replay.Run(); !s.ok()) return ReportError(s);
    if (options.common.json) {
      PrintJson({{"robot", options.robot},
                 {"keyframes", replay.keyframes()},
                 {"resend_rounds", replay.resend_rounds()}});
    }
    return kExitOk;
  };
  return std::visit(run, *scenario);
}

}  // namespace

void AddReplayCommand(CLI::App* app, int* exit_code) {
  auto options = std::make_shared<ReplayCommandOptions>();
  CLI::App* command = app->add_subcommand(
      "replay",
      "Feed one robot's agent its keyframes from a scenario in real time (a stand-in front end)\n"
      "  e.g. bdpgo replay run.scenario --robot 2 --url 'udpm://239.255.76.67:7667?ttl=1' "
      "--speed 4");
  command->add_option("path", options->path, "g2o file, multi-robot folder, or scenario file")
      ->required();
  command->add_option("--robot", options->robot, "The robot whose keyframes to replay")->required();
  command->add_option("--robots", options->robots, "Robots of the swarm")->capture_default_str();
  AddSeedOption(command, &options->seed, "Seed of the scenario");
  AddLinkOptions(command, &options->link);
  command->add_option("--speed", options->speed, "Scenario seconds per wall-clock second")
      ->capture_default_str();
  command
      ->add_option("--agent-timeout",
                   options->agent_timeout_s,
                   "Give up after this long without a heartbeat from the agent")
      ->capture_default_str();
  AddOdometryOption(command, &options->scenario);
  AddCommonOptions(command, &options->common);
  command->callback([options, exit_code] { *exit_code = RunReplay(*options); });
}

}  // namespace bdpgo::cli

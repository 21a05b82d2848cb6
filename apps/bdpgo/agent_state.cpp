#include "agent_state.hpp"

#include <fstream>

#include <fmt/format.h>

#include <bdpgo/core/costs.hpp>
#include <bdpgo/io/g2o.hpp>
#include <bdpgo/swarm/keyframe_store.hpp>

namespace bdpgo::cli {
namespace {

nlohmann::json TrafficJson(const net_lcm::LinkStatistics& s) {
  return {{"packets_sent", s.packets_sent},
          {"bytes_sent", s.bytes_sent},
          {"messages_sent", s.messages_sent},
          {"packets_received", s.packets_received},
          {"bytes_received", s.bytes_received},
          {"messages_received", s.messages_received},
          {"nacks_sent", s.nacks_sent},
          {"chunks_resent", s.chunks_resent},
          {"messages_abandoned", s.messages_abandoned}};
}

nlohmann::json SessionsJson(const swarm::AgentStatistics& s) {
  return {{"started", s.sessions_started},
          {"joined", s.sessions_joined},
          {"declined", s.sessions_declined},
          {"completed", s.sessions_completed},
          {"failures", s.session_failures},
          {"timeouts", s.session_timeouts},
          {"iterations", s.session_iterations},
          {"seconds", s.session_seconds}};
}

nlohmann::json PartitionsJson(const std::vector<PartitionChange>& changes) {
  nlohmann::json list = nlohmann::json::array();
  for (const PartitionChange& c : changes) {
    list.push_back({{"epoch", c.stamp.epoch},
                    {"main", c.stamp.main},
                    {"members", c.members},
                    {"unix_s", c.unix_s}});
  }
  return list;
}

}  // namespace

std::string KeyframesDigest(const std::vector<KeyframeId>& sorted_ids) {
  std::vector<std::uint64_t> raw;
  raw.reserve(sorted_ids.size());
  for (KeyframeId id : sorted_ids) raw.push_back(id.raw());
  return fmt::format("{:016x}", swarm::Digest(raw));
}

template <int D>
nlohmann::json AgentReportJson(const swarm::Agent<D>& agent,
                               const net_lcm::LcmTransport<D>& transport,
                               const AgentRun& run,
                               double now) {
  const net_lcm::LinkStatistics link = transport.link().statistics();
  const swarm::AgentStatistics& stats = agent.statistics();
  const PoseGraph<D> graph = agent.Graph();
  const std::vector<Pose<D>> poses = graph.Poses();
  const double last_session = agent.last_completed_session_start();
  nlohmann::json report = {
      {"robot", agent.id()},
      {"keyframes", agent.store().size()},
      {"keyframes_digest", KeyframesDigest(agent.store().Keyframes())},
      {"known", agent.store().known()},
      {"graph_keyframes", graph.num_vertices()},
      {"graph_edges", graph.num_edges()},
      {"partition_epoch", agent.partition_stamp().epoch},
      {"partition_main", agent.partition_stamp().main},
      {"members", agent.membership().members()},
      {"partition_members", agent.partition_members()},
      {"partitions", PartitionsJson(run.partitions)},
      {"rejected_messages", transport.rejected() + stats.dropped_invalid},
      {"rejected",
       {{"malformed", link.rejected_malformed},
        {"unauthenticated", link.rejected_unauthenticated},
        {"replayed", link.rejected_replayed},
        {"undecodable", transport.rejected_payloads()},
        {"invalid", stats.dropped_invalid},
        {"last", link.last_rejected.empty() ? stats.last_invalid : link.last_rejected}}},
      {"dpgo_sessions", stats.sessions_completed},
      {"sessions", SessionsJson(stats)},
      {"final_cost", ChordalCost<D>(graph, poses, ChordalWeighting::kSeSync)},
      {"last_session_start_unix",
       std::isfinite(last_session) ? nlohmann::json(last_session + run.unix_minus_steady)
                                   : nlohmann::json(nullptr)},
      {"last_session_keyframes", agent.last_completed_session_keyframes()},
      {"front_end_keyframes", run.front_end_keyframes},
      {"front_end_rejected", run.front_end_rejected},
      {"front_end_done", agent.front_end_done()},
      {"swarm_idle", agent.SwarmIdle()},
      {"authenticated", run.authenticated},
      {"traffic", TrafficJson(link)},
      {"uptime_s", now - run.started},
      {"exit_reason", run.exit_reason}};
  return report;
}

Status WriteReport(const nlohmann::json& report, const std::filesystem::path& folder) {
  const std::filesystem::path path = folder / "report.json";
  const std::filesystem::path partial = folder / "report.json.partial";
  {
    std::ofstream out(partial);
    out << report.dump(2) << '\n';
    if (!out) return Status::IoError(fmt::format("{}: cannot write", partial.string()));
  }
  std::error_code error;
  std::filesystem::rename(partial, path, error);
  if (error) return Status::IoError(fmt::format("{}: {}", path.string(), error.message()));
  return Status::Ok();
}

template <int D>
Status WriteAgentState(const swarm::Agent<D>& agent, const std::filesystem::path& folder) {
  BDPGO_RETURN_IF_ERROR(io::WriteG2oFile(agent.Graph(), folder / "graph.g2o"));
  const std::filesystem::path path = folder / "partition.csv";
  std::ofstream out(path);
  out << "keyframe,robot,sequence,part\n";
  for (KeyframeId id : agent.store().Keyframes()) {
    out << fmt::format(
        "{},{},{},{}\n", id.raw(), id.robot(), id.sequence(), *agent.store().PartOf(id));
  }
  if (!out) return Status::IoError(fmt::format("{}: cannot write", path.string()));
  return Status::Ok();
}

template nlohmann::json AgentReportJson(const swarm::Agent<2>&,
                                        const net_lcm::LcmTransport<2>&,
                                        const AgentRun&,
                                        double);
template nlohmann::json AgentReportJson(const swarm::Agent<3>&,
                                        const net_lcm::LcmTransport<3>&,
                                        const AgentRun&,
                                        double);
template Status WriteAgentState(const swarm::Agent<2>&, const std::filesystem::path&);
template Status WriteAgentState(const swarm::Agent<3>&, const std::filesystem::path&);

}  // namespace bdpgo::cli

#include "simulation_report.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "table.hpp"

namespace bdpgo::cli {
namespace {

std::string MemberList(const std::vector<RobotId>& members) {
  return fmt::format("{}", fmt::join(members, " "));
}

Table SubswarmTable(const sim::SimulationReport& report) {
  Table table({{"members", "members"},
               {"keyframes", "keyframes"},
               {"of total", "fraction", 3},
               {"connected", "connected"},
               {"members agree", "members_agree"},
               {"work max/mean", "predicted_work_balance", 3},
               {"final cost", "final_cost", 4},
               {"optimum", "optimum_cost", 4},
               {"gap", "relative_gap", 4}});
  for (const sim::SubswarmReport& s : report.subswarms) {
    const double fraction =
        report.total_keyframes == 0
            ? 0.0
            : static_cast<double>(s.keyframes) / static_cast<double>(report.total_keyframes);
    table.AddRow({MemberList(s.members),
                  s.keyframes,
                  fraction,
                  s.connected ? "yes" : "no",
                  s.members_agree ? "yes" : "no",
                  s.predicted_work_balance,
                  s.final_cost,
                  s.optimum_cost,
                  s.relative_gap});
  }
  return table;
}

Table TrafficTable(const sim::SimulationReport& report) {
  Table table({{"message", "type"},
               {"sent", "messages"},
               {"bytes", "bytes"},
               {"deliveries", "deliveries"},
               {"lost", "lost"}});
  for (const auto& [type, count] : report.traffic)
    table.AddRow({type, count.messages, count.bytes, count.deliveries, count.lost});
  return table;
}

Table AgentTable(const sim::SimulationReport& report) {
  Table table({{"robot", "robot"},
               {"alive", "alive"},
               {"keyframes", "keyframes"},
               {"epoch", "partition_epoch"},
               {"by main", "partition_main"},
               {"repartitions", "repartitions"},
               {"balances", "factor_refinements"},
               {"sessions started", "sessions_started"},
               {"joined", "sessions_joined"},
               {"declined", "sessions_declined"},
               {"sweeps", "session_iterations"},
               {"s per session", "seconds_per_session", 2},
               {"timeouts", "session_timeouts"},
               {"dropped invalid", "dropped_invalid"}});
  for (const sim::AgentReport& a : report.agents) {
    table.AddRow(
        {a.robot,
         a.alive ? "yes" : "no",
         a.keyframes,
         a.partition.epoch,
         a.partition.main,
         a.statistics.repartitions,
         a.statistics.factor_refinements,
         a.statistics.sessions_started,
         a.statistics.sessions_joined,
         a.statistics.sessions_declined,
         a.statistics.session_iterations,
         a.statistics.sessions_completed == 0
             ? 0.0
             : a.statistics.session_seconds / static_cast<double>(a.statistics.sessions_completed),
         a.statistics.session_timeouts,
         a.statistics.dropped_invalid});
  }
  return table;
}

}  // namespace

nlohmann::json SimulationJson(const sim::SimulationReport& report) {
  nlohmann::json subswarms = nlohmann::json::array();
  for (const sim::SubswarmReport& s : report.subswarms) {
    subswarms.push_back({{"members", s.members},
                         {"keyframes", s.keyframes},
                         {"edges", s.edges},
                         {"connected", s.connected},
                         {"members_agree", s.members_agree},
                         {"predicted_work_balance", s.predicted_work_balance},
                         {"final_cost", s.final_cost},
                         {"optimum_cost", s.optimum_cost},
                         {"relative_gap", s.relative_gap}});
  }
  nlohmann::json agents = AgentTable(report).ToJson();
  for (std::size_t k = 0; k < agents.size(); ++k) {
    agents[k]["alive"] = report.agents[k].alive;
    agents[k]["keyframes_digest"] = report.agents[k].keyframes_digest;
    agents[k]["partition_digest"] = report.agents[k].partition_digest;
  }
  nlohmann::json traffic = nlohmann::json::object();
  for (const auto& [type, count] : report.traffic) {
    traffic[type] = {{"messages", count.messages},
                     {"bytes", count.bytes},
                     {"deliveries", count.deliveries},
                     {"lost", count.lost}};
  }
  return {{"robots", report.robots},
          {"method", report.method},
          {"solver", report.solver},
          {"network", report.network},
          {"subswarms", subswarms},
          {"total_keyframes", report.total_keyframes},
          {"coverage_min", report.coverage_min},
          {"dropped_invalid_messages", report.dropped_invalid_messages},
          {"dpgo_sessions", report.dpgo_sessions},
          {"repartitions", report.repartitions},
          {"traffic", traffic},
          {"agents", agents},
          {"simulated_s", report.simulated_s},
          {"wall_s", report.wall_s}};
}

void PrintSimulation(const sim::SimulationReport& report) {
  fmt::print(
      "{} robots, {} network, method {}, solver {}: {:.1f} simulated s in {:.1f} s of wall time\n",
      report.robots,
      report.network,
      report.method,
      report.solver,
      report.simulated_s,
      report.wall_s);
  fmt::print(
      "{} keyframes made; smallest coverage of a live robot {:.3f}; {} DPGO sessions, {} "
      "repartitions; {} invalid messages dropped\n\n",
      report.total_keyframes,
      report.coverage_min,
      report.dpgo_sessions,
      report.repartitions,
      report.dropped_invalid_messages);
  fmt::print("Sub-swarms at the end (cost: chordal, SE-Sync weights):\n{}\n",
             SubswarmTable(report).ToMarkdown());
  fmt::print("Traffic:\n{}\n", TrafficTable(report).ToMarkdown());
  fmt::print("Robots:\n{}", AgentTable(report).ToMarkdown());
}

}  // namespace bdpgo::cli

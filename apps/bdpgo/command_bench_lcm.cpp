// `bdpgo bench lcm`: LCM transfer times through LcmLink (chunks, NACK repair) between two
// processes, one per role, e.g. in two network namespaces with nftables loss between them
// (bench/lcm_transport.sh). The sender stamps every message with its steady-clock time, which
// processes on one machine share across namespaces; the receiver reports the time from that
// stamp to the whole message, per size: p50, p90, max, and how many arrived.
#include <algorithm>
#include <chrono>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/net_lcm/lcm_link.hpp>

#include "cli_common.hpp"
#include "commands.hpp"

namespace bdpgo::cli {
namespace {

struct BenchLcmOptions {
  std::string role;
  std::string url = "udpm://239.255.76.67:7667?ttl=1";
  std::vector<std::size_t> sizes = {1000, 100000, 2000000};
  int messages = 20;
  double interval_s = 0.25;
  double linger_s = 5.0;  // the sender stays this long after its last message, for NACKs
  std::string csv;        // the receiver appends its rows here, each starting with `label`
  std::string label;
  CommonOptions common;
};

constexpr std::size_t kStampBytes = sizeof(double) + sizeof(std::uint64_t);
constexpr net_lcm::WireKind kDataKind = net_lcm::WireKind::kKeyframes;
constexpr net_lcm::WireKind kEndKind = net_lcm::WireKind::kHeartbeat;

std::vector<std::uint8_t> Stamped(std::size_t size, double now) {
  std::vector<std::uint8_t> bytes(std::max(size, kStampBytes), 0x5a);
  const std::uint64_t size_field = size;
  std::memcpy(bytes.data(), &now, sizeof(now));
  std::memcpy(bytes.data() + sizeof(now), &size_field, sizeof(size_field));
  return bytes;
}

Result<std::unique_ptr<net_lcm::LcmLink>> Open(const BenchLcmOptions& options, RobotId robot) {
  net_lcm::LinkOptions link;
  link.url = options.url;
  link.robot = robot;
  link.swarm_size = 2;
  link.kinds = {kDataKind, kEndKind};
  return net_lcm::LcmLink::Create(link);
}

int RunSender(const BenchLcmOptions& options) {
  Result<std::unique_ptr<net_lcm::LcmLink>> link = Open(options, 0);
  if (!link.ok()) return ReportError(link.status());
  const SteadyClock clock;
  std::this_thread::sleep_for(std::chrono::seconds(1));  // the receiver joins
  for (std::size_t size : options.sizes) {
    for (int m = 0; m < options.messages; ++m) {
      (*link)->Publish(kDataKind, 1, Stamped(size, clock.Now()));
      std::this_thread::sleep_for(std::chrono::duration<double>(options.interval_s));
    }
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(options.linger_s));
  for (int repeat = 0; repeat < 5; ++repeat) {
    (*link)->Publish(kEndKind, 1, {0});
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const net_lcm::LinkStatistics s = (*link)->statistics();
  if (options.common.json) {
    PrintJson(
        {{"role", "send"}, {"packets_sent", s.packets_sent}, {"chunks_resent", s.chunks_resent}});
  } else {
    fmt::print("sent {} packets, {} chunks again after NACKs\n", s.packets_sent, s.chunks_resent);
  }
  return kExitOk;
}

double Percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto index = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1));
  return values[index];
}

int RunReceiver(const BenchLcmOptions& options) {
  Result<std::unique_ptr<net_lcm::LcmLink>> link = Open(options, 1);
  if (!link.ok()) return ReportError(link.status());
  const SteadyClock clock;
  std::map<std::size_t, std::vector<double>> latencies;
  const double deadline = clock.Now() + 1.0 +
                          options.interval_s * options.messages * options.sizes.size() +
                          options.linger_s + 10.0;
  bool ended = false;
  while (!ended && clock.Now() < deadline) {
    for (const net_lcm::Delivery& d : (*link)->Take(std::chrono::milliseconds(20))) {
      if (d.kind == kEndKind) ended = true;
      if (d.kind != kDataKind || d.bytes.size() < kStampBytes) continue;
      double sent = 0.0;
      std::uint64_t size = 0;
      std::memcpy(&sent, d.bytes.data(), sizeof(sent));
      std::memcpy(&size, d.bytes.data() + sizeof(sent), sizeof(size));
      latencies[size].push_back(clock.Now() - sent);
    }
  }
  const net_lcm::LinkStatistics s = (*link)->statistics();
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t size : options.sizes) {
    const std::vector<double>& l = latencies[size];
    rows.push_back({{"bytes", size},
                    {"sent", options.messages},
                    {"received", l.size()},
                    {"p50_ms", 1e3 * Percentile(l, 0.5)},
                    {"p90_ms", 1e3 * Percentile(l, 0.9)},
                    {"max_ms", 1e3 * Percentile(l, 1.0)}});
  }
  if (!options.csv.empty()) {
    std::ofstream csv(options.csv, std::ios::app);
    for (const nlohmann::json& r : rows) {
      csv << fmt::format("{},{},{},{},{:.3f},{:.3f},{:.3f},{}\n",
                         options.label,
                         r["bytes"].get<std::size_t>(),
                         r["sent"].get<int>(),
                         r["received"].get<std::size_t>(),
                         r["p50_ms"].get<double>(),
                         r["p90_ms"].get<double>(),
                         r["max_ms"].get<double>(),
                         s.nacks_sent);
    }
    if (!csv) return ReportError(Status::IoError(fmt::format("{}: cannot write", options.csv)));
  }
  if (options.common.json) {
    PrintJson({{"role", "receive"},
               {"sizes", rows},
               {"nacks_sent", s.nacks_sent},
               {"messages_abandoned", s.messages_abandoned},
               {"ended", ended}});
  } else {
    for (const nlohmann::json& r : rows) {
      fmt::print("{:>8} B: {}/{} arrived, p50 {:.2f} ms, p90 {:.2f} ms, max {:.2f} ms\n",
                 r["bytes"].get<std::size_t>(),
                 r["received"].get<std::size_t>(),
                 r["sent"].get<int>(),
                 r["p50_ms"].get<double>(),
                 r["p90_ms"].get<double>(),
                 r["max_ms"].get<double>());
    }
    fmt::print("{} NACKs sent, {} messages abandoned\n", s.nacks_sent, s.messages_abandoned);
  }
  return kExitOk;
}

}  // namespace

void AddBenchLcmCommand(CLI::App* bench, int* exit_code) {
  auto options = std::make_shared<BenchLcmOptions>();
  CLI::App* command = bench->add_subcommand(
      "lcm",
      "LCM transfer times through bdpgo's link (chunks, NACKs); run a receiver and a sender\n"
      "  e.g. bench/lcm_transport.sh (two network namespaces, nftables loss)");
  command->add_option("--role", options->role, "send or receive")
      ->check(CLI::IsMember({"send", "receive"}))
      ->required();
  command->add_option("--url", options->url, "LCM URL")->capture_default_str();
  command->add_option("--sizes", options->sizes, "Message sizes in bytes")->capture_default_str();
  command->add_option("--messages", options->messages, "Messages per size")->capture_default_str();
  command->add_option("--interval", options->interval_s, "Seconds between messages")
      ->capture_default_str();
  command->add_option("--csv", options->csv, "Receiver: append one row per size to this file");
  command->add_option("--label", options->label, "Receiver: the first column of its rows");
  AddCommonOptions(command, &options->common);
  command->callback([options, exit_code] {
    *exit_code = options->role == "send" ? RunSender(*options) : RunReceiver(*options);
  });
}

}  // namespace bdpgo::cli

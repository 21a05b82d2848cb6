// The intruder of the swarm end-to-end test: a process on the swarm's multicast group without
// the swarm key. It records the swarm's packets for a while, then sends forged messages (unsigned,
// and signed with a key of its own) that would change every agent's state if taken: keyframes
// that no robot made and a partition of an epoch far beyond any real one. Then it sends every
// recorded packet again. It writes what it sent as JSON for the checker.
//   swarm_intruder URL ROBOTS LISTEN_SECONDS OUT.json      (2D swarms)
#include <atomic>
#include <chrono>
#include <fstream>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>

#include <bdpgo/net_lcm/lcm_link.hpp>

namespace bdpgo {
namespace {

constexpr std::uint64_t kForgedEpoch = 1000000000;
constexpr SequenceId kForgedSequence = 100000;
constexpr int kForgeries = 20;

struct Recorded {
  std::string channel;
  std::vector<std::uint8_t> bytes;
};

std::vector<Recorded> Record(const std::string& url, double seconds) {
  lcm::LCM lcm(url);
  std::vector<Recorded> packets;
  lcm.subscribeFunction(
      "BDPGO_.*",
      +[](const lcm::ReceiveBuffer* buffer,
          const std::string& channel,
          std::vector<Recorded>* out) {
        const auto* bytes = static_cast<const std::uint8_t*>(buffer->data);
        if (out->size() < 5000)
          out->push_back({channel, std::vector<std::uint8_t>(bytes, bytes + buffer->data_size)});
      },
      &packets);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) lcm.handleTimeout(10);
  for (const Recorded& p : packets) {
    lcm.publish(p.channel, p.bytes.data(), static_cast<unsigned>(p.bytes.size()));
    std::this_thread::sleep_for(std::chrono::microseconds(200));  // do not flood the receivers
  }
  return packets;
}

// Forged messages as robot `as` (2D).
std::size_t Forge(net_lcm::LcmLink& link, RobotId as, RobotId victim) {
  std::size_t sent = 0;
  for (int i = 0; i < kForgeries; ++i) {
    swarm::KeyframeBatch<2> batch;
    swarm::KeyframeRecord<2> record;
    record.id = KeyframeId(victim, kForgedSequence + static_cast<SequenceId>(i));
    record.part = as;
    batch.keyframes.push_back(record);
    link.Publish(net_lcm::WireKind::kKeyframes,
                 swarm::kBroadcast,
                 net_lcm::EncodePayload<2>(swarm::Payload<2>(batch)));
    swarm::PartitionUpdate update;
    update.stamp = {kForgedEpoch, as};
    update.members = {as};
    link.Publish(net_lcm::WireKind::kPartition,
                 swarm::kBroadcast,
                 net_lcm::EncodePayload<2>(swarm::Payload<2>(update)));
    sent += 2;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return sent;
}

int Run(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: swarm_intruder URL ROBOTS LISTEN_SECONDS OUT.json\n";
    return 2;
  }
  const std::string url = argv[1];
  const auto robots = static_cast<std::size_t>(std::stoul(argv[2]));
  const double listen = std::stod(argv[3]);
  net_lcm::LinkOptions unsigned_options;
  unsigned_options.url = url;
  unsigned_options.robot = 0;
  unsigned_options.swarm_size = robots;
  unsigned_options.kinds = {net_lcm::WireKind::kNack};
  net_lcm::LinkOptions signed_options = unsigned_options;
  signed_options.robot = 1;
  const std::vector<std::uint8_t> guess(32, 0x42);
  signed_options.key = *net_lcm::SwarmKey::FromSecret(guess);
  auto unsigned_link = net_lcm::LcmLink::Create(unsigned_options);
  auto signed_link = net_lcm::LcmLink::Create(signed_options);
  if (!unsigned_link.ok() || !signed_link.ok()) {
    std::cerr << "swarm_intruder: cannot open " << url << "\n";
    return 1;
  }
  const std::size_t replayed = Record(url, listen).size();
  const std::size_t forged_unsigned = Forge(**unsigned_link, 0, 1);
  const std::size_t forged_wrong_key = Forge(**signed_link, 1, 2);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const nlohmann::json report = {{"replayed", replayed},
                                 {"forged_unsigned", forged_unsigned},
                                 {"forged_wrong_key", forged_wrong_key},
                                 {"forged_epoch", kForgedEpoch},
                                 {"forged_sequence_from", kForgedSequence}};
  std::ofstream(argv[4]) << report.dump(2) << '\n';
  std::cout << report.dump() << '\n';
  return 0;
}

}  // namespace
}  // namespace bdpgo

int main(int argc, char** argv) { return bdpgo::Run(argc, argv); }

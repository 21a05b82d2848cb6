#include "link_options.hpp"

namespace bdpgo::cli {

void AddLinkOptions(CLI::App* command, LinkCliOptions* options) {
  command->add_option("--url", options->url, "LCM URL of the swarm's multicast group")
      ->capture_default_str();
  command->add_option("--port", options->port, "UDP port of the group, replacing the URL's");
  command->add_option("--ttl",
                      options->ttl,
                      "Multicast ttl, replacing the URL's (0: this host only; 1: one subnet)");
  command->add_option("--swarm-key",
                      options->swarm_key,
                      "File with the swarm's shared secret: every packet is signed and checked");
  command->add_option("--channel-prefix", options->channel_prefix, "Prefix of the LCM channels")
      ->capture_default_str();
}

Result<net_lcm::LinkOptions> MakeLinkOptions(const LinkCliOptions& options,
                                             RobotId robot,
                                             std::size_t swarm_size,
                                             std::uint8_t role) {
  Result<std::string> url = net_lcm::WithPortAndTtl(options.url, options.port, options.ttl);
  if (!url.ok()) return url.status();
  net_lcm::LinkOptions link;
  link.url = *url;
  link.robot = robot;
  link.role = role;
  link.swarm_size = swarm_size;
  link.channel_prefix = options.channel_prefix;
  if (!options.swarm_key.empty()) {
    Result<net_lcm::SwarmKey> key = net_lcm::SwarmKey::Load(options.swarm_key);
    if (!key.ok()) return key.status();
    link.key = *key;
  }
  BDPGO_RETURN_IF_ERROR(link.Validate());
  return link;
}

}  // namespace bdpgo::cli

// The LCM options of the processes that join a swarm's group (`bdpgo agent`, `bdpgo replay`):
// --url, --port, --ttl, --swarm-key and --channel-prefix, and the link options they make.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include <bdpgo/net_lcm/lcm_link.hpp>

namespace bdpgo::cli {

struct LinkCliOptions {
  std::string url = "udpm://239.255.76.67:7667?ttl=1";
  std::string swarm_key;  // a file; empty: an open swarm
  std::string channel_prefix = "BDPGO_";
  int port = 0;  // replaces the URL's port
  int ttl = -1;  // replaces the URL's ttl
};

void AddLinkOptions(CLI::App* command, LinkCliOptions* options);

// The options of `robot`'s link in `role`, with the key loaded; errors name the option.
Result<net_lcm::LinkOptions> MakeLinkOptions(const LinkCliOptions& options,
                                             RobotId robot,
                                             std::size_t swarm_size,
                                             std::uint8_t role);

}  // namespace bdpgo::cli

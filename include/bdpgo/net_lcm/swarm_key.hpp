// The shared secret of a swarm. With a key, every packet carries an HMAC-SHA-256 (libsodium)
// over its encoded bytes, so a receiver drops what was forged or altered; the packet's sequence
// number, inside the MAC, lets ReplayWindow drop what was recorded and sent again.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>

#include <bdpgo/core/status.hpp>

namespace bdpgo::net_lcm {

inline constexpr std::size_t kMacBytes = 32;
using Mac = std::array<std::uint8_t, kMacBytes>;

class SwarmKey {
 public:
  // The key is the SHA-256 of the file's bytes, so any file of at least 16 random bytes works,
  // e.g. `head -c 32 /dev/urandom > swarm.key`.
  static Result<SwarmKey> Load(const std::filesystem::path& path);
  // For tests: the key of these secret bytes (at least 16).
  static Result<SwarmKey> FromSecret(std::span<const std::uint8_t> secret);

  [[nodiscard]] Mac Sign(std::span<const std::uint8_t> bytes) const;
  [[nodiscard]] bool Verify(std::span<const std::uint8_t> bytes,
                            std::span<const std::uint8_t> mac) const;

 private:
  SwarmKey() = default;
  std::array<std::uint8_t, 32> key_{};
};

}  // namespace bdpgo::net_lcm

#include <fstream>
#include <iterator>
#include <sodium.h>
#include <vector>

#include <fmt/format.h>

#include <bdpgo/net_lcm/swarm_key.hpp>

namespace bdpgo::net_lcm {
namespace {

constexpr std::size_t kMinSecretBytes = 16;

Status InitializeSodium() {
  // sodium_init is thread-safe and returns 1 once it ran before.
  if (sodium_init() < 0) return Status::Internal("libsodium could not be initialized");
  return Status::Ok();
}

}  // namespace

Result<SwarmKey> SwarmKey::FromSecret(std::span<const std::uint8_t> secret) {
  BDPGO_RETURN_IF_ERROR(InitializeSodium());
  if (secret.size() < kMinSecretBytes) {
    return Status::InvalidArgument(
        fmt::format("a swarm key needs at least {} bytes of secret, this one has {}; make one with "
                    "`head -c 32 /dev/urandom > swarm.key`",
                    kMinSecretBytes,
                    secret.size()));
  }
  SwarmKey key;
  crypto_hash_sha256(key.key_.data(), secret.data(), secret.size());
  return key;
}

Result<SwarmKey> SwarmKey::Load(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError(fmt::format("{}: cannot read the swarm key", path.string()));
  const std::vector<std::uint8_t> secret((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  Result<SwarmKey> key = FromSecret(secret);
  if (!key.ok())
    return Status::InvalidArgument(fmt::format("{}: {}", path.string(), key.status().message()));
  return key;
}

Mac SwarmKey::Sign(std::span<const std::uint8_t> bytes) const {
  Mac mac{};
  crypto_auth_hmacsha256(mac.data(), bytes.data(), bytes.size(), key_.data());
  return mac;
}

bool SwarmKey::Verify(std::span<const std::uint8_t> bytes,
                      std::span<const std::uint8_t> mac) const {
  if (mac.size() != kMacBytes) return false;
  return crypto_auth_hmacsha256_verify(mac.data(), bytes.data(), bytes.size(), key_.data()) == 0;
}

}  // namespace bdpgo::net_lcm

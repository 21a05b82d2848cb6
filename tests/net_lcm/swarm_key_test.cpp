#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <bdpgo/net_lcm/swarm_key.hpp>

#include "testing/testing.hpp"

namespace bdpgo::net_lcm {
namespace {

std::vector<std::uint8_t> Bytes(const std::string& text) { return {text.begin(), text.end()}; }

TEST(SwarmKeyTest, AMacVerifiesOnlyTheSameBytesUnderTheSameKey) {
  const SwarmKey key = testing::ValueOrDie(SwarmKey::FromSecret(Bytes("0123456789abcdef-one")));
  const SwarmKey other = testing::ValueOrDie(SwarmKey::FromSecret(Bytes("0123456789abcdef-two")));
  std::vector<std::uint8_t> message = Bytes("keyframe 3 of robot 2");
  const Mac mac = key.Sign(message);
  EXPECT_TRUE(key.Verify(message, mac));
  EXPECT_FALSE(other.Verify(message, mac));
  message[4] ^= 1;
  EXPECT_FALSE(key.Verify(message, mac));
  EXPECT_FALSE(key.Verify(message, std::span(mac.data(), 16)));
}

TEST(SwarmKeyTest, ShortSecretsAndMissingFilesAreNamed) {
  Result<SwarmKey> short_key = SwarmKey::FromSecret(Bytes("short"));
  ASSERT_FALSE(short_key.ok());
  EXPECT_NE(short_key.status().message().find("at least 16 bytes"), std::string::npos);
  Result<SwarmKey> missing = SwarmKey::Load("/nonexistent/swarm.key");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("/nonexistent/swarm.key"), std::string::npos);
}

TEST(SwarmKeyTest, TheKeyOfAFileIsTheKeyOfItsBytes) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "bdpgo_swarm_key_test.key";
  std::ofstream(path, std::ios::binary) << "a secret of thirty-two bytes....";
  const SwarmKey loaded = testing::ValueOrDie(SwarmKey::Load(path));
  const SwarmKey direct =
      testing::ValueOrDie(SwarmKey::FromSecret(Bytes("a secret of thirty-two bytes....")));
  const std::vector<std::uint8_t> message = Bytes("heartbeat");
  EXPECT_TRUE(direct.Verify(message, loaded.Sign(message)));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace bdpgo::net_lcm

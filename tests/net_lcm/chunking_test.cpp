#include <algorithm>
#include <numeric>

#include <gtest/gtest.h>

#include <bdpgo/core/rng.hpp>
#include <bdpgo/net_lcm/chunking.hpp>

namespace bdpgo::net_lcm {
namespace {

std::vector<std::uint8_t> Message(std::size_t size) {
  std::vector<std::uint8_t> bytes(size);
  for (std::size_t i = 0; i < size; ++i) bytes[i] = static_cast<std::uint8_t>(i * 31 + 7);
  return bytes;
}

Chunk ChunkOf(const std::vector<std::span<const std::uint8_t>>& chunks,
              std::uint32_t i,
              std::size_t size) {
  return Chunk{
      i, static_cast<std::uint32_t>(chunks.size()), static_cast<std::uint32_t>(size), chunks[i]};
}

TEST(ChunkingTest, SplitCoversTheMessageInOrder) {
  const auto message = Message(2600);
  const auto chunks = SplitIntoChunks(message, 1300);
  ASSERT_EQ(chunks.size(), 2u);
  EXPECT_EQ(SplitIntoChunks(message, 1000).size(), 3u);
  EXPECT_EQ(SplitIntoChunks(message, 1000).back().size(), 600u);
  EXPECT_EQ(SplitIntoChunks({}, 1300).size(), 1u);
}

TEST(ChunkingTest, ChunksInAnyOrderWithRepeatsGiveTheMessageOnce) {
  const auto message = Message(100000);
  const auto chunks = SplitIntoChunks(message, 1300);
  std::vector<std::uint32_t> order(chunks.size());
  std::iota(order.begin(), order.end(), 0u);
  Rng rng(3);
  for (std::size_t i = order.size() - 1; i > 0; --i)
    std::swap(order[i], order[rng.UniformIndex(i + 1)]);
  order.insert(order.begin() + 10, order[3]);  // a repeat
  Reassembler reassembler{ReassemblyOptions{}};
  const MessageKey key{2, 0, 5, 9};
  int completions = 0;
  for (std::uint32_t i : order) {
    auto got = reassembler.Add(key, ChunkOf(chunks, i, message.size()), 0.0);
    ASSERT_TRUE(got.ok()) << got.status().ToString();
    if (got->has_value()) {
      ++completions;
      EXPECT_EQ(**got, message);
    }
  }
  EXPECT_EQ(completions, 1);
  EXPECT_EQ(reassembler.statistics().duplicates, 1u);
  // A late repeat of a completed message starts nothing.
  auto late = reassembler.Add(key, ChunkOf(chunks, 0, message.size()), 1.0);
  ASSERT_TRUE(late.ok());
  EXPECT_FALSE(late->has_value());
  EXPECT_EQ(reassembler.pending_messages(), 0u);
}

TEST(ChunkingTest, ARepeatOfAChunkHeldIsADuplicateEvenWhenOneIsMissing) {
  // NACK answers are multicast: a robot gets again chunks it holds, close to the end too.
  const auto message = Message(3900);
  const auto chunks = SplitIntoChunks(message, 1300);
  Reassembler reassembler{ReassemblyOptions{}};
  const MessageKey key{1, 0, 5, 9};
  ASSERT_TRUE(reassembler.Add(key, ChunkOf(chunks, 0, message.size()), 0.0).ok());
  ASSERT_TRUE(reassembler.Add(key, ChunkOf(chunks, 1, message.size()), 0.0).ok());
  auto repeat = reassembler.Add(key, ChunkOf(chunks, 1, message.size()), 0.1);
  ASSERT_TRUE(repeat.ok()) << repeat.status().ToString();
  auto last = reassembler.Add(key, ChunkOf(chunks, 2, message.size()), 0.2);
  ASSERT_TRUE(last.ok());
  ASSERT_TRUE(last->has_value());
  EXPECT_EQ(**last, message);
  EXPECT_EQ(reassembler.statistics().rejected, 0u);
}

TEST(ChunkingTest, MissingChunksAreAskedForAfterTheDelayThenGivenUp) {
  const auto message = Message(13000);
  const auto chunks = SplitIntoChunks(message, 1300);  // 10 chunks
  ReassemblyOptions options;
  options.nack_delay_s = 0.1;
  options.give_up_s = 1.0;
  Reassembler reassembler(options);
  const MessageKey key{1, 0, 5, 9};
  for (std::uint32_t i : {0u, 1u, 2u, 4u, 5u, 6u, 7u, 8u}) {
    ASSERT_TRUE(reassembler.Add(key, ChunkOf(chunks, i, message.size()), 0.0).ok());
  }
  EXPECT_TRUE(reassembler.DueNacks(0.05).empty());
  const std::vector<Nack> nacks = reassembler.DueNacks(0.15);
  ASSERT_EQ(nacks.size(), 1u);
  EXPECT_EQ(nacks[0].origin, 1u);
  EXPECT_EQ(nacks[0].message_id, 9u);
  EXPECT_EQ(nacks[0].missing, (std::vector<std::uint32_t>{3, 9}));
  EXPECT_TRUE(reassembler.DueNacks(0.2).empty());  // waits a delay for the answer
  auto got = reassembler.Add(key, ChunkOf(chunks, 3, message.size()), 0.3);
  ASSERT_TRUE(got.ok());
  EXPECT_FALSE(got->has_value());
  EXPECT_EQ(reassembler.DueNacks(0.45)[0].missing, (std::vector<std::uint32_t>{9}));
  EXPECT_TRUE(reassembler.DueNacks(1.2).empty());
  EXPECT_EQ(reassembler.statistics().abandoned, 1u);
  EXPECT_EQ(reassembler.pending_messages(), 0u);
}

TEST(ChunkingTest, WithTheLastChunkInTheGapsAreAskedForAtOnce) {
  const auto message = Message(6500);
  const auto chunks = SplitIntoChunks(message, 1300);  // 5 chunks
  Reassembler reassembler{ReassemblyOptions{}};
  const MessageKey key{1, 0, 5, 9};
  for (std::uint32_t i : {0u, 2u, 4u}) {
    ASSERT_TRUE(reassembler.Add(key, ChunkOf(chunks, i, message.size()), 0.0).ok());
  }
  const std::vector<Nack> nacks = reassembler.DueNacks(0.001);
  ASSERT_EQ(nacks.size(), 1u);
  EXPECT_EQ(nacks[0].missing, (std::vector<std::uint32_t>{1, 3}));
  EXPECT_TRUE(reassembler.DueNacks(0.05).empty());  // then the answer gets its delay
  ASSERT_TRUE(reassembler.Add(key, ChunkOf(chunks, 3, message.size()), 0.06).ok());
  // Chunk 3 was the last asked for, and 1 is still missing: lost again.
  const std::vector<Nack> again = reassembler.DueNacks(0.061);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].missing, (std::vector<std::uint32_t>{1}));
}

TEST(ChunkingTest, InconsistentChunksAndOversizedMessagesAreRejected) {
  const auto message = Message(5000);
  const auto chunks = SplitIntoChunks(message, 1300);
  ReassemblyOptions options;
  options.max_message_bytes = 4000;
  options.max_pending_bytes = 8000;
  Reassembler reassembler(options);
  EXPECT_FALSE(reassembler.Add({1, 0, 1, 1}, ChunkOf(chunks, 0, message.size()), 0.0).ok());
  Chunk bad_index{5, 4, 3000, chunks[0]};
  EXPECT_FALSE(reassembler.Add({1, 0, 1, 2}, bad_index, 0.0).ok());
  const auto small = Message(3000);
  const auto parts = SplitIntoChunks(small, 1300);
  ASSERT_TRUE(reassembler.Add({1, 0, 1, 3}, ChunkOf(parts, 0, small.size()), 0.0).ok());
  Chunk other_count{1, 5, 3000, parts[1]};
  EXPECT_FALSE(reassembler.Add({1, 0, 1, 3}, other_count, 0.0).ok());
  // Pending memory is bounded: a third unfinished 3000-byte message does not fit in 8000.
  ASSERT_TRUE(reassembler.Add({1, 0, 1, 4}, ChunkOf(parts, 0, small.size()), 0.0).ok());
  EXPECT_FALSE(reassembler.Add({1, 0, 1, 5}, ChunkOf(parts, 0, small.size()), 0.0).ok());
  // A claim of a million chunks for a megabyte would allocate a million buffers: refused.
  Chunk many{0, 1000000, 1000000, parts[0]};
  EXPECT_FALSE(reassembler.Add({1, 0, 1, 6}, many, 0.0).ok());
  EXPECT_EQ(reassembler.statistics().rejected, 5u);
}

TEST(ChunkingTest, OutboxKeepsRecentMessagesWithinItsBytes) {
  Outbox outbox(1.0, 2500);
  outbox.Keep(1, {WireKind::kKeyframes, 3, Message(1000), 0.0});
  outbox.Keep(2, {WireKind::kKeyframes, 3, Message(1000), 0.5});
  ASSERT_NE(outbox.Find(1), nullptr);
  EXPECT_EQ(outbox.Find(1)->target, 3u);
  outbox.Keep(3, {WireKind::kPartition, 3, Message(1000), 0.6});  // 3000 bytes: the oldest goes
  EXPECT_EQ(outbox.Find(1), nullptr);
  EXPECT_NE(outbox.Find(2), nullptr);
  outbox.Expire(1.55);
  EXPECT_EQ(outbox.Find(2), nullptr);
  EXPECT_NE(outbox.Find(3), nullptr);
}

}  // namespace
}  // namespace bdpgo::net_lcm

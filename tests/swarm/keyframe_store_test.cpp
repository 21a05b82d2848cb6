#include <gtest/gtest.h>

#include <bdpgo/swarm/keyframe_store.hpp>

namespace bdpgo::swarm {
namespace {

KeyframeRecord<2> Record(RobotId robot,
                         SequenceId sequence,
                         RobotId part = 0,
                         PartitionStamp stamp = {}) {
  KeyframeRecord<2> record;
  record.id = KeyframeId(robot, sequence);
  record.part = part;
  record.stamp = stamp;
  if (sequence > 0) {
    record.edges.push_back({KeyframeId(robot, sequence - 1),
                            record.id,
                            Pose<2>::Identity(),
                            Information<2>::Identity()});
  }
  return record;
}

TEST(VersionVectorTest, DiffListsWhatTheOtherHoldsBeyondMine) {
  const std::vector<std::uint64_t> mine{5, 0, 7};
  const std::vector<std::uint64_t> theirs{3, 4, 9};
  const MissingKeyframes missing = Diff(mine, theirs);
  EXPECT_EQ(missing.from, (std::vector<std::uint64_t>{5, 0, 7}));
  EXPECT_EQ(missing.to, (std::vector<std::uint64_t>{5, 4, 9}));
  EXPECT_FALSE(missing.empty());
  EXPECT_TRUE(Diff(theirs, std::vector<std::uint64_t>{0, 0, 0}).empty());
}

TEST(KeyframeStoreTest, TheVersionVectorCountsKeyframesWithoutAGap) {
  KeyframeStore<2> store(2);
  EXPECT_TRUE(store.Add(Record(1, 0)));
  EXPECT_TRUE(store.Add(Record(1, 2)));  // out of order: 1 is missing
  EXPECT_EQ(store.known(), (std::vector<std::uint64_t>{0, 1}));
  EXPECT_FALSE(store.Add(Record(1, 2)));  // a repeat changes nothing
  EXPECT_TRUE(store.Add(Record(1, 1)));
  EXPECT_EQ(store.known(), (std::vector<std::uint64_t>{0, 3}));
  // What a peer that holds robot 1's first keyframe only is sent back.
  const MissingKeyframes missing = Diff(std::vector<std::uint64_t>{0, 1}, store.known());
  EXPECT_EQ(store.Select(missing, 10), (std::vector<KeyframeId>{{1, 1}, {1, 2}}));
  EXPECT_EQ(store.Select(missing, 1), (std::vector<KeyframeId>{{1, 1}}));
}

TEST(KeyframeStoreTest, ANewerPartitionWinsAndReachesKeyframesThatArriveLater) {
  KeyframeStore<2> store(3);
  store.Add(Record(0, 0, 0, {1, 0}));
  PartitionUpdate update{{2, 1}, {1, 2}, {KeyframeId(0, 0), KeyframeId(0, 1)}, {2, 1}};
  store.ApplyPartition(update);
  EXPECT_EQ(store.PartOf(KeyframeId(0, 0)), 2u);
  store.Add(Record(0, 1, 0, {1, 0}));  // its sender placed it under an older partition
  EXPECT_EQ(store.PartOf(KeyframeId(0, 1)), 1u);
  // An older partition does not undo a newer one.
  store.ApplyPartition(PartitionUpdate{{1, 0}, {0}, {KeyframeId(0, 0)}, {0}});
  EXPECT_EQ(store.PartOf(KeyframeId(0, 0)), 2u);
  EXPECT_EQ(store.part_sizes(), (std::vector<std::size_t>{0, 1, 1}));
}

TEST(KeyframeStoreTest, SessionGraphsAreTheSameWhateverTheArrivalOrder) {
  KeyframeStore<2> a(2);
  KeyframeStore<2> b(2);
  for (SequenceId s = 0; s < 4; ++s) a.Add(Record(0, s, 0));
  for (SequenceId s = 0; s < 3; ++s) a.Add(Record(1, s, 1));
  for (SequenceId s = 3; s-- > 0;) b.Add(Record(1, s, 1));
  for (SequenceId s = 4; s-- > 0;) b.Add(Record(0, s, 0));
  const std::vector<std::uint64_t> snapshot{3, 2};
  const auto ga = a.BuildSession(snapshot, {0, 1});
  const auto gb = b.BuildSession(snapshot, {0, 1});
  ASSERT_TRUE(ga && gb);
  EXPECT_EQ(ga->graph.num_vertices(), 5u);
  EXPECT_EQ(ga->graph.num_edges(), 3u);  // edges to keyframes beyond the snapshot are left out
  EXPECT_EQ(ga->ownership_digest, gb->ownership_digest);
  EXPECT_EQ(ga->owner, gb->owner);
  // A snapshot beyond what is held cannot be built.
  EXPECT_FALSE(a.BuildSession(std::vector<std::uint64_t>{5, 0}, {0, 1}));
}

TEST(KeyframeStoreTest, PartsOfRobotsOutOfReachGoToANeighboursPart) {
  KeyframeStore<2> store(3);
  for (SequenceId s = 0; s < 3; ++s) store.Add(Record(0, s, s == 1 ? 2 : 1));
  const auto session = store.BuildSession(std::vector<std::uint64_t>{3, 0, 0}, {0, 1});
  ASSERT_TRUE(session);
  EXPECT_EQ(session->owner, (std::vector<RobotId>{1, 1, 1}));
}

}  // namespace
}  // namespace bdpgo::swarm

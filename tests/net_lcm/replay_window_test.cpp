#include <gtest/gtest.h>

#include <bdpgo/net_lcm/replay_window.hpp>

namespace bdpgo::net_lcm {
namespace {

TEST(ReplayWindowTest, EachPacketIsFreshOnceEvenOutOfOrder) {
  ReplayWindow window;
  EXPECT_EQ(window.Accept(1, 0, 10, 5), Freshness::kFresh);
  EXPECT_EQ(window.Accept(1, 0, 10, 7), Freshness::kFresh);
  EXPECT_EQ(window.Accept(1, 0, 10, 6), Freshness::kFresh);  // late, inside the window
  EXPECT_EQ(window.Accept(1, 0, 10, 6), Freshness::kReplayed);
  EXPECT_EQ(window.Accept(1, 0, 10, 7), Freshness::kReplayed);
  EXPECT_EQ(window.Accept(1, 0, 10, 5), Freshness::kReplayed);
}

TEST(ReplayWindowTest, PacketsBelowTheWindowAreRefused) {
  ReplayWindow window;
  EXPECT_EQ(window.Accept(1, 0, 10, 1), Freshness::kFresh);
  EXPECT_EQ(window.Accept(1, 0, 10, 2 + ReplayWindow::kWindow), Freshness::kFresh);
  EXPECT_EQ(window.Accept(1, 0, 10, 2), Freshness::kReplayed);  // never seen, but too old
  EXPECT_EQ(window.Accept(1, 0, 10, 3), Freshness::kFresh);
}

TEST(ReplayWindowTest, ARestartIsANewIncarnationAndTheOldOneIsRefused) {
  ReplayWindow window;
  EXPECT_EQ(window.Accept(2, 0, 10, 500), Freshness::kFresh);
  EXPECT_EQ(window.Accept(2, 0, 20, 1), Freshness::kFresh);  // restarted: numbering anew
  EXPECT_EQ(window.Accept(2, 0, 10, 501), Freshness::kOldIncarnation);
  EXPECT_EQ(window.Accept(2, 0, 20, 2), Freshness::kFresh);
}

TEST(ReplayWindowTest, SendersAndRolesHaveTheirOwnNumbering) {
  ReplayWindow window;
  EXPECT_EQ(window.Accept(1, 0, 10, 1), Freshness::kFresh);
  EXPECT_EQ(window.Accept(2, 0, 10, 1), Freshness::kFresh);
  EXPECT_EQ(window.Accept(1, 1, 10, 1), Freshness::kFresh);  // robot 1's front end
  EXPECT_EQ(window.Accept(1, 1, 10, 1), Freshness::kReplayed);
}

}  // namespace
}  // namespace bdpgo::net_lcm

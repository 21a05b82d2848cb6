#include <gtest/gtest.h>

#include <bdpgo/core/clock.hpp>
#include <bdpgo/core/status.hpp>

namespace bdpgo {
namespace {

Status FailIfNegative(int x) {
  if (x < 0) return Status::InvalidArgument("negative");
  return Status::Ok();
}

Status Chain(int x) {
  BDPGO_RETURN_IF_ERROR(FailIfNegative(x));
  return Status::NotFound("reached the end");
}

TEST(StatusTest, OkAndErrors) {
  EXPECT_TRUE(Status::Ok().ok());
  const Status error = Status::ParseError("a.g2o:3: bad");
  EXPECT_FALSE(error.ok());
  EXPECT_EQ(error.code(), StatusCode::kParseError);
  EXPECT_EQ(error.ToString(), "parse error: a.g2o:3: bad");
}

TEST(StatusTest, ReturnIfErrorPropagatesTheFirstError) {
  EXPECT_EQ(Chain(-1).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(Chain(1).code(), StatusCode::kNotFound);
}

TEST(ResultTest, HoldsAValueOrAnError) {
  Result<int> value = 7;
  ASSERT_TRUE(value.ok());
  EXPECT_EQ(*value, 7);
  EXPECT_TRUE(value.status().ok());
  Result<int> error = Status::IoError("disk");
  EXPECT_FALSE(error.ok());
  EXPECT_EQ(error.status().message(), "disk");
}

TEST(ResultDeathTest, ValueOfAnErrorIsAProgrammerError) {
  Result<int> error = Status::IoError("disk");
  EXPECT_DEATH({ [[maybe_unused]] int v = *error; }, "value\\(\\) of a failed Result");
}

TEST(ManualClockTest, MovesOnlyForward) {
  ManualClock clock(1.0);
  clock.Advance(0.5);
  EXPECT_DOUBLE_EQ(clock.Now(), 1.5);
  clock.AdvanceTo(3.0);
  EXPECT_DOUBLE_EQ(clock.Now(), 3.0);
  EXPECT_DEATH(clock.AdvanceTo(2.0), "never runs backwards");
}

TEST(SteadyClockTest, NeverDecreases) {
  SteadyClock clock;
  const double a = clock.Now();
  EXPECT_GE(clock.Now(), a);
}

}  // namespace
}  // namespace bdpgo

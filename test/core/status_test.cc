// StatusOr's checked accessor.
#include "core/status.h"

#include <gtest/gtest.h>

#include <string>

namespace tebvs {
namespace {

TEST(StatusOr, ValueOfAnErrorAbortsWithTheMessage) {
  StatusOr<int> bad = InvalidArgumentError("/robot/max_vel_x: must be > 0");
  EXPECT_DEATH((void)bad.value(),
               "StatusOr::value\\(\\) on an error: INVALID_ARGUMENT: "
               "/robot/max_vel_x: must be > 0");
  EXPECT_DEATH((void)std::move(bad).value(), "StatusOr::value");
}

TEST(StatusOr, ValueOfAValue) {
  StatusOr<std::string> good = std::string("band");
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(good.value(), "band");
  EXPECT_EQ(*good, "band");
  EXPECT_EQ(good->size(), 4u);
}

}  // namespace
}  // namespace tebvs

#include "core/trajectory.h"

#include <gtest/gtest.h>

#include "test/hand_band.h"

namespace tebvs {
namespace {

using tebvs_test::HandBand;

TEST(MakeTrajectory, TimeStampsAndSegmentVelocities) {
  Problem p;
  p.goal.v = 0.1;
  const auto t = MakeTrajectory(HandBand(), p);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[1].t, 1.0);
  EXPECT_NEAR(t[0].v, 0.6, 1e-12);
  EXPECT_NEAR(t[1].omega, 0.5, 1e-12);
  EXPECT_EQ(t[2].v, 0.1);  // goal velocity
}

}  // namespace
}  // namespace tebvs

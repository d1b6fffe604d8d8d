#include "core/trajectory.h"

#include <gtest/gtest.h>

namespace tebvs {
namespace {

// A hand-made band: 0.6 m in 1 s (0.6 m/s), then 0.2 m in 1 s turning 0.5 rad.
Band HandBand() {
  Band b;
  b.poses() = {Pose2(0, 0, 0), Pose2(0.6, 0, 0), Pose2(0.8, 0, 0.5)};
  b.dts() = {1.0, 1.0};
  return b;
}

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

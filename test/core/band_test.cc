#include "core/band.h"

#include <gtest/gtest.h>

namespace tebvs {
namespace {

BandInitOptions Opts() {
  BandInitOptions o;
  o.max_vel_x = 0.5;
  o.max_vel_theta = 1.0;
  o.dt_ref = 0.3;
  o.min_samples = 3;
  return o;
}

TEST(Band, StraightLineSpacingHeadingsAndDt) {
  Band band;
  band.InitStraight(Pose2(0, 0, 0), Pose2(3, 0, 0), Opts());
  // 3 m in steps of max_vel_x * dt_ref = 0.15 m: 20 intervals of 0.3 s.
  ASSERT_EQ(band.num_poses(), 21);
  for (int i = 0; i < band.num_poses(); ++i) {
    EXPECT_NEAR(band.pose(i).x(), 0.15 * i, 1e-12);
    EXPECT_EQ(band.pose(i).theta(), 0.0);
  }
  for (double dt : band.dts()) EXPECT_NEAR(dt, 0.3, 1e-12);
  EXPECT_NEAR(band.Duration(), 6.0, 1e-12);
  EXPECT_NEAR(band.TimeStamps().back(), 6.0, 1e-12);
}

TEST(Band, RotatesInPlaceWhenTheHeadingDiffers) {
  // The paper's case: facing -x, goal 7 m along +x facing +x.
  Band band;
  band.InitStraight(Pose2(2, 5, kPi), Pose2(9, 5, 0), Opts());
  // First the rotation: poses at the start position, turning by at most
  // max_vel_theta * dt_ref = 0.3 rad each: ceil(pi / 0.3) = 11 steps.
  for (int i = 1; i <= 11; ++i) {
    EXPECT_EQ(band.pose(i).x(), 2.0);
    EXPECT_EQ(band.pose(i).y(), 5.0);
    EXPECT_NEAR(band.dt(i - 1), kPi / 11 / 1.0, 1e-12);
  }
  EXPECT_NEAR(NormalizeAngle(band.pose(11).theta()), 0.0, 1e-12);
  EXPECT_EQ(band.pose(band.num_poses() - 1).x(), 9.0);
  EXPECT_EQ(band.pose(band.num_poses() - 1).theta(), 0.0);
  EXPECT_EQ(band.num_poses(), 1 + 11 + 47);  // 7 m / 0.15 m = 46.7 -> 47 steps
}

TEST(Band, LateralGoalTurnsDrivesAndTurnsBack) {
  Band band;
  band.InitStraight(Pose2(0, 0, 0), Pose2(0, 1, 0), Opts());
  EXPECT_NEAR(band.pose(1).theta(), kPi / 12,
              1e-12);  // towards +y: pi/2 in 6 steps
  EXPECT_NEAR(band.pose(6).theta(), kPi / 2, 1e-12);
  EXPECT_EQ(band.pose(band.num_poses() - 1).theta(), 0.0);
  EXPECT_NEAR(band.pose(band.num_poses() - 2).y(), 1.0,
              1e-12);  // rotating back at the goal
}

TEST(Band, CarLikeAndOmniDoNotRotateInPlace) {
  BandInitOptions o = Opts();
  o.rotate_in_place = false;
  o.interpolate_heading = true;
  Band band;
  band.InitStraight(Pose2(0, 0, 0), Pose2(3, 0, 1.0), o);
  EXPECT_EQ(band.num_poses(), 21);
  EXPECT_NEAR(band.pose(10).theta(), 0.5, 1e-12);
  EXPECT_EQ(band.pose(20).theta(), 1.0);
}

TEST(Band, MinSamplesForShortProblems) {
  BandInitOptions o = Opts();
  o.min_samples = 7;
  Band band;
  band.InitStraight(Pose2(0, 0, 0), Pose2(0.05, 0, 0), o);
  EXPECT_EQ(band.num_poses(), 7);
  EXPECT_EQ(band.pose(6).x(), 0.05);
  band.InitStraight(Pose2(1, 1, 0), Pose2(1, 1, 0), o);  // start equals goal
  EXPECT_EQ(band.num_poses(), 7);
  for (double dt : band.dts()) EXPECT_GT(dt, 0.0);
}

TEST(Band, AlongPathUsesPathPointsWithPathHeadings) {
  Band band;
  BandInitOptions o = Opts();
  band.InitAlongPath(Pose2(0, 0, 0), {{0, 0}, {1, 0}, {1, 1}, {2, 1}},
                     Pose2(2, 1, 0), o);
  EXPECT_EQ(band.pose(0).x(), 0.0);
  EXPECT_EQ(band.pose(1).x(), 1.0);
  EXPECT_NEAR(band.pose(1).theta(), kPi / 2,
              1e-12);                   // towards the next path point
  EXPECT_NEAR(band.dt(0), 2.0, 1e-12);  // 1 m at 0.5 m/s
  EXPECT_EQ(band.pose(band.num_poses() - 1).y(), 1.0);
}

TEST(Band, AutoResizeSplitsLongAndMergesShortIntervals) {
  Band band;
  band.InitAlongPath(Pose2(0, 0, 0), {{0, 0}, {1, 0}, {2, 0}}, Pose2(2, 0, 0),
                     Opts());
  ASSERT_EQ(band.num_intervals(), 2);  // two 2-second intervals
  EXPECT_TRUE(band.NeedsResize(0.3, 0.1, 3, 500));
  EXPECT_TRUE(band.AutoResize(0.3, 0.1, 3, 500));
  for (double dt : band.dts()) {
    EXPECT_LE(dt, 0.4);
    EXPECT_GE(dt, 0.2);
  }
  EXPECT_NEAR(band.Duration(), 4.0, 1e-12);  // time is conserved
  EXPECT_FALSE(band.NeedsResize(0.3, 0.1, 3, 500));
  EXPECT_FALSE(band.AutoResize(0.3, 0.1, 3, 500));
  // Halve dt_ref: nothing to merge, everything to split; and the reverse.
  Band merged = band;
  EXPECT_TRUE(merged.AutoResize(0.9, 0.1, 3, 500));
  EXPECT_LT(merged.num_poses(), band.num_poses());
  EXPECT_NEAR(merged.Duration(), 4.0, 1e-12);
  EXPECT_EQ(merged.pose(merged.num_poses() - 1).x(), 2.0);  // goal kept
}

TEST(Band, AutoResizeRespectsMaxSamples) {
  Band band;
  band.InitAlongPath(Pose2(0, 0, 0), {{0, 0}, {5, 0}, {10, 0}}, Pose2(10, 0, 0),
                     Opts());
  band.AutoResize(0.3, 0.1, 3, 12);
  EXPECT_EQ(band.num_poses(), 12);
}

TEST(Band, UpdateStartDropsPassedPoses) {
  Band band;
  band.InitStraight(Pose2(0, 0, 0), Pose2(3, 0, 0),
                    Opts());  // poses every 0.15 m
  band.UpdateStart(Pose2(0.46, 0.01, 0.0), 3);
  // Nearest was pose 3 (x = 0.45): poses 1..3 dropped, start replaced.
  EXPECT_EQ(band.num_poses(), 21 - 3);
  EXPECT_EQ(band.pose(0).x(), 0.46);
  EXPECT_NEAR(band.pose(1).x(), 0.6, 1e-12);
  EXPECT_EQ(band.num_intervals(), band.num_poses() - 1);
}

TEST(Band, UpdateStartSeesProgressOfARotationInPlace) {
  Band band;
  band.InitStraight(Pose2(2, 5, kPi), Pose2(9, 5, 0),
                    Opts());  // 11 rotation poses first
  Band position_only = band;
  const Pose2 turned(2, 5, band.pose(4).theta());
  position_only.UpdateStart(turned,
                            3);  // teb_local_planner's rule: sees no progress
  EXPECT_EQ(position_only.num_poses(), band.num_poses());
  band.UpdateStart(turned, 3, 0.5 / 1.0);
  EXPECT_EQ(band.num_poses(), position_only.num_poses() - 4);
  EXPECT_EQ(band.pose(0).theta(), turned.theta());
}

TEST(Band, EstimateDeltaT) {
  EXPECT_DOUBLE_EQ(
      EstimateDeltaT(Pose2(0, 0, 0), Pose2(1, 0, 0), 0.5, 1.0, 0.01), 2.0);
  EXPECT_DOUBLE_EQ(
      EstimateDeltaT(Pose2(0, 0, 0), Pose2(0, 0, 3.0), 0.5, 1.0, 0.01), 3.0);
  EXPECT_DOUBLE_EQ(
      EstimateDeltaT(Pose2(0, 0, 0), Pose2(0, 0, 0), 0.5, 1.0, 0.01), 0.01);
}

TEST(Band, FirstBandWithinMaxSamples) {
  BandInitOptions o = Opts();
  o.max_samples = 50;
  Band straight;
  straight.InitStraight(Pose2(0, 0, 0), Pose2(30, 0, 0), o);  // 201 at dt_ref
  EXPECT_LE(straight.num_poses(), 50);
  EXPECT_GE(straight.num_poses(), 40);
  EXPECT_EQ(straight.poses().back().x(), 30.0);
  // Rotations in place count too; a tiny dt_ref cannot overflow the count.
  o.dt_ref = 1e-9;
  Band turning;
  turning.InitStraight(Pose2(0, 0, M_PI), Pose2(3, 0, M_PI / 2), o);
  EXPECT_LE(turning.num_poses(), 50);
  // A path of more points than max_samples: every k-th point.
  std::vector<Vec2> path;
  for (int k = 0; k <= 1000; ++k) path.push_back({0.01 * k, 0});
  Band along;
  o.dt_ref = 0.3;
  along.InitAlongPath(Pose2(0, 0, 0), path, Pose2(10, 0, 0), o);
  EXPECT_LE(along.num_poses(), 50);
  EXPECT_GE(along.num_poses(), 25);
  // Within max_samples nothing changes: one pose per path point.
  o.max_samples = 2000;
  Band all;
  all.InitAlongPath(Pose2(0, 0, 0), path, Pose2(10, 0, 0), o);
  EXPECT_EQ(all.num_poses(), 1001);
}

}  // namespace
}  // namespace tebvs

// teb_local_planner's legacy obstacle association (legacy_obstacle_association
// with obstacle_poses_affected): each static obstacle on its nearest pose and
// floor(obstacle_poses_affected / 2) - 1 poses either side, with no cut-off
// distance; moving obstacles keep the default association.
#include <gtest/gtest.h>

#include <vector>

#include "collision/association.h"
#include "collision/scene.h"
#include "core/problem.h"

namespace tebvs {
namespace {

Obstacle Point(double x, double y) {
  Obstacle o;
  o.type = Obstacle::Type::kPoint;
  o.position = {x, y};
  return o;
}

// 21 poses 0.2 m apart along x from 0 to 4.
Band Straight() {
  Band b;
  for (int i = 0; i <= 20; ++i) b.poses().push_back(Pose2(0.2 * i, 0, 0));
  b.dts().assign(20, 0.5);
  return b;
}

TEST(LegacyAssociation, NearestPoseAndNeighboursWithoutCutOff) {
  Problem p;
  // Near pose 10; far from the band near pose 17 (beyond the default
  // cut-off 2.5 m); near the start (pose 0: none).
  p.obstacles = {Point(2.0, 0.3), Point(3.4, 5.0), Point(-0.5, 0.1)};
  auto scene = CollisionScene::Build(p);
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  const Footprint fp = Footprint::From(FootprintSpec());
  const Band band = Straight();
  ObstacleOptions o = p.config.obstacles;
  const auto by_default = AssociateObstacles(**scene, fp, band, o);
  o.legacy_obstacle_association = true;
  o.obstacle_poses_affected = 5;  // the nearest pose and one either side
  const auto legacy = AssociateObstacles(**scene, fp, band, o);
  ASSERT_EQ(legacy.size(), 21u);
  for (int i = 0; i <= 20; ++i) {
    std::vector<int> want;
    if (i >= 9 && i <= 11) want.push_back(0);
    if (i >= 16 && i <= 18) want.push_back(1);
    EXPECT_EQ(legacy[i], want) << "pose " << i;
  }
  // The default association never takes the far obstacle.
  for (const auto& at : by_default)
    for (int k : at) EXPECT_NE(k, 1);
  // obstacle_poses_affected >= n: the middle pose and all but the ends.
  o.obstacle_poses_affected = 40;
  const auto all = AssociateObstacles(**scene, fp, band, o);
  EXPECT_TRUE(all[0].empty());
  EXPECT_TRUE(all[20].empty());
  EXPECT_EQ(all[1], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(all[19], (std::vector<int>{0, 1, 2}));
}

}  // namespace
}  // namespace tebvs

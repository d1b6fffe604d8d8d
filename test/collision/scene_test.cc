// The collision scene: broad phase against brute force, exact clearance,
// moving-obstacle prediction, concurrent queries, and teb_local_planner's
// association rule.
#include "collision/scene.h"

#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "collision/association.h"

namespace tebvs {
namespace {

Problem RandomObstacles(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  Problem p;
  for (int i = 0; i < count; ++i) {
    Obstacle o;
    o.type = i % 3 == 0 ? Obstacle::Type::kPoint
                        : (i % 3 == 1 ? Obstacle::Type::kCircle
                                      : Obstacle::Type::kSegment);
    o.position = {u(rng), u(rng)};
    o.radius = 0.1;
    o.start = o.position;
    o.end = {o.position.x + 0.3, o.position.y + 0.2};
    p.obstacles.push_back(o);
  }
  return p;
}

TEST(CollisionScene, BroadPhaseReturnsEveryObstacleWithinTheRadius) {
  const Problem p = RandomObstacles(1000, 1);
  auto scene = CollisionScene::Build(p);
  ASSERT_TRUE(scene.ok());
  const Footprint point = Footprint::From(FootprintSpec());
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  std::vector<int> found;
  for (int k = 0; k < 200; ++k) {
    const Pose2 q(u(rng), u(rng), 0);
    const double radius = 0.2 + u(rng) / 10;
    (*scene)->Query(q.x(), q.y(), radius, 0.0, &found);
    for (int i = 0; i < (*scene)->size(); ++i) {
      const double d =
          point.SignedDistanceTo(q.data(), (*scene)->obstacle(i).shape);
      if (d <= radius) {
        EXPECT_TRUE(std::binary_search(found.begin(), found.end(), i)) << i;
      }
    }
    EXPECT_LT(found.size(), 200u);  // a broad phase, not everything
  }
}

TEST(CollisionScene, ClearanceIsTheExactMinimumOverAllObstacles) {
  const Problem p = RandomObstacles(300, 3);
  auto scene = CollisionScene::Build(p);
  ASSERT_TRUE(scene.ok());
  FootprintSpec spec;
  spec.type = FootprintSpec::Type::kPolygon;
  spec.vertices = {{-0.3, -0.2}, {0.3, -0.2}, {0.3, 0.2}, {-0.3, 0.2}};
  const Footprint fp = Footprint::From(spec);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-2.0, 12.0);
  for (int k = 0; k < 200; ++k) {
    const Pose2 q(u(rng), u(rng), u(rng));
    double brute = std::numeric_limits<double>::infinity();
    for (int i = 0; i < (*scene)->size(); ++i) {
      brute = std::min(
          brute, fp.SignedDistanceTo(q.data(), (*scene)->obstacle(i).shape));
    }
    EXPECT_DOUBLE_EQ((*scene)->Clearance(fp, q, 0.0).distance, brute);
    const ClearanceQuery w =
        (*scene)->Clearance(fp, q, 0.0, /*with_witness=*/true);
    EXPECT_NEAR(w.witness.distance, brute, 1e-12);
    EXPECT_NEAR(
        (w.witness.on_robot.x - w.witness.on_obstacle.x) * w.witness.normal.x +
            (w.witness.on_robot.y - w.witness.on_obstacle.y) *
                w.witness.normal.y,
        brute, 1e-9);
  }
}

TEST(CollisionScene, MovingObstaclesArePredictedAtTheirTime) {
  Problem p;
  Obstacle o;
  o.type = Obstacle::Type::kCircle;
  o.position = {1, 0};
  o.radius = 0.5;
  o.dynamic = true;
  o.velocity = {0, 2};
  p.obstacles.push_back(o);
  auto scene = CollisionScene::Build(p);
  ASSERT_TRUE(scene.ok());
  EXPECT_EQ((*scene)->ShapeAt(0, 1.5).vertices[0].y, 3.0);
  const Footprint point = Footprint::From(FootprintSpec());
  // 1e-9: the distance between cores is rounded off within 1e-9 m of contact
  // (SafeSqrt).
  EXPECT_NEAR((*scene)->Clearance(point, Pose2(1, 3, 0), 1.5).distance, -0.5,
              1e-9);
  EXPECT_NEAR((*scene)->Clearance(point, Pose2(1, 3, 0), 0.0).distance, 2.5,
              1e-12);
  std::vector<int> found;
  (*scene)->Query(1, 3, 0.1, 1.5, &found);
  EXPECT_EQ(found, std::vector<int>{0});
  (*scene)->Query(1, 3, 0.1, 0.0, &found);
  EXPECT_TRUE(found.empty());
  // Not predicted when moving obstacles are switched off: static at t = 0.
  p.config.obstacles.include_dynamic_obstacles = false;
  auto fixed = CollisionScene::Build(p);
  EXPECT_NEAR((*fixed)->Clearance(point, Pose2(1, 3, 0), 1.5).distance, 2.5,
              1e-12);
}

TEST(CollisionScene, TwoThreadsQueryOneScene) {
  const Problem p = RandomObstacles(500, 5);
  auto scene = CollisionScene::Build(p);
  ASSERT_TRUE(scene.ok());
  const Footprint point = Footprint::From(FootprintSpec());
  std::vector<double> single(400), a(400), b(400);
  for (int k = 0; k < 400; ++k) {
    single[k] = (*scene)->Clearance(point, Pose2(0.025 * k, 5, 0), 0).distance;
  }
  auto run = [&](std::vector<double>* out) {
    for (int k = 0; k < 400; ++k)
      (*out)[k] =
          (*scene)->Clearance(point, Pose2(0.025 * k, 5, 0), 0).distance;
  };
  std::thread t1(run, &a), t2(run, &b);
  t1.join();
  t2.join();
  EXPECT_EQ(a, single);
  EXPECT_EQ(b, single);
}

TEST(AssociateObstacles, TebLocalPlannersRule) {
  Problem p;
  auto point = [](double x, double y) {
    Obstacle o;
    o.type = Obstacle::Type::kPoint;
    o.position = {x, y};
    return o;
  };
  // Pose 1 at the origin heading +x; min_obstacle_dist 0.5: forced within 0.75,
  // cut off at 2.5.
  p.obstacles = {point(0.3, 0.5),  point(0, 1.0),  point(0, 2.0),
                 point(0.2, -1.5), point(0, -2.2), point(4, 0),
                 point(-0.6, 0.1)};
  auto scene = CollisionScene::Build(p);
  ASSERT_TRUE(scene.ok());
  Band band;
  band.poses() = {Pose2(-1, 0, 0), Pose2(0, 0, 0), Pose2(1, 0, 0)};
  band.dts() = {1, 1};
  const auto assoc = AssociateObstacles(
      **scene, Footprint::From(FootprintSpec()), band, p.config.obstacles);
  EXPECT_TRUE(assoc[0].empty());
  EXPECT_TRUE(assoc[2].empty());
  // Forced: 0 (0.58 m) and 6 (0.61 m); nearest left beyond that: 1; nearest
  // right: 3.
  EXPECT_EQ(assoc[1], (std::vector<int>{0, 1, 3, 6}));
}

TEST(CheckBand, ClearanceAlongTheBandIncludesSamplesBetweenPoses) {
  Problem p;
  Obstacle o;
  o.type = Obstacle::Type::kPoint;
  o.position = {0.5, 0.05};
  p.obstacles.push_back(o);
  auto scene = CollisionScene::Build(p);
  Band band;
  band.poses() = {Pose2(0, 0, 0), Pose2(1, 0, 0), Pose2(2, 0, 0)};
  band.dts() = {1, 1};
  FootprintSpec circle;
  circle.type = FootprintSpec::Type::kCircle;
  circle.radius = 0.1;
  const BandClearance c = CheckBand(**scene, Footprint::From(circle), band, 2);
  EXPECT_NEAR(c.min_clearance, -0.05,
              1e-12);  // between poses 0 and 1, not at them
  EXPECT_TRUE(c.collides);
  EXPECT_TRUE(c.first_poses_collide);
  const BandClearance late =
      CheckBand(**scene, Footprint::From(circle), band, 1);
  EXPECT_FALSE(late.first_poses_collide);
}

}  // namespace
}  // namespace tebvs

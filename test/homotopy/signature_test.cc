// Homotopy signatures: equal for deformations of one path, different on
// either side of an obstacle, in the complex plane and in space-time.
#include "homotopy/signature.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "collision/scene.h"

namespace tebvs {
namespace {

ClassObstacle Point(double x, double y, double vx = 0, double vy = 0) {
  ClassObstacle o;
  o.position = {x, y};
  o.outline = {o.position};
  o.velocity = {vx, vy};
  o.dynamic = vx != 0 || vy != 0;
  return o;
}

// Start (0, 0), goal (6, 0), through (3, side * lift) and a wiggle.
std::vector<Vec2> Around(double side, double lift, double wiggle = 0.0) {
  std::vector<Vec2> p;
  for (int i = 0; i <= 60; ++i) {
    const double x = 0.1 * i;
    const double y = side * lift * std::sin(kPi * x / 6.0) +
                     wiggle * std::sin(3 * kPi * x / 6.0);
    p.push_back({x, y});
  }
  return p;
}

TEST(ComplexSignature, EqualForDeformationsDifferentAcrossAnObstacle) {
  const std::vector<ClassObstacle> obst = {Point(3, 0), Point(4.5, 2.5)};
  const HomotopySignature up = ComplexSignature(Around(1, 1.0), obst, 1.0);
  const HomotopySignature up2 =
      ComplexSignature(Around(1, 2.0, 0.3), obst, 1.0);
  const HomotopySignature down = ComplexSignature(Around(-1, 1.0), obst, 1.0);
  const HomotopySignature down2 =
      ComplexSignature(Around(-1, 0.4, 0.2), obst, 1.0);
  ASSERT_TRUE(up.Valid());
  EXPECT_FALSE(up.space_time);
  EXPECT_NEAR(std::abs(up.h - up2.h), 0.0, 1e-9);  // whole turns, telescoped
  EXPECT_TRUE(SameClass(up, up2, 0.1));
  EXPECT_TRUE(SameClass(down, down2, 0.1));
  EXPECT_FALSE(SameClass(up, down, 0.1));
  // Above the second obstacle too: a third class.
  std::vector<Vec2> high = Around(1, 1.0);
  high.insert(high.begin() + 40, {4.0, 3.2});
  high.insert(high.begin() + 41, {5.0, 3.2});
  const HomotopySignature over = ComplexSignature(high, obst, 1.0);
  EXPECT_FALSE(SameClass(up, over, 0.1));
  EXPECT_FALSE(SameClass(down, over, 0.1));
}

TEST(ComplexSignatureTable, EqualsComplexSignatureBitForBit) {
  // Random paths through random points (one on an obstacle's point) among
  // random obstacles: the table's signature is ComplexSignature's exactly.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::vector<ClassObstacle> obst;
  for (int l = 0; l < 12; ++l) obst.push_back(Point(u(rng), u(rng)));
  std::vector<Vec2> points = {{-4, 0}};
  for (int i = 0; i < 10; ++i) points.push_back({u(rng), u(rng)});
  points.push_back(obst[3].position);
  points.push_back({4, 0.5});
  const int end = static_cast<int>(points.size()) - 1;
  const auto weights = ComplexWeights(points.front(), points.back(), obst, 0.8);
  const ComplexSignatureTable table(points, 0, end, obst, weights);
  ASSERT_EQ(table.num_obstacles(), 12);
  std::uniform_int_distribution<int> pick(1, end - 1), len(0, 6);
  int differ = 0;
  HomotopySignature first;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<int> path = {0};
    for (int k = len(rng); k > 0; --k) path.push_back(pick(rng));
    path.push_back(end);
    std::vector<Vec2> poly;
    std::vector<long double> winding(12, 0.0L);
    for (size_t k = 0; k < path.size(); ++k) {
      poly.push_back(points[path[k]]);
      if (k == 0) continue;
      for (int l = 0; l < 12; ++l)
        winding[l] += table.SegmentWinding(path[k - 1], path[k], l);
    }
    const HomotopySignature want = ComplexSignature(poly, obst, weights);
    const HomotopySignature got = table.Signature(winding.data());
    EXPECT_EQ(got.h.real(), want.h.real()) << trial;
    EXPECT_EQ(got.h.imag(), want.h.imag()) << trial;
    // ... and the one-step ComplexSignature with the prescaler as well.
    const HomotopySignature again = ComplexSignature(poly, obst, 0.8);
    EXPECT_EQ(again.h.real(), want.h.real()) << trial;
    EXPECT_EQ(again.h.imag(), want.h.imag()) << trial;
    if (trial == 0) first = want;
    if (!SameClass(first, want, 0.1)) ++differ;
  }
  EXPECT_GT(differ, 20);  // the paths are in many classes
}

TEST(ComplexSignature, NoObstaclesIsZero) {
  const HomotopySignature s = ComplexSignature(Around(1, 1), {}, 1.0);
  EXPECT_EQ(s.h, std::complex<double>(0, 0));
  EXPECT_EQ(s.AsVector(), (std::vector<double>{0.0, 0.0}));
}

TEST(ComplexSignature, OneObstacleIsAWindingAngleTimesThePrescaler) {
  // One obstacle: A = prescaler; log(end - o) - log(start - o) = log 1 +
  // i (-pi) passing above (clockwise), + i pi passing below.
  const HomotopySignature up =
      ComplexSignature(Around(1, 1), {Point(3, 0)}, 0.5);
  const HomotopySignature down =
      ComplexSignature(Around(-1, 1), {Point(3, 0)}, 0.5);
  EXPECT_NEAR(up.h.real(), 0.0, 1e-12);
  EXPECT_NEAR(up.h.imag(), -0.5 * kPi, 1e-12);
  EXPECT_NEAR(down.h.imag(), 0.5 * kPi, 1e-12);
}

TEST(ComplexSignature, RoundAllObstaclesOnEitherSideDiffer) {
  // Symmetric about the centre of the map box, and four or more obstacles:
  // where a degree-2 f0 makes the two sides equal.
  for (const std::vector<ClassObstacle>& obst :
       {std::vector<ClassObstacle>{Point(3, 0), Point(3, 0.01) /* merged */,
                                   Point(4.5, 1.5), Point(1.5, -1.5)},
        std::vector<ClassObstacle>{Point(1.5, 0), Point(2.5, 0.2),
                                   Point(3.5, -0.2), Point(4.5, 0)}}) {
    const HomotopySignature up = ComplexSignature(Around(1, 3), obst, 1.0);
    const HomotopySignature down = ComplexSignature(Around(-1, 3), obst, 1.0);
    EXPECT_FALSE(SameClass(up, down, 0.1));
  }
}

TEST(SpaceTimeSignature, StaticObstacleSidesDiffer) {
  const std::vector<ClassObstacle> obst = {Point(3, 0)};
  const HomotopySignature up = SpaceTimeSignature(Around(1, 1), {}, obst, 0.4);
  const HomotopySignature up2 =
      SpaceTimeSignature(Around(1, 1.8, 0.2), {}, obst, 0.4);
  const HomotopySignature down =
      SpaceTimeSignature(Around(-1, 1), {}, obst, 0.4);
  ASSERT_TRUE(up.space_time);
  ASSERT_EQ(up.values.size(), 1u);
  // teb_local_planner's sign: positive with the obstacle on the left.
  EXPECT_LT(up.values[0], -0.1);  // passing above: obstacle on the right
  EXPECT_GT(down.values[0], 0.1);
  EXPECT_TRUE(SameClass(up, up2, 0.1));
  EXPECT_FALSE(SameClass(up, down, 0.1));
}

TEST(SpaceTimeSignature, InFrontOfAMovingObstacleDiffersFromBehindIt) {
  // An obstacle crossing the straight line x = 3 from y = -3 upwards at 0.5
  // m/s: it is at y = 0 at t = 6 s. Straight paths along y = 0, timed.
  const std::vector<ClassObstacle> obst = {Point(3, -3, 0, 0.5)};
  std::vector<Vec2> line;
  for (int i = 0; i <= 60; ++i) line.push_back({0.1 * i, 0.0});
  auto timed = [&](double speed_before, double wait_at, double wait) {
    std::vector<double> t(line.size(), 0.0);
    for (size_t i = 1; i < line.size(); ++i) {
      t[i] = t[i - 1] + 0.1 / speed_before;
      if (std::abs(line[i - 1].x - wait_at) < 1e-9) t[i] += wait;
    }
    return t;
  };
  // Fast: crosses x = 3 at t = 3 s, before the obstacle. Slow: waits 8 s at
  // x = 2 and crosses after it passed. Two fast ones with different
  // timing are one class.
  const HomotopySignature front =
      SpaceTimeSignature(line, timed(1.0, -1, 0), obst, 1.0);
  const HomotopySignature front2 =
      SpaceTimeSignature(line, timed(0.8, 1.0, 0.5), obst, 1.0);
  const HomotopySignature behind =
      SpaceTimeSignature(line, timed(1.0, 2.0, 8.0), obst, 1.0);
  ASSERT_EQ(front.values.size(), 1u);
  EXPECT_TRUE(SameClass(front, front2, 0.1));
  EXPECT_FALSE(SameClass(front, behind, 0.1));
  EXPECT_GT(std::abs(front.values[0]), 0.1);
  EXPECT_GT(std::abs(behind.values[0]), 0.1);
  // The complex signature of the same (timeless) line cannot tell them
  // apart: PathSignature takes space-time when something moves.
  HomotopyOptions ho;
  EXPECT_TRUE(PathSignature(line, timed(1, -1, 0), obst, ho, 1).space_time);
  EXPECT_FALSE(PathSignature(line, {}, {Point(3, 1)}, ho, 1).space_time);
}

TEST(SameClass, KindsAndSizesMustMatch) {
  HomotopySignature a, b;
  b.space_time = true;
  EXPECT_FALSE(SameClass(a, b, 0.1));
  a.space_time = true;
  a.values = {0.3};
  b.values = {0.3, 0.2};
  EXPECT_FALSE(SameClass(a, b, 0.1));
  b.values = {0.05};  // below the threshold: no say
  EXPECT_TRUE(SameClass(a, b, 0.1));
  b.values = {-0.3};
  EXPECT_FALSE(SameClass(a, b, 0.1));
  a.values = {std::nan("")};
  EXPECT_FALSE(a.Valid());
}

TEST(ClassObstacles, EveryKindHasARepresentativePoint) {
  Problem p;
  p.start.pose = Pose2(0, 0, 0);
  p.goal.pose = Pose2(10, 0, 0);
  Obstacle pt;
  pt.position = {1, 1};
  Obstacle circle;
  circle.type = Obstacle::Type::kCircle;
  circle.position = {2, -1};
  circle.radius = 0.4;
  Obstacle seg;
  seg.type = Obstacle::Type::kSegment;
  seg.start = {3, 1};
  seg.end = {5, 3};
  Obstacle poly;
  poly.type = Obstacle::Type::kPolygon;
  poly.vertices = {{6, 2}, {8, 2}, {8, 4}, {6, 4}};
  poly.dynamic = true;
  poly.velocity = {0.1, 0};
  p.obstacles = {pt, circle, seg, poly};
  const std::vector<ClassObstacle> c = ClassObstacles(p, nullptr);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_DOUBLE_EQ(c[0].position.x, 1);
  EXPECT_DOUBLE_EQ(c[1].position.y, -1);
  EXPECT_DOUBLE_EQ(c[1].radius, 0.4);
  EXPECT_DOUBLE_EQ(c[2].position.x, 4);
  EXPECT_DOUBLE_EQ(c[2].position.y, 2);
  EXPECT_DOUBLE_EQ(c[3].position.x, 7);
  EXPECT_DOUBLE_EQ(c[3].position.y, 3);
  EXPECT_TRUE(c[3].dynamic);
  EXPECT_FALSE(c[0].dynamic);
  // The nearest to the start-goal segment when there are too many.
  const std::vector<ClassObstacle> two = ClassObstacles(p, nullptr, 2);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_DOUBLE_EQ(two[0].position.x, 1);  // both 1 m off the line
  EXPECT_DOUBLE_EQ(two[1].position.x, 2);
}

TEST(ClassObstacles, MapCellsCountOncePerConnectedComponent) {
  Problem p;
  p.start.pose = Pose2(0.05, 0.05, 0);
  p.goal.pose = Pose2(1.95, 0.05, 0);
  MapSpec m;
  m.resolution = 0.1;
  m.width = 20;
  m.height = 10;
  m.data.assign(200, 0);
  // An L of cells (one component: rows touch) and a separate 2x2 block.
  for (int x = 3; x <= 6; ++x) m.data[5 * 20 + x] = 100;
  for (int y = 2; y <= 5; ++y) m.data[y * 20 + 3] = 100;
  for (int y = 1; y <= 2; ++y)
    for (int x = 14; x <= 15; ++x) m.data[y * 20 + x] = 100;
  p.map = m;
  StatusOr<std::shared_ptr<const CollisionScene>> scene =
      CollisionScene::Build(p);
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  const std::vector<ClassObstacle> c = ClassObstacles(p, scene->get());
  ASSERT_EQ(c.size(), 2u);
  // Each representative lies in an occupied cell of its component.
  for (const ClassObstacle& o : c) {
    const int cx = static_cast<int>(std::floor(o.position.x / 0.1 - 1e-9));
    const int cy = static_cast<int>(std::floor(o.position.y / 0.1 - 1e-9));
    bool occupied = false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = cx + dx, y = cy + dy;
        if (x >= 0 && y >= 0 && x < 20 && y < 10 && m.data[y * 20 + x] == 100 &&
            o.position.x >= x * 0.1 - 1e-9 &&
            o.position.x <= (x + 1) * 0.1 + 1e-9 &&
            o.position.y >= y * 0.1 - 1e-9 &&
            o.position.y <= (y + 1) * 0.1 + 1e-9)
          occupied = true;
      }
    EXPECT_TRUE(occupied) << o.position.x << ", " << o.position.y;
  }
  const double block_x = std::max(c[0].position.x, c[1].position.x);
  EXPECT_NEAR(block_x, 1.5, 0.051);
}

}  // namespace
}  // namespace tebvs

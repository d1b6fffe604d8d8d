#include "sim/perception.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "collision/scene.h"
#include "core/geometry.h"
#include "core/options.h"
#include "core/validate.h"
#include "sim/costmap.h"
#include "sim/laser.h"
#include "sim/scenario_json.h"
#include "sim/simulator.h"
#include "sim/tracker.h"
#include "test/sim/sim_test_util.h"

namespace tebvs {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The clearance the closed-loop perception tests ask for [m].
constexpr double kMinClearance = 0.05;

Obstacle Circle(double x, double y, double r) {
  Obstacle o;
  o.type = Obstacle::Type::kCircle;
  o.position = {x, y};
  o.radius = r;
  return o;
}

// Closed loop with perception along the x axis from the origin to (length,
// 0), global path straight there: 0.5 m/s, 1 rad/s, goal tolerance 0.2 m.
Scenario PerceivedLine(double length, double max_time) {
  Scenario sc;
  sc.problem.start.pose = Pose2(0.0, 0.0, 0.0);
  sc.problem.goal.pose = Pose2(length, 0.0, 0.0);
  sc.problem.config.robot.max_vel_x = 0.5;
  sc.problem.config.robot.max_vel_theta = 1.0;
  sc.problem.config.simulation.max_time = max_time;
  sc.problem.config.simulation.xy_goal_tolerance = 0.2;
  sc.problem.config.simulation.perception = true;
  sc.global_path = {{0.0, 0.0}, {length, 0.0}};
  return sc;
}

// A laser with one beam per quarter turn, centred on the heading: beams 0, 1,
// 2, 3 look behind, right, ahead, left (-180, -90, 0, 90 degrees).
SimulationOptions FourBeams() {
  SimulationOptions sim;
  sim.laser_fov = 2.0 * kPi;
  sim.laser_beams = 4;
  sim.laser_range_std = 0.0;
  sim.laser_range_min = 0.1;
  sim.laser_range_max = 10.0;
  return sim;
}

LaserScan ScanOf(const Problem& p, const SimulationOptions& sim,
                 const Pose2& pose, double t = 0.0) {
  StatusOr<std::shared_ptr<const CollisionScene>> scene =
      CollisionScene::Build(p);
  EXPECT_TRUE(scene.ok());
  std::mt19937_64 rng(1);
  return Scan(sim, scene->get(), pose, t, &rng);
}

TEST(LaserTest, BeamLayoutOfAHokuyo) {
  SimulationOptions sim;  // the defaults: 270 degrees, 720 beams
  std::mt19937_64 rng(1);
  const LaserScan s = Scan(sim, nullptr, Pose2(0, 0, 0), 0.0, &rng);
  ASSERT_EQ(s.ranges.size(), 720u);
  EXPECT_NEAR(s.angle_min, -0.75 * kPi, 1e-12);
  EXPECT_NEAR(s.Angle(719), 0.75 * kPi, 1e-12);
  for (double r : s.ranges) EXPECT_EQ(r, kInf);  // nothing to see
}

// Every obstacle kind at hand-computed distances: the robot at (0, 0) facing
// +x, beams at 0, 90, 180 and 270 degrees.
TEST(LaserTest, RangesOfEveryObstacleKind) {
  Problem p;
  p.obstacles.push_back(Circle(3.0, 0.0, 0.5));  // ahead: 2.5
  Obstacle seg;                                  // left: a segment across y = 2
  seg.type = Obstacle::Type::kSegment;
  seg.start = {-1.0, 2.0};
  seg.end = {1.0, 2.0};
  p.obstacles.push_back(seg);
  Obstacle poly;  // behind: a square from x = -4.5 to -3.5
  poly.type = Obstacle::Type::kPolygon;
  poly.vertices = {{-4.5, -0.5}, {-3.5, -0.5}, {-3.5, 0.5}, {-4.5, 0.5}};
  p.obstacles.push_back(poly);
  Obstacle point;  // right: a point at y = -1.5 (seen with kLaserPointRadius)
  point.type = Obstacle::Type::kPoint;
  point.position = {0.0, -1.5};
  p.obstacles.push_back(point);
  const LaserScan s = ScanOf(p, FourBeams(), Pose2(0.0, 0.0, 0.0));
  ASSERT_EQ(s.ranges.size(), 4u);
  EXPECT_NEAR(s.ranges[2], 2.5, 1e-9);
  EXPECT_NEAR(s.ranges[3], 2.0, 1e-9);
  EXPECT_NEAR(s.ranges[0], 3.5, 1e-9);
  EXPECT_NEAR(s.ranges[1], 1.5 - kLaserPointRadius, 1e-9);
  // Turned left by 90 degrees, the beam ahead looks at the segment, the one
  // to the left at the square.
  const LaserScan t = ScanOf(p, FourBeams(), Pose2(0.0, 0.0, 0.5 * kPi));
  EXPECT_NEAR(t.ranges[2], 2.0, 1e-9);
  EXPECT_NEAR(t.ranges[3], 3.5, 1e-9);
  EXPECT_NEAR(t.ranges[1], 2.5, 1e-9);
}

TEST(LaserTest, Oblique_Moving_MapAndLimits) {
  // A circle at 45 degrees: |(2, 2)| - 0.5.
  Problem p;
  p.obstacles.push_back(Circle(2.0, 2.0, 0.5));
  SimulationOptions sim = FourBeams();
  EXPECT_NEAR(ScanOf(p, sim, Pose2(0, 0, 0.25 * kPi)).ranges[2],
              2.0 * std::sqrt(2.0) - 0.5, 1e-9);
  // A beam grazing past the circle's side misses it: the circle (2, 0.6) r 0.5
  // seen along y = 0.
  Problem graze;
  graze.obstacles.push_back(Circle(2.0, 0.6, 0.5));
  EXPECT_EQ(ScanOf(graze, sim, Pose2(0, 0, 0)).ranges[2], kInf);
  // A moving circle at its position at the scan's time: from x = 3 at 1 m/s,
  // at t = 1.5 its centre is at 4.5, its surface at 4.0.
  Problem moving;
  Obstacle m = Circle(3.0, 0.0, 0.5);
  m.dynamic = true;
  m.velocity = {1.0, 0.0};
  moving.obstacles.push_back(m);
  EXPECT_NEAR(ScanOf(moving, sim, Pose2(0, 0, 0), 1.5).ranges[2], 4.0, 1e-9);
  // An occupied map cell: resolution 0.1 from (0, -0.5), 40 x 10 cells, the
  // column 25 (x from 2.5 to 2.6) occupied: the beam along y = 0.05 hits it at
  // x = 2.5, from (0.5, 0.05): 2.0.
  Problem map;
  MapSpec grid;
  grid.resolution = 0.1;
  grid.origin = {0.0, -0.5};
  grid.width = 40;
  grid.height = 10;
  grid.data.assign(400, 0);
  for (int row = 0; row < 10; ++row) grid.data[row * 40 + 25] = 100;
  map.map = grid;
  EXPECT_NEAR(ScanOf(map, sim, Pose2(0.5, 0.05, 0)).ranges[2], 2.0, 1e-9);
  // Beyond laser_range_max: no return; below laser_range_min: dropped.
  sim.laser_range_max = 2.0;
  EXPECT_EQ(ScanOf(p, sim, Pose2(0, 0, 0.25 * kPi)).ranges[2], kInf);
  sim.laser_range_max = 10.0;
  sim.laser_range_min = 2.5;
  EXPECT_EQ(ScanOf(p, sim, Pose2(0, 0, 0.25 * kPi)).ranges[2], kInf);
}

// The beam windows of Scan() miss nothing: against every shape for every
// beam, on random scenes, for the 270-degree laser and a full circle.
TEST(LaserTest, WindowedScanEqualsEveryBeamAgainstEveryShape) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-4.0, 4.0), r(0.05, 0.6),
      th(-kPi, kPi);
  for (double fov : {1.5 * kPi, 2.0 * kPi}) {
    for (int trial = 0; trial < 10; ++trial) {
      Problem p;
      for (int k = 0; k < 15; ++k)
        p.obstacles.push_back(Circle(u(rng), u(rng), r(rng)));
      Obstacle seg;
      seg.type = Obstacle::Type::kSegment;
      seg.start = {u(rng), u(rng)};
      seg.end = {u(rng), u(rng)};
      p.obstacles.push_back(seg);
      SimulationOptions sim;
      sim.laser_fov = fov;
      sim.laser_beams = 360;
      sim.laser_range_std = 0.0;
      sim.laser_range_min = 0.0;
      const Pose2 pose(0.3, -0.2, th(rng));
      const LaserScan s = ScanOf(p, sim, pose);
      StatusOr<std::shared_ptr<const CollisionScene>> scene =
          CollisionScene::Build(p);
      ASSERT_TRUE(scene.ok());
      for (int i = 0; i < sim.laser_beams; ++i) {
        const double a = pose.theta() + s.Angle(i);
        double best = kInf;
        for (int k = 0; k < (*scene)->size(); ++k)
          best = std::min(best,
                          RayCast(pose.position(), {std::cos(a), std::sin(a)},
                                  (*scene)->ShapeAt(k, 0.0)));
        if (best > sim.laser_range_max) best = kInf;
        EXPECT_EQ(s.ranges[i], best) << "fov " << fov << " beam " << i;
      }
    }
  }
}

TEST(LaserTest, RangeNoiseHasItsStd) {
  Problem p;
  p.obstacles.push_back(Circle(3.0, 0.0, 0.5));
  SimulationOptions sim = FourBeams();
  sim.laser_range_std = 0.02;
  StatusOr<std::shared_ptr<const CollisionScene>> scene =
      CollisionScene::Build(p);
  ASSERT_TRUE(scene.ok());
  std::mt19937_64 rng(7);
  double sum = 0.0, sq = 0.0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double e =
        Scan(sim, scene->get(), Pose2(0, 0, 0), 0.0, &rng).ranges[2] - 2.5;
    sum += e;
    sq += e * e;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.002);
  EXPECT_NEAR(std::sqrt(sq / n), 0.02, 0.001);
}

// A one-beam scan along +x from `from` with range r.
LaserScan Beam(const Pose2& from, double r) {
  LaserScan s;
  s.origin = from;
  s.ranges = {r};
  s.range_max = 30.0;
  return s;
}

SimulationOptions SmallCostmap() {
  SimulationOptions sim;
  sim.costmap_size = 4.0;
  sim.costmap_resolution = 0.1;
  sim.obstacle_range = 2.5;
  sim.raytrace_range = 3.0;
  return sim;
}

TEST(CostmapTest, MarksReturnsAndClearsAlongTheRay) {
  RollingCostmap cm(SmallCostmap(), std::nullopt, false);
  ASSERT_EQ(cm.size(), 40);
  cm.UpdateOrigin({0.05, 0.05});  // the window from (-2, -2) to (2, 2)
  EXPECT_NEAR(cm.origin().x, -2.0, 1e-12);
  const Pose2 laser(0.05, 0.05, 0.0);
  cm.AddScan(Beam(laser, 1.0), laser);  // a return at x = 1.05
  int i, j;
  ASSERT_TRUE(cm.CellOf({1.05, 0.05}, &i, &j));
  EXPECT_EQ(i, 30);
  EXPECT_EQ(j, 20);
  EXPECT_TRUE(cm.Lethal(30, 20));
  EXPECT_EQ(cm.LethalCells().size(), 1u);
  // The obstacle moved away: the next return at x = 1.55 clears the cell at
  // 1.05 (on the ray) and marks 1.55.
  cm.AddScan(Beam(laser, 1.5), laser);
  EXPECT_FALSE(cm.Lethal(30, 20));
  EXPECT_TRUE(cm.Lethal(35, 20));
  EXPECT_EQ(cm.LethalCells().size(), 1u);
  // A return beyond obstacle_range marks nothing but clears up to it.
  cm.AddScan(Beam(laser, 2.7), laser);
  EXPECT_TRUE(cm.LethalCells().empty());
  // No return: clears raytrace_range (to the window's edge here).
  cm.AddScan(Beam(laser, 1.2), laser);
  EXPECT_TRUE(cm.Lethal(32, 20));
  cm.AddScan(Beam(laser, kInf), laser);
  EXPECT_TRUE(cm.LethalCells().empty());
  // A cell off the ray stays: a return at 45 degrees, then a beam along +x.
  const Pose2 diag(0.05, 0.05, 0.25 * kPi);
  cm.AddScan(Beam(diag, 1.0), diag);
  ASSERT_EQ(cm.LethalCells().size(), 1u);
  cm.AddScan(Beam(laser, kInf), laser);
  EXPECT_EQ(cm.LethalCells().size(), 1u);
}

TEST(CostmapTest, RollsWithTheRobotAndKeepsItsMarks) {
  RollingCostmap cm(SmallCostmap(), std::nullopt, false);
  cm.UpdateOrigin({0.05, 0.05});
  const Pose2 laser(0.05, 0.05, 0.0);
  cm.AddScan(Beam(laser, 1.0), laser);  // (1.05, 0.05)
  cm.UpdateOrigin({1.05, 0.55});        // 1 m right, 0.5 m up
  EXPECT_NEAR(cm.origin().x, -1.0, 1e-12);
  EXPECT_NEAR(cm.origin().y, -1.5, 1e-12);
  const std::vector<Vec2> cells = cm.LethalCells();
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_NEAR(cells[0].x, 1.05, 1e-12);
  EXPECT_NEAR(cells[0].y, 0.05, 1e-12);
  cm.UpdateOrigin({5.0, 0.0});  // the mark leaves the window
  EXPECT_TRUE(cm.LethalCells().empty());
}

TEST(CostmapTest, StaticLayerIsPlacedAndNeverCleared) {
  // A map with one occupied cell, 0.2 m, at (1.0-1.2, 0.0-0.2).
  OccupancyGrid map;
  map.resolution = 0.2;
  map.origin = {0.0, 0.0};
  map.width = map.height = 10;
  map.data.assign(100, 0);
  map.data[0 * 10 + 5] = 100;
  RollingCostmap cm(SmallCostmap(), map, false);
  cm.UpdateOrigin({0.05, 0.05});
  cm.UpdateStatic(Pose2(0, 0, 0));
  // The costmap's 0.1 m cells whose centres fall in it: 2 x 2.
  EXPECT_EQ(cm.LethalCells().size(), 4u);
  int i, j;
  ASSERT_TRUE(cm.CellOf({1.05, 0.05}, &i, &j));
  EXPECT_TRUE(cm.Lethal(i, j));
  EXPECT_FALSE(cm.Marked(i, j));
  const Pose2 laser(0.05, 0.05, 0.0);
  cm.AddScan(Beam(laser, kInf), laser);  // the beam passes through it
  EXPECT_EQ(cm.LethalCells().size(), 4u);
  // The map shifted by 0.5 m in the costmap's frame (a map->costmap
  // transform): the cells move with it.
  cm.UpdateStatic(Pose2(-0.5, 0.0, 0.0));
  ASSERT_TRUE(cm.CellOf({1.55, 0.05}, &i, &j));
  EXPECT_TRUE(cm.Lethal(i, j));
  ASSERT_TRUE(cm.CellOf({1.05, 0.05}, &i, &j));
  EXPECT_FALSE(cm.Lethal(i, j));
}

TEST(CostmapTest, InflationDecaysAsCostmap2d) {
  SimulationOptions sim = SmallCostmap();
  sim.costmap_inflation = 0.3;
  RollingCostmap cm(sim, std::nullopt, false);
  cm.UpdateOrigin({0.05, 0.05});
  const Pose2 laser(0.05, 0.05, 0.0);
  cm.AddScan(Beam(laser, 1.0), laser);  // cell (30, 20)
  const std::vector<uint8_t> c = cm.Costs(0.1, 10.0);
  auto at = [&](int i, int j) { return c[j * cm.size() + i]; };
  EXPECT_EQ(at(30, 20), RollingCostmap::kLethal);
  EXPECT_EQ(at(31, 20), RollingCostmap::kInscribed);  // 0.1 m
  // 0.2 m: 252 exp(-10 * 0.1) = 92.7; 0.3 m: 252 exp(-2) = 34.1.
  EXPECT_EQ(at(32, 20), 92);
  EXPECT_EQ(at(30, 23), 34);
  EXPECT_EQ(at(34, 20), 0);  // 0.4 m, beyond the inflation radius
}

double DistanceToObstacle(const Vec2& p, const Obstacle& o) {
  using geometry_internal::P2;
  using geometry_internal::SegmentDistance2;
  const P2<double> q{p.x, p.y};
  switch (o.type) {
    case Obstacle::Type::kPoint:
      return std::hypot(p.x - o.position.x, p.y - o.position.y);
    case Obstacle::Type::kCircle:
      return std::max(
          0.0, std::hypot(p.x - o.position.x, p.y - o.position.y) - o.radius);
    case Obstacle::Type::kSegment:
      return std::sqrt(SegmentDistance2(q, P2<double>{o.start.x, o.start.y},
                                        P2<double>{o.end.x, o.end.y}));
    case Obstacle::Type::kPolygon: {
      bool inside = true;
      double d = kInf;
      const size_t n = o.vertices.size();
      for (size_t k = 0; k < n; ++k) {
        const Vec2& a = o.vertices[k];
        const Vec2& b = o.vertices[(k + 1) % n];
        inside =
            inside &&
            (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) >= -1e-12;
        d = std::min(d, std::sqrt(SegmentDistance2(q, P2<double>{a.x, a.y},
                                                   P2<double>{b.x, b.y})));
      }
      return inside ? 0.0 : d;
    }
  }
  return kInf;
}

TEST(ExtractionTest, ShapesCoverEveryCellWithinOneCell) {
  const double res = 0.05;
  std::vector<Vec2> cells;
  auto cell = [&](int i, int j) {
    cells.push_back({(i + 0.5) * res, (j + 0.5) * res});
  };
  for (int i = 0; i < 30; ++i) cell(i, 0);   // a wall, 1.5 m
  for (int j = 1; j < 12; ++j) cell(29, j);  // ... turning a corner
  for (int i = 40; i < 44; ++i)              // a blob (a cylinder)
    for (int j = 10; j < 14; ++j) cell(i, j);
  cell(60, 60);                                           // a lone cell
  for (int k = 0; k < 10; ++k) cell(70 + k, 20 + k / 2);  // a slanted line
  const std::vector<Obstacle> shapes = ExtractObstacles(cells, res, 1.0);
  for (const Vec2& c : cells) {
    double d = kInf;
    for (const Obstacle& o : shapes) d = std::min(d, DistanceToObstacle(c, o));
    EXPECT_LE(d, res) << c.x << ", " << c.y;
  }
  // 86 cells, few shapes: the wall in two pieces (it is longer than 1 m), its
  // corner, the blob, the lone cell, the slanted line.
  EXPECT_LE(shapes.size(), 8u);
  EXPECT_GE(shapes.size(), 5u);
  int points = 0, segments = 0, polygons = 0;
  for (const Obstacle& o : shapes) {
    points += o.type == Obstacle::Type::kPoint;
    segments += o.type == Obstacle::Type::kSegment;
    polygons += o.type == Obstacle::Type::kPolygon;
  }
  EXPECT_EQ(points, 1);
  EXPECT_GE(segments, 2);
  EXPECT_GE(polygons, 1);  // the blob at least
}

// The extraction of random cell sets still covers every cell.
TEST(ExtractionTest, CoverageOnRandomCells) {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> ij(0, 39);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Vec2> cells;
    std::vector<bool> used(1600, false);
    for (int k = 0; k < 150; ++k) {
      const int i = ij(rng), j = ij(rng);
      if (used[j * 40 + i]) continue;
      used[j * 40 + i] = true;
      cells.push_back({(i + 0.5) * 0.05, (j + 0.5) * 0.05});
    }
    const std::vector<Obstacle> shapes = ExtractObstacles(cells, 0.05, 0.5);
    for (const Vec2& c : cells) {
      double d = kInf;
      for (const Obstacle& o : shapes)
        d = std::min(d, DistanceToObstacle(c, o));
      EXPECT_LE(d, 0.05);
    }
    EXPECT_LT(shapes.size(), cells.size());
  }
}

// Closed loop with the laser and the costmap: a wall of circles beside the
// corridor; every planner sees it only through the costmap.
TEST(PerceptionTest, ClosedLoopSeesThroughTheCostmap) {
  Scenario sc = PerceivedLine(4.0, 30.0);
  for (int k = 0; k < 5; ++k)
    sc.problem.obstacles.push_back(Circle(1.0 + 0.5 * k, 0.8, 0.1));
  for (const char* planner : {"teb", "teb_vs", "dwa"}) {
    for (bool extract : {false, true}) {
      sc.problem.config.simulation.extract_obstacles = extract;
      StatusOr<RunResult> r = Simulate(sc, planner, 1);
      ASSERT_TRUE(r.ok()) << planner;
      EXPECT_TRUE(r->metrics.reached) << planner << " " << extract;
      EXPECT_EQ(r->metrics.collisions, 0) << planner;
      // It saw something, and not the five exact circles.
      int most = 0;
      for (const TraceSample& s : r->trace)
        most = std::max(most, s.obstacles_seen);
      EXPECT_GT(most, 0) << planner;
      if (std::string(planner) != "dwa") {
        if (extract) {
          EXPECT_LE(most, 10) << planner;
        } else {
          EXPECT_GT(most, 5) << planner;
        }
      }
    }
  }
}

// A costmap fuller than a plan may take (ProblemLimits::kMaxObstacles,
// 10000): a static map occupied everywhere fills the 6 m window's 14400
// cells; TEB's and DWA's lists are cut to the 10000 nearest cells, to the
// robot (TEB) and to the window's centre (DWA), no farther cell kept before a
// nearer one.
TEST(PerceptionTest, ObstacleListsAreCutToTheTenThousandNearest) {
  Problem world;
  MapSpec map;
  map.resolution = 0.05;
  map.origin = {0.0, 0.0};
  map.width = map.height = 200;  // 10 m
  map.data.assign(200 * 200, 100);
  world.map = map;
  world.config.simulation.perception = true;
  world.config.simulation.costmap_obstacles_behind_robot_dist = 100.0;
  Perception perception(world, nullptr, 1);
  const Pose2 robot(5.02, 4.97, 0.3);
  const Pose2 identity(0.0, 0.0, 0.0);
  perception.Sense(0.0, robot, robot, identity);
  const std::vector<Vec2> cells = perception.costmap().LethalCells();
  ASSERT_EQ(cells.size(), 14400u);
  auto sorted_distances = [](std::vector<double> d) {
    std::sort(d.begin(), d.end());
    return d;
  };
  std::vector<double> all;
  for (const Vec2& c : cells)
    all.push_back(std::hypot(c.x - robot.x(), c.y - robot.y()));
  all = sorted_distances(all);
  all.resize(ProblemLimits::kMaxObstacles);

  const std::vector<Obstacle> teb = perception.ForTeb(identity, robot, 0.0);
  ASSERT_EQ(teb.size(), ProblemLimits::kMaxObstacles);
  std::vector<double> kept;
  for (const Obstacle& o : teb) {
    EXPECT_EQ(o.type, Obstacle::Type::kPoint);
    kept.push_back(
        std::hypot(o.position.x - robot.x(), o.position.y - robot.y()));
  }
  EXPECT_EQ(sorted_distances(kept), all);

  const std::vector<Obstacle> dwa = perception.ForDwa(identity);
  ASSERT_EQ(dwa.size(), ProblemLimits::kMaxObstacles);
  const RollingCostmap& cm = perception.costmap();
  const double half = 0.5 * cm.size() * cm.resolution();
  const Vec2 centre{cm.origin().x + half, cm.origin().y + half};
  std::vector<double> window, dwa_kept;
  for (const Vec2& c : cells)
    window.push_back(std::hypot(c.x - 0.5 * cm.resolution() - centre.x,
                                c.y - 0.5 * cm.resolution() - centre.y));
  window = sorted_distances(window);
  window.resize(ProblemLimits::kMaxObstacles);
  for (const Obstacle& o : dwa) {
    ASSERT_EQ(o.vertices.size(), 4u);
    dwa_kept.push_back(
        std::hypot(o.vertices[0].x - centre.x, o.vertices[0].y - centre.y));
  }
  dwa_kept = sorted_distances(dwa_kept);
  ASSERT_EQ(dwa_kept.size(), window.size());
  for (size_t i = 0; i < window.size(); ++i)
    EXPECT_NEAR(dwa_kept[i], window[i], 1e-9) << i;
  // Below the limit nothing is cut.
  world.config.simulation.costmap_size = 4.0;  // 6400 cells
  Perception small(world, nullptr, 1);
  small.Sense(0.0, robot, robot, identity);
  EXPECT_EQ(small.ForTeb(identity, robot, 0.0).size(), 6400u);
  EXPECT_EQ(small.ForDwa(identity).size(), 6400u);
}

// Closed loop with an obstacle ON the path: a circle on the straight global
// path between start and goal, seen only through the laser and the costmap.
// TEB and TEB-VS (cells or extracted shapes) see it from the start, go round
// it with clearance and reach the goal. DWA, as dwa_local_planner, follows the
// path up to the obstacle and stops there without touching it (move_base's
// global planner would replan round it); given such a path round it, it
// passes with clearance too.
TEST(PerceptionTest, ClosedLoopAvoidsAnObstacleOnThePath) {
  Scenario sc = PerceivedLine(5.0, 40.0);
  sc.problem.config.robot.footprint.type = FootprintSpec::Type::kCircle;
  sc.problem.config.robot.footprint.radius = 0.2;
  sc.problem.obstacles.push_back(Circle(2.5, 0.0, 0.25));
  // The widest lateral offset of the robot while passing the circle.
  auto widest = [](const RunResult& r) {
    double w = 0.0;
    for (const TraceSample& s : r.trace) {
      if (std::abs(s.pose.x() - 2.5) < 0.1)
        w = std::max(w, std::abs(s.pose.y()));
    }
    return w;
  };
  for (const char* planner : {"teb", "teb_vs"}) {
    for (bool extract : {false, true}) {
      sc.problem.config.simulation.extract_obstacles = extract;
      StatusOr<RunResult> r = Simulate(sc, planner, 1);
      ASSERT_TRUE(r.ok()) << planner;
      EXPECT_TRUE(r->metrics.reached) << planner << " " << extract;
      EXPECT_EQ(r->metrics.collisions, 0) << planner;
      ASSERT_TRUE(r->metrics.min_clearance.has_value());
      // Most of min_obstacle_dist (0.5 m; measured 0.53-0.58 m).
      EXPECT_GT(*r->metrics.min_clearance, 0.4) << planner << " " << extract;
      // Seen from the start (2.25 m ahead, within obstacle_range), and
      // passed to one side: the circle's radius plus the robot's.
      EXPECT_GT(r->trace.front().obstacles_seen, 0) << planner;
      EXPECT_GT(widest(*r), 0.45 + kMinClearance) << planner << " " << extract;
    }
  }
  sc.problem.config.simulation.extract_obstacles = false;
  StatusOr<RunResult> dwa = Simulate(sc, "dwa", 1);
  ASSERT_TRUE(dwa.ok());
  EXPECT_EQ(dwa->metrics.outcome, Outcome::kTimeout);
  EXPECT_EQ(dwa->metrics.collisions, 0);
  EXPECT_GT(*dwa->metrics.min_clearance, kMinClearance);
  EXPECT_GT(dwa->trace.front().obstacles_seen, 0);
  EXPECT_GT(dwa->trace.back().pose.x(), 1.5);  // drove up to it
  sc.global_path = {{0.0, 0.0}, {1.8, 0.6}, {3.2, 0.6}, {5.0, 0.0}};
  dwa = Simulate(sc, "dwa", 1);
  ASSERT_TRUE(dwa.ok());
  EXPECT_TRUE(dwa->metrics.reached);
  EXPECT_GT(*dwa->metrics.min_clearance, kMinClearance);
  EXPECT_GT(widest(*dwa), 0.45 + kMinClearance);
}

// A circle crossing in front of a standing laser at constant velocity: its
// track's velocity within 10% after the fitting window; a standing circle's
// track does not move.
TEST(TrackerTest, ConstantVelocityWithinTenPercent) {
  Problem p;
  Obstacle m = Circle(2.0, -1.0, 0.2);
  m.dynamic = true;
  m.velocity = {-0.1, 0.5};
  p.obstacles.push_back(m);
  p.obstacles.push_back(Circle(1.0, 1.5, 0.15));
  StatusOr<std::shared_ptr<const CollisionScene>> scene =
      CollisionScene::Build(p);
  ASSERT_TRUE(scene.ok());
  SimulationOptions sim;  // the Hokuyo defaults, tracker defaults
  std::mt19937_64 rng(3);
  ObstacleTracker tracker(sim);
  const Pose2 laser(0.0, 0.0, 0.0);
  for (int k = 0; k <= 30; ++k) {
    const double t = 0.1 * k;
    tracker.Update(Scan(sim, scene->get(), laser, t, &rng), laser, t);
  }
  int moving = 0, still = 0;
  for (const Track& tr : tracker.tracks()) {
    if (tr.moving) {
      ++moving;
      EXPECT_NEAR(tr.velocity.x, -0.1, 0.1 * 0.51);
      EXPECT_NEAR(tr.velocity.y, 0.5, 0.1 * 0.51);
      EXPECT_NEAR(
          std::hypot(tr.velocity.x, tr.velocity.y) / std::hypot(0.1, 0.5), 1.0,
          0.1);
      // Where the circle is at t = 3: (1.7, 0.5); the centroid of the seen
      // arc lies on the near side, within the radius.
      EXPECT_NEAR(tr.position.x, 1.7, 0.25);
      EXPECT_NEAR(tr.position.y, 0.5, 0.25);
    } else {
      ++still;
      EXPECT_LT(std::hypot(tr.velocity.x, tr.velocity.y), 0.1);
    }
  }
  EXPECT_EQ(moving, 1);
  EXPECT_EQ(still, 1);
}

// A full-circle laser's beams run from -180 to +180 degrees: a circle
// passing behind the laser, across that seam, is seen by the first and the
// last beams of a scan. It stays one track, and its velocity stays within 10%
// while it crosses (split in two, each half's centroid slid along the circle
// and the halves' tracks swapped; the velocity was off by far more).
TEST(TrackerTest, ObstacleCrossingTheScansSeamIsOneTrack) {
  Problem p;
  // A small circle: the centroid of the arc a laser sees lies on its near
  // side and turns with the bearing, which biases the fitted velocity in
  // proportion to the radius (0.2 m: 0.44-0.45 m/s instead of 0.5).
  Obstacle m = Circle(-1.5, -1.0, 0.1);
  m.dynamic = true;
  m.velocity = {0.0, 0.5};  // crosses y = 0 behind the laser at t = 2 s
  p.obstacles.push_back(m);
  StatusOr<std::shared_ptr<const CollisionScene>> scene =
      CollisionScene::Build(p);
  ASSERT_TRUE(scene.ok());
  SimulationOptions sim;
  sim.laser_fov = 2.0 * kPi;
  sim.laser_beams = 360;
  std::mt19937_64 rng(5);
  ObstacleTracker tracker(sim);
  const Pose2 laser(0.0, 0.0, 0.0);
  int checked = 0;
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.1 * k;
    tracker.Update(Scan(sim, scene->get(), laser, t, &rng), laser, t);
    if (t < 1.45 || t > 2.75) continue;  // seen a window long, then crossing
    ASSERT_EQ(tracker.tracks().size(), 1u) << t;
    const Track& tr = tracker.tracks()[0];
    EXPECT_TRUE(tr.moving) << t;
    EXPECT_NEAR(tr.velocity.x, 0.0, 0.05) << t;
    EXPECT_NEAR(tr.velocity.y, 0.5, 0.05) << t;
    EXPECT_NEAR(tr.position.y, -1.0 + 0.5 * t, 0.1) << t;
    ++checked;
  }
  EXPECT_EQ(checked, 13);
}

// examples/crossing_scenario.json seen through the laser: with the tracker,
// TEB and TEB-VS predict the crossing circle and pass it (as cells only,
// standing still, they ran into it in 5 of 5 seeds: docs/simulation.md).
TEST(TrackerTest, CrossingScenarioIsPassedWithTracking) {
  StatusOr<Scenario> sc = LoadScenarioFile(std::string(TEBVS_SOURCE_DIR) +
                                           "/examples/crossing_scenario.json");
  ASSERT_TRUE(sc.ok()) << sc.status().message();
  sc->problem.config.simulation.perception = true;
  sc->problem.config.simulation.track_obstacles = true;
  for (const char* planner : {"teb", "teb_vs"}) {
    StatusOr<RunResult> r = Simulate(*sc, planner, 1);
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(r->metrics.reached) << planner;
    EXPECT_EQ(r->metrics.collisions, 0) << planner;
    bool saw_obstacles = false;
    for (const TraceSample& s : r->trace) saw_obstacles |= s.obstacles_seen > 0;
    EXPECT_TRUE(saw_obstacles);
  }
}

// The perception and odometry options are read from the scenario's
// simulation section; bad values name their JSON path.
TEST(PerceptionTest, ScenarioOptionsAndTheirErrors) {
  const std::string head = testing::kScenarioHead;
  StatusOr<Scenario> ok =
      ParseScenario(head + R"({"noise": {"odometry": true, "odom_slip_time": 2},
                 "perception": {"perception": true, "laser_beams": 360}}})");
  ASSERT_TRUE(ok.ok()) << ok.status().message();
  EXPECT_TRUE(ok->problem.config.simulation.odometry);
  EXPECT_EQ(ok->problem.config.simulation.odom_slip_time, 2.0);
  EXPECT_TRUE(ok->problem.config.simulation.perception);
  EXPECT_EQ(ok->problem.config.simulation.laser_beams, 360);
  StatusOr<Scenario> beams =
      ParseScenario(head + R"({"perception": {"laser_beams": 0}}})");
  ASSERT_FALSE(beams.ok());
  EXPECT_NE(beams.status().message().find(
                "/simulation/perception/laser_beams: must be an integer >= 1"),
            std::string::npos)
      << beams.status().message();
  StatusOr<Scenario> key =
      ParseScenario(head + R"({"perception": {"lasr_fov": 1}}})");
  ASSERT_FALSE(key.ok());
  EXPECT_NE(key.status().message().find(
                "/simulation/perception/lasr_fov: unknown key"),
            std::string::npos);
  StatusOr<Scenario> slip =
      ParseScenario(head + R"({"noise": {"odom_slip_time": 0}}})");
  ASSERT_FALSE(slip.ok());
  EXPECT_NE(slip.status().message().find("/simulation/noise/odom_slip_time"),
            std::string::npos);
  PlannerConfig c;
  c.simulation.costmap_resolution = 0.001;  // 6000 cells a side
  const Status big = ValidateConfig(c);
  ASSERT_FALSE(big.ok());
  EXPECT_NE(big.message().find("/simulation/perception/costmap_size"),
            std::string::npos);
}

}  // namespace
}  // namespace tebvs

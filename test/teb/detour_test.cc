// The detour search a cold band without initial_path starts along: when it
// runs, that its path keeps its clearance (checked against exact distances
// recomputed here), and when it gives up.
#include "teb/detour.h"

#include <gtest/gtest.h>

#include <cmath>

#include "collision/scene.h"
#include "core/geometry.h"
#include "core/json_io.h"

namespace tebvs {
namespace {

Problem WithObstacles(const std::string& obstacles) {
  StatusOr<Problem> p = ParseProblem(
      R"({"start": {"x": 0, "y": 0, "theta": 0}, "goal": {"x": 4, "y": 0, "theta": 0},
          "robot": {"footprint": {"type": "circle", "radius": 0.2}},
          "obstacles": [)" +
      obstacles + "]}");
  EXPECT_TRUE(p.ok()) << p.status().message();
  return *p;
}

DetourOptions Options(double blocked = 0.2, double wanted = 0.4) {
  DetourOptions o;
  o.blocked = blocked;
  o.wanted = wanted;
  return o;
}

// Smallest exact distance from the polyline to the problem's obstacles at
// t = 0, 100 samples per segment.
double PathClearance(const std::vector<Vec2>& path, const CollisionScene& s) {
  const ConvexShape point{{Vec2{0, 0}}, 0.0};
  double best = 1e9;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    for (int k = 0; k <= 100; ++k) {
      const double f = k / 100.0;
      const double q[3] = {path[i].x + f * (path[i + 1].x - path[i].x),
                           path[i].y + f * (path[i + 1].y - path[i].y), 0.0};
      for (int j = 0; j < s.size(); ++j)
        best = std::min(best, SignedDistance(q, point, s.obstacle(j).shape));
    }
  }
  return best;
}

double Length(const std::vector<Vec2>& path) {
  double l = 0;
  for (size_t i = 0; i + 1 < path.size(); ++i)
    l += std::hypot(path[i + 1].x - path[i].x, path[i + 1].y - path[i].y);
  return l;
}

TEST(InscribedRadius, PerFootprint) {
  FootprintSpec spec;
  spec.type = FootprintSpec::Type::kPoint;
  EXPECT_DOUBLE_EQ(InscribedRadius(Footprint::From(spec)), 0.0);
  spec.type = FootprintSpec::Type::kCircle;
  spec.radius = 0.3;
  EXPECT_NEAR(InscribedRadius(Footprint::From(spec)), 0.3, 1e-6);
  spec.type = FootprintSpec::Type::kPolygon;
  spec.vertices = {{-0.3, -0.2}, {0.5, -0.2}, {0.5, 0.25}, {-0.3, 0.25}};
  EXPECT_NEAR(InscribedRadius(Footprint::From(spec)), 0.2, 1e-12);
  spec.type = FootprintSpec::Type::kTwoCircles;
  spec.front_offset = 0.2;
  spec.front_radius = 0.25;
  spec.rear_offset = 0.1;
  spec.rear_radius = 0.15;
  // Front circle centred 0.2 ahead, radius 0.25: the origin is 0.05 inside.
  EXPECT_NEAR(InscribedRadius(Footprint::From(spec)), 0.05, 1e-12);
}

TEST(SearchDetour, ClearLineIsNotSearched) {
  // 0.35 m beside the line: the band bends away by itself.
  const Problem p = WithObstacles(
      R"({"type": "circle", "center": [2, 0.55], "radius": 0.2})");
  auto scene = CollisionScene::Build(p).value();
  const DetourResult r = SearchDetour(*scene, {0, 0}, {4, 0}, Options());
  EXPECT_FALSE(r.blocked);
  EXPECT_TRUE(r.path.empty());
  EXPECT_EQ(r.cells_evaluated, 0);
}

// A point robot (inscribed radius 0) passing 0.1 m from a point: clear, and
// the band's own terms keep it off (reference_B's slalom).
TEST(SearchDetour, PointRobotBesideAPointIsNotBlocked) {
  const Problem p = WithObstacles(R"({"type": "point", "position": [2, 0.1]})");
  auto scene = CollisionScene::Build(p).value();
  const DetourResult r =
      SearchDetour(*scene, {0, 0}, {4, 0}, Options(0.0, 0.2));
  EXPECT_FALSE(r.blocked);
  EXPECT_TRUE(r.path.empty());
  // Through it, it is.
  EXPECT_TRUE(
      SearchDetour(*scene, {0, 0.1}, {4, 0.1}, Options(0.0, 0.2)).blocked);
}

class BlockedLineTest : public ::testing::TestWithParam<const char*> {};

// Each obstacle type on the line: a path around it from start to goal that
// keeps at least `blocked` (0.2) everywhere, no longer than going round at
// the wanted distance.
TEST_P(BlockedLineTest, PathGoesAroundAndKeepsItsClearance) {
  const Problem p = WithObstacles(GetParam());
  auto scene = CollisionScene::Build(p).value();
  const DetourResult r = SearchDetour(*scene, {0, 0}, {4, 0}, Options());
  EXPECT_TRUE(r.blocked);
  ASSERT_GE(r.path.size(), 3u);
  EXPECT_DOUBLE_EQ(r.path.front().x, 0.0);
  EXPECT_DOUBLE_EQ(r.path.front().y, 0.0);
  EXPECT_DOUBLE_EQ(r.path.back().x, 4.0);
  EXPECT_DOUBLE_EQ(r.path.back().y, 0.0);
  // Shortcuts may cut half a cell (0.025 m) into what the grid path kept.
  EXPECT_GE(PathClearance(r.path, *scene), 0.2 - 0.025);
  EXPECT_LT(Length(r.path), 6.0);
  EXPECT_LE(r.path.size(), 8u);  // shortened, not the raw grid path
}

INSTANTIATE_TEST_SUITE_P(
    EachType, BlockedLineTest,
    ::testing::Values(
        R"({"type": "point", "position": [2.0, 0.0]})",
        R"({"type": "circle", "center": [2.0, 0.05], "radius": 0.3})",
        R"({"type": "segment", "start": [2.0, -0.6], "end": [2.0, 0.5]})",
        R"({"type": "polygon", "vertices": [[1.7, -0.4], [2.3, -0.4], [2.3, 0.3], [1.7, 0.3]]})",
        R"({"type": "circle", "center": [1.5, 0.3], "radius": 0.25},
           {"type": "circle", "center": [2.5, -0.3], "radius": 0.25})"));

// A point robot and a segment across its line: the segment has no width, the
// grid still may not step through it.
TEST(SearchDetour, PointRobotDoesNotStepThroughASegment) {
  const Problem p = WithObstacles(
      R"({"type": "segment", "start": [2.0, -1.0], "end": [2.0, 1.0]})");
  auto scene = CollisionScene::Build(p).value();
  const DetourResult r =
      SearchDetour(*scene, {0, 0}, {4, 0}, Options(0.0, 0.1));
  ASSERT_GE(r.path.size(), 3u);
  EXPECT_GT(PathClearance(r.path, *scene), 0.0);
  double max_y = 0;
  for (const Vec2& q : r.path) max_y = std::max(max_y, std::abs(q.y));
  EXPECT_GT(max_y, 1.0);  // around an end of the segment
}

// A cell coarser than the wanted clearance (a point robot wanting none, or a
// coarse detour_resolution): the grid keeps clearances one cell beyond the
// impassable band, so there is still a way round. (Capped at `wanted`, every
// cell had counted as blocked and no path came back.)
TEST(SearchDetour, CellCoarserThanTheWantedClearance) {
  const Problem p = WithObstacles(
      R"({"type": "polygon", "vertices": [[1.8, -0.3], [2.2, -0.3], [2.2, 0.3], [1.8, 0.3]]})");
  auto scene = CollisionScene::Build(p).value();
  for (double res : {0.05, 0.3}) {
    DetourOptions o = Options(0.0, 0.0);
    o.resolution = res;
    const DetourResult r = SearchDetour(*scene, {0, 0}, {4, 0}, o);
    EXPECT_TRUE(r.blocked);
    ASSERT_GE(r.path.size(), 3u) << res;
    EXPECT_GT(PathClearance(r.path, *scene), 0.0) << res;
  }
  DetourOptions o = Options(0.2, 0.4);
  o.resolution = 0.5;
  const DetourResult r = SearchDetour(*scene, {0, 0}, {4, 0}, o);
  ASSERT_GE(r.path.size(), 3u);
  EXPECT_GE(PathClearance(r.path, *scene), 0.2);  // shortcuts checked exactly
}

TEST(SearchDetour, NoPathThroughAWallAcrossTheWindow) {
  const Problem p = WithObstacles(
      R"({"type": "polygon", "vertices": [[1.9, -50], [2.1, -50], [2.1, 50], [1.9, 50]]})");
  auto scene = CollisionScene::Build(p).value();
  const DetourResult r = SearchDetour(*scene, {0, 0}, {4, 0}, Options());
  EXPECT_TRUE(r.blocked);
  EXPECT_TRUE(r.path.empty());
}

TEST(SearchDetour, NoSearchFromInsideAnObstacle) {
  const Problem p =
      WithObstacles(R"({"type": "circle", "center": [0.1, 0], "radius": 0.5})");
  auto scene = CollisionScene::Build(p).value();
  const DetourResult r = SearchDetour(*scene, {0, 0}, {4, 0}, Options());
  EXPECT_TRUE(r.blocked);
  EXPECT_TRUE(r.path.empty());
}

// Moving obstacles are the band's business (predicted along it), not the
// search's.
TEST(SearchDetour, MovingObstaclesAreIgnored) {
  const Problem p = WithObstacles(
      R"({"type": "circle", "center": [2, 0], "radius": 0.3, "velocity": [0, 0.5]})");
  auto scene = CollisionScene::Build(p).value();
  EXPECT_FALSE(SearchDetour(*scene, {0, 0}, {4, 0}, Options()).blocked);
}

// A window too large for max_cells is searched at a coarser resolution, not
// refused.
TEST(SearchDetour, CoarsensToStayWithinMaxCells) {
  const Problem p =
      WithObstacles(R"({"type": "circle", "center": [2, 0], "radius": 0.3})");
  auto scene = CollisionScene::Build(p).value();
  DetourOptions o = Options();
  o.max_cells = 2000;
  const DetourResult r = SearchDetour(*scene, {0, 0}, {4, 0}, o);
  ASSERT_GE(r.path.size(), 3u);
  EXPECT_GE(PathClearance(r.path, *scene), 0.2 - 0.1);
}

}  // namespace
}  // namespace tebvs

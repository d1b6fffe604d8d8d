// ValidateProblem: a problem built in code gets the errors (and JSON paths) a
// problem file gets, and the documented limits hold for both.
#include "core/validate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/json_io.h"

namespace tebvs {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

Problem Base() {
  Problem p;
  p.start.pose = Pose2(0, 0, 0);
  p.goal.pose = Pose2(3, 0, 0);
  return p;
}

// The message of ValidateProblem, "" when it passes.
std::string Error(const Problem& p) {
  Status s = ValidateProblem(p);
  return s.ok() ? "" : s.message();
}

TEST(ValidateProblem, ABaseProblemPasses) { EXPECT_EQ(Error(Base()), ""); }

TEST(ValidateProblem, ObstaclesNameTheirField) {
  Problem p = Base();
  Obstacle c;
  c.type = Obstacle::Type::kCircle;
  c.position = {kNan, 1};
  c.radius = 0.2;
  p.obstacles = {Obstacle(), Obstacle(), Obstacle(), c};
  EXPECT_EQ(Error(p), "/obstacles/3/center/0: must be finite, got nan");
  p.obstacles[3].position = {1, 1};
  p.obstacles[3].radius = -1;
  EXPECT_EQ(Error(p),
            "/obstacles/3/radius: must be > 0 and <= 1000000, got -1");
  Obstacle seg;
  seg.type = Obstacle::Type::kSegment;
  seg.start = seg.end = {1, 1};
  p.obstacles = {seg};
  EXPECT_EQ(Error(p), "/obstacles/0/end: must differ from start");
  Obstacle poly;
  poly.type = Obstacle::Type::kPolygon;
  poly.vertices = {{0, 0}, {2, 0}, {1, 0.2}, {2, 2}, {0, 2}};  // not convex
  p.obstacles = {poly};
  EXPECT_NE(Error(p).find("/obstacles/0/vertices: polygon must be convex"),
            std::string::npos);
  Obstacle far;
  far.position = {0, 1e155};
  p.obstacles = {far};
  EXPECT_EQ(Error(p),
            "/obstacles/0/position/1: must be within +-1000000 m, got 1e+155");
  Obstacle moving;
  moving.dynamic = true;
  moving.velocity = {1e9, 0};
  p.obstacles = {moving};
  EXPECT_NE(Error(p).find("/obstacles/0/velocity/0: must be finite and within"),
            std::string::npos);
}

TEST(ValidateProblem, PathsAndStartAreChecked) {
  Problem p = Base();
  p.via_points = {{1, 1}, {kNan, 0}};
  EXPECT_EQ(Error(p), "/via_points/1/0: must be finite, got nan");
  p = Base();
  p.initial_path = {{0, 0}, {1, kNan}, {3, 0}};
  EXPECT_EQ(Error(p), "/initial_path/1/1: must be finite, got nan");
  p.initial_path = {{0, 0}};
  EXPECT_EQ(Error(p), "/initial_path: expected at least 2 points, got 1");
  p = Base();
  p.goal.pose = Pose2(1e7, 0, 0);
  EXPECT_EQ(Error(p), "/goal/x: must be within +-1000000 m, got 10000000");
  p = Base();
  p.start.v = kNan;
  EXPECT_NE(Error(p).find("/start/v: must be finite"), std::string::npos);
}

TEST(ValidateProblem, LimitsOnCounts) {
  Problem p = Base();
  p.obstacles.assign(ProblemLimits::kMaxObstacles + 1, Obstacle());
  EXPECT_NE(Error(p).find("/obstacles: at most 10000 obstacles"),
            std::string::npos);
  p = Base();
  p.initial_path.assign(ProblemLimits::kMaxPathPoints + 1, Vec2{1, 1});
  EXPECT_NE(Error(p).find("/initial_path: at most 10000 points"),
            std::string::npos);
  p = Base();
  Obstacle poly;
  poly.type = Obstacle::Type::kPolygon;
  for (int k = 0; k < 1001; ++k)
    poly.vertices.push_back(
        {std::cos(k * 2 * M_PI / 1001), std::sin(k * 2 * M_PI / 1001)});
  p.obstacles = {poly};
  EXPECT_NE(Error(p).find("/obstacles/0/vertices: at most 1000 vertices"),
            std::string::npos);
  p = Base();
  p.config.robot.footprint.type = FootprintSpec::Type::kPolygon;
  p.config.robot.footprint.vertices = {{-1e6, -1e6}, {1e6, -1e6}, {0, 1e6}};
  EXPECT_NE(Error(p).find("/robot/footprint/vertices/0: the footprint must lie "
                          "within 100 m"),
            std::string::npos);
}

TEST(ValidateProblem, MapGridBeforeAnyCellIsRead) {
  Problem p = Base();
  MapSpec m;
  m.resolution = 0.05;
  m.width = 10;
  m.height = 10;
  m.data.assign(50, 0);  // shorter than width x height
  p.map = m;
  EXPECT_EQ(Error(p), "/map/data: expected width * height = 100 cells, got 50");
  p.map->data.assign(100, 0);
  EXPECT_EQ(Error(p), "");
  p.map->data[7] = 101;
  EXPECT_EQ(Error(p),
            "/map/data/7: expected an integer -1 (unknown) or 0..100, got 101");
  p.map->data[7] = 0;
  p.map->resolution = 0;
  EXPECT_NE(Error(p).find("/map/resolution: must be in [0.0001, 100] m"),
            std::string::npos);
  p.map->resolution = 1e300;
  EXPECT_NE(Error(p).find("/map/resolution"), std::string::npos);
  p.map->resolution = 50;
  p.map->width = p.map->height = 5000;
  p.map->data.assign(25000000, 0);
  EXPECT_NE(Error(p).find("/map/width: at most 16777216 cells"),
            std::string::npos);
}

TEST(ValidateProblem, AFileGetsTheSameErrorAsCode) {
  // The loader runs the same checks: the same message for the same field.
  StatusOr<Problem> loaded = ParseProblem(R"({
    "start": {"x": 0, "y": 0, "theta": 0}, "goal": {"x": 3, "y": 0, "theta": 0},
    "robot": {}, "obstacles": [{"type": "point", "position": [0, 1e155]}]})");
  ASSERT_FALSE(loaded.ok());
  Problem p = Base();
  Obstacle far;
  far.position = {0, 1e155};
  p.obstacles = {far};
  EXPECT_EQ(loaded.status().message(), Error(p));
}

}  // namespace
}  // namespace tebvs

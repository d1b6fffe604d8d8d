// ProblemToJson: a problem written out and read back is the same problem and
// plans the same result (replay of a live loop's or a simulation's cycle).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "admm/admm.h"
#include "collision/occupancy_map.h"
#include "core/json_io.h"
#include "teb/planner.h"

namespace tebvs {
namespace {

// The result without its timing.
std::string Plain(const Result& r) {
  nlohmann::json j = nlohmann::json::parse(ResultToJson(r));
  j["stats"].erase("solve_time_ms");
  return j.dump();
}

void ExpectRoundTrip(const Problem& p, const std::string& what) {
  const std::string text = ProblemToJson(p);
  StatusOr<Problem> back = ParseProblem(text);
  ASSERT_TRUE(back.ok()) << what << ": " << back.status().message();
  EXPECT_EQ(ProblemToJson(*back), text) << what;
  for (Method m : {Method::kTeb, Method::kTebVs}) {
    Problem a = p, b = *back;
    a.method = b.method = m;
    StatusOr<Result> ra = MakePlanner().Plan(a);
    StatusOr<Result> rb = MakePlanner().Plan(b);
    ASSERT_TRUE(ra.ok() && rb.ok()) << what;
    EXPECT_EQ(Plain(*ra), Plain(*rb)) << what << " " << MethodName(m);
  }
}

TEST(Replay, EveryExampleRoundTripsAndPlansTheSame) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(
           std::string(TEBVS_SOURCE_DIR) + "/examples")) {
    const std::string path = e.path().string();
    if (e.path().extension() != ".json" ||
        path.find("scenario") != std::string::npos ||
        path.find("experiment") != std::string::npos)
      continue;
    StatusOr<Problem> p = LoadProblemFile(path);
    ASSERT_TRUE(p.ok()) << path;
    ASSERT_TRUE(LoadMapFiles(&*p).ok()) << path;
    ExpectRoundTrip(*p, path);
    ++n;
  }
  EXPECT_GE(n, 10);
}

// Every kind of obstacle and footprint, moving obstacles, paths, options off
// their defaults, the split families and numbers that need all 17 digits.
TEST(Replay, EveryFieldSurvives) {
  Problem p;
  p.start.pose = Pose2(0.1, -0.2, 0.3);
  p.start.v = 0.1 / 3.0;
  p.start.omega = -0.05;
  p.goal.pose = Pose2(4.0, 1.0 / 3.0, -0.5);
  p.goal.v = 0.0;
  p.config.robot.footprint.type = FootprintSpec::Type::kTwoCircles;
  p.config.robot.footprint.front_offset = 0.2;
  p.config.robot.footprint.front_radius = 0.15;
  p.config.robot.footprint.rear_offset = -0.1;
  p.config.robot.footprint.rear_radius = 0.2;
  p.config.robot.max_vel_x = 0.55;
  p.config.trajectory.dt_ref = 0.25;
  p.config.trajectory.detour_search = false;
  p.config.optimization.no_inner_iterations = 4;
  p.config.admm.split = {"velocity", "kinematics"};
  p.via_points = {{2.0, 0.5}};
  p.initial_path = {{0.1, -0.2}, {2.0, 0.4}, {4.0, 1.0 / 3.0}};
  Obstacle point, circle, segment, polygon;
  point.position = {1.0, -1.0};
  circle.type = Obstacle::Type::kCircle;
  circle.position = {2.5, 1.5};
  circle.radius = 0.2;
  circle.dynamic = true;
  circle.velocity = {0.0, -0.1};
  segment.type = Obstacle::Type::kSegment;
  segment.start = {3.0, -1.0};
  segment.end = {3.2, -0.6};
  polygon.type = Obstacle::Type::kPolygon;
  polygon.vertices = {{1.0, 1.0}, {1.4, 1.0}, {1.2, 1.3}};
  p.obstacles = {point, circle, segment, polygon};
  MapSpec m;
  m.resolution = 0.5;
  m.origin = {-1.0, -3.0};
  m.width = 4;
  m.height = 2;
  m.data = {0, 100, -1, 0, 0, 0, 0, 100};
  p.map = m;
  p.method = Method::kTebVs;
  const std::string text = ProblemToJson(p);
  StatusOr<Problem> back = ParseProblem(text);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->start.v, p.start.v);  // bit for bit
  EXPECT_EQ(back->goal.pose.y(), p.goal.pose.y());
  EXPECT_EQ(back->obstacles, p.obstacles);
  EXPECT_EQ(*back->map, *p.map);
  EXPECT_EQ(back->via_points.size(), 1u);
  EXPECT_EQ(back->initial_path.size(), 3u);
  EXPECT_EQ(back->config.admm.split, p.config.admm.split);
  EXPECT_EQ(back->config.robot.footprint.type,
            FootprintSpec::Type::kTwoCircles);
  EXPECT_EQ(back->config.robot.footprint.rear_offset, -0.1);
  EXPECT_EQ(back->config.trajectory.dt_ref, 0.25);
  EXPECT_FALSE(back->config.trajectory.detour_search);
  EXPECT_EQ(back->config.optimization.no_inner_iterations, 4);
  EXPECT_EQ(back->method, Method::kTebVs);
  EXPECT_EQ(ProblemToJson(*back), text);
  ExpectRoundTrip(p, "every field");
}

}  // namespace
}  // namespace tebvs

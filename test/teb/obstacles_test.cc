// End-to-end planning with obstacles: each obstacle type, a polygon robot in a
// corridor, a map from a map_server YAML, a gap narrower than the robot, a
// moving obstacle, a start inside an obstacle, and BARN worlds with their
// global path as initial path. Checks use the returned band and exact distances
// recomputed here.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "admm/admm.h"
#include "collision/occupancy_map.h"
#include "collision/scene.h"
#include "core/json_io.h"
#include "teb/planner.h"

namespace tebvs {
namespace {

// A problem file with its map file read (a plan reads no files).
Problem Load(const std::string& path) {
  StatusOr<Problem> p = LoadProblemFile(path);
  EXPECT_TRUE(p.ok()) << p.status().message();
  if (!p.ok()) return Problem();
  const Status maps = LoadMapFiles(&*p);
  EXPECT_TRUE(maps.ok()) << maps.message();
  return *p;
}

// Smallest exact clearance of the returned poses (and 20 samples between each
// pair) to the problem's obstacles at the poses' times: an independent
// recomputation of min_clearance.
double RecomputedClearance(const Result& r, const Problem& p) {
  auto scene = CollisionScene::Build(p);
  EXPECT_TRUE(scene.ok());
  const Footprint fp = Footprint::From(p.config.robot.footprint);
  double best = 1e9;
  for (size_t i = 0; i + 1 < r.trajectory.size(); ++i) {
    const TrajectoryPoint& a = r.trajectory[i];
    const TrajectoryPoint& b = r.trajectory[i + 1];
    for (int k = 0; k <= 20; ++k) {
      const double f = k / 20.0;
      const Pose2 q(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y),
                    a.theta + f * NormalizeAngle(b.theta - a.theta));
      const double t = a.t + f * (b.t - a.t);
      for (int j = 0; j < (*scene)->size(); ++j) {
        best = std::min(best,
                        fp.SignedDistanceTo(q.data(), (*scene)->ShapeAt(j, t)));
      }
    }
  }
  return best;
}

void ExpectClearOf(const Result& r, const Problem& p) {
  ASSERT_TRUE(r.min_clearance.has_value());
  const double required = p.config.obstacles.min_obstacle_dist -
                          p.config.optimization.penalty_epsilon;
  EXPECT_TRUE(r.feasible) << r.message;
  EXPECT_NE(r.status, PlanStatus::kInfeasible);
  EXPECT_GE(*r.min_clearance, required);
  // Reported clearance: the exact minimum over poses and samples (ours samples
  // more finely than every 0.05 m, the recomputation 20 times per segment).
  EXPECT_NEAR(*r.min_clearance, RecomputedClearance(r, p), 2e-3);
  EXPECT_NEAR(
      r.violations.clearance,
      std::max(0.0, p.config.obstacles.min_obstacle_dist - *r.min_clearance),
      1e-12);
}

Problem OneObstacle(const std::string& obstacle_json) {
  const std::string text =
      R"({"start": {"x": 0, "y": 0, "theta": 0}, "goal": {"x": 4, "y": 0, "theta": 0},
    "robot": {"footprint": {"type": "circle", "radius": 0.2}, "max_vel_x": 0.5, "max_vel_theta": 1.0,
              "acc_lim_x": 0.5, "acc_lim_theta": 1.0},
    "obstacles": [)" +
      obstacle_json + R"(],
    "obstacle_options": {"min_obstacle_dist": 0.2, "inflation_dist": 0.35}})";
  StatusOr<Problem> p = ParseProblem(text);
  EXPECT_TRUE(p.ok()) << p.status().message();
  return *p;
}

class ObstacleTypeTest : public ::testing::TestWithParam<const char*> {};

// An obstacle 0.35 m beside the straight line, 0.15 m inside the wanted
// clearance: the band must bend away.
TEST_P(ObstacleTypeTest, BandKeepsItsDistance) {
  const Problem p = OneObstacle(GetParam());
  StatusOr<Result> r = Planner().Plan(p);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ExpectClearOf(*r, p);
  double deviation = 0;
  for (const auto& q : r->trajectory)
    deviation = std::max(deviation, std::abs(q.y));
  EXPECT_GT(deviation, 0.02);
}

INSTANTIATE_TEST_SUITE_P(
    EachType, ObstacleTypeTest,
    ::testing::Values(
        R"({"type": "point", "position": [2.0, 0.35]})",
        R"({"type": "circle", "center": [2.0, -0.55], "radius": 0.2})",
        R"({"type": "segment", "start": [2.0, 0.35], "end": [2.0, 1.35]})",
        R"({"type": "polygon", "vertices": [[1.8, 0.35], [2.2, 0.35], [2.2, 0.85], [1.8, 0.85]]})"));

// reference_B's slalom (points 0.1 m off the straight line): the obstacle
// terms act at the poses, so a segment may pass a point closer than
// min_obstacle_dist; obstacle_options.segment_clearance keeps it between the
// poses too, for both methods.
Problem Slalom(bool segments, Method method) {
  StatusOr<Problem> p = ParseProblem(
      R"({"start": {"x": 2, "y": 5, "theta": 0}, "goal": {"x": 9, "y": 5, "theta": 0},
    "robot": {"footprint": {"type": "point"}, "max_vel_x": 0.5, "max_vel_theta": 1.0,
              "acc_lim_x": 0.5, "acc_lim_theta": 1.0},
    "obstacles": [{"type": "point", "position": [3.5, 5.1]}, {"type": "point", "position": [4.7, 4.9]},
                  {"type": "point", "position": [5.9, 5.1]}, {"type": "point", "position": [7.1, 4.9]},
                  {"type": "point", "position": [8.2, 5.05]}],
    "obstacle_options": {"min_obstacle_dist": 0.2}})");
  EXPECT_TRUE(p.ok()) << p.status().message();
  p->config.obstacles.segment_clearance = segments;
  p->method = method;
  return *p;
}

TEST(Obstacles, SegmentClearanceKeepsTheDistanceBetweenPoses) {
  for (Method m : {Method::kTeb, Method::kTebVs}) {
    SCOPED_TRACE(MethodName(m));
    const Problem off = Slalom(false, m);
    const Problem on = Slalom(true, m);
    StatusOr<Result> a = MakePlanner().Plan(off);
    StatusOr<Result> b = MakePlanner().Plan(on);
    ASSERT_TRUE(a.ok()) << a.status().message();
    ASSERT_TRUE(b.ok()) << b.status().message();
    const double without = RecomputedClearance(*a, off);
    const double with = RecomputedClearance(*b, on);
    // Without: a segment passes a point at about a third of min_obstacle_dist
    // (0.070 m classic, 0.064 m TEB-VS); with: 0.100 and 0.176 m.
    EXPECT_LT(without, 0.08);
    EXPECT_GT(with, without + 0.025);
    if (m == Method::kTebVs) {
      EXPECT_GT(with, on.config.obstacles.min_obstacle_dist -
                          on.config.optimization.penalty_epsilon);
    }
    ASSERT_TRUE(b->min_clearance.has_value());
    EXPECT_NEAR(*b->min_clearance, with, 2e-3);
    EXPECT_GT(b->stats.cost.count("segment_obstacle"), 0u);
    EXPECT_EQ(a->stats.cost.count("segment_obstacle"), 0u);
  }
}

TEST(Obstacles, MovingObstacleIsAvoidedWhereItWillBe) {
  // On the path at t = 0, gone (2.25 m up) when the robot arrives after ~4.5 s:
  // no detour.
  const Problem p = OneObstacle(
      R"({"type": "circle", "center": [2.0, 0.0], "radius": 0.2, "velocity": [0.0, 0.5]})");
  StatusOr<Result> r = Planner().Plan(p);
  ASSERT_TRUE(r.ok());
  ExpectClearOf(*r, p);
  for (const auto& q : r->trajectory) EXPECT_LT(std::abs(q.y), 0.05);
  // Frozen at its start position it would be in the way.
  Problem frozen = p;
  frozen.config.obstacles.include_dynamic_obstacles = false;
  StatusOr<Result> f = Planner().Plan(frozen);
  ASSERT_TRUE(f.ok());
  double deviation = 0;
  for (const auto& q : f->trajectory)
    deviation = std::max(deviation, std::abs(q.y));
  EXPECT_TRUE(deviation > 0.1 || !f->feasible);
}

// examples/crossing_obstacle.json: a circle (radius 0.3) crosses the line at
// x = 2.5 going up at 0.45 m/s, its centre on the line at t = 5.6 s, just when
// a robot driving straight through at 0.5 m/s would be there. The band must
// wait for it (or pass behind it): collision-free at every sample between the
// poses at their times, and at x = 2.5 only after the obstacle's centre has
// crossed.
TEST(Obstacles, CrossingMovingObstacleIsWaitedFor) {
  const Problem p =
      Load(std::string(TEBVS_SOURCE_DIR) + "/examples/crossing_obstacle.json");
  StatusOr<Result> r = Planner().Plan(p);
  ASSERT_TRUE(r.ok());
  ExpectClearOf(*r, p);
  double crossing = -1;
  for (size_t i = 0; i + 1 < r->trajectory.size(); ++i) {
    const TrajectoryPoint& a = r->trajectory[i];
    const TrajectoryPoint& b = r->trajectory[i + 1];
    if (a.x <= 2.5 && b.x > 2.5) crossing = a.t;
  }
  EXPECT_GT(crossing, 2.5 / 0.45);
  // It waited rather than detoured.
  for (const auto& q : r->trajectory) EXPECT_LT(std::abs(q.y), 0.1);
  // The prediction refreshed after the last round is what made the band
  // collision-free: without the extra rounds the band waits, then jumps past
  // the obstacle in one long segment while the obstacle is there.
  Problem stale = p;
  stale.config.obstacles.dynamic_obstacle_extra_rounds = 0;
  StatusOr<Result> s = Planner().Plan(stale);
  ASSERT_TRUE(s.ok());
  EXPECT_FALSE(s->feasible);
  EXPECT_GT(r->stats.outer_iterations, s->stats.outer_iterations);
}

// The same obstacle types lying on the straight line, and no initial_path:
// the band starts along the detour search's path (teb/detour.h) and passes
// them. Without the search it stayed stuck in front (infeasible, for every
// type; tested with detour_search off).
class OnTheLineTest : public ::testing::TestWithParam<const char*> {};

TEST_P(OnTheLineTest, PassedWithoutInitialPath) {
  const Problem p = OneObstacle(GetParam());
  StatusOr<Result> r = Planner().Plan(p);
  ASSERT_TRUE(r.ok());
  ExpectClearOf(*r, p);
  Problem straight = p;
  straight.config.trajectory.detour_search = false;
  StatusOr<Result> s = Planner().Plan(straight);
  ASSERT_TRUE(s.ok());
  EXPECT_FALSE(s->feasible);
}

INSTANTIATE_TEST_SUITE_P(
    EachType, OnTheLineTest,
    ::testing::Values(
        R"({"type": "point", "position": [2.0, 0.0]})",
        R"({"type": "circle", "center": [2.0, 0.1], "radius": 0.3})",
        R"({"type": "segment", "start": [2.0, -0.5], "end": [2.0, 0.5]})",
        R"({"type": "polygon", "vertices": [[1.8, -0.3], [2.2, -0.3], [2.2, 0.3], [1.8, 0.3]]})"));

// From a room of the MRPB office map to the room above it, through two doors
// and the corridor, with no initial_path: the detour search's first window
// holds no way round, the three times wider one does.
TEST(Obstacles, RoomToRoomOnTheMrpbOfficeMap) {
  const std::string maps = std::string(TEBVS_SHARED_DIR) + "/datasets/maps";
  std::ifstream in(maps + "/mrpb_office01add/map.yaml");
  if (!in) GTEST_SKIP() << "no MRPB map";
  StatusOr<Problem> p = ParseProblem(
      R"({"start": {"x": -4.0, "y": -5.0, "theta": 0.0},
          "goal": {"x": -3.5, "y": 2.5, "theta": 0.0},
          "robot": {"footprint": {"type": "circle", "radius": 0.2}, "max_vel_x": 0.5,
                    "max_vel_theta": 1.0, "acc_lim_x": 0.5, "acc_lim_theta": 1.0},
          "map": {"yaml": "mrpb_office01add/map.yaml"},
          "obstacle_options": {"min_obstacle_dist": 0.2, "inflation_dist": 0.3}})",
      maps);
  ASSERT_TRUE(p.ok()) << p.status().message();
  ASSERT_TRUE(LoadMapFiles(&*p).ok());
  StatusOr<Result> r = Planner().Plan(*p);
  ASSERT_TRUE(r.ok());
  // Collision-free; the doors leave the 0.4 m robot about 0.1 m a side, less
  // than min_obstacle_dist.
  EXPECT_TRUE(r->feasible) << r->message;
  ASSERT_TRUE(r->min_clearance.has_value());
  EXPECT_GT(*r->min_clearance, 0.05);
  EXPECT_NEAR(*r->min_clearance, RecomputedClearance(*r, *p), 2e-3);
  EXPECT_GT(r->duration, 15.0);  // the way round, not the 7.5 m line
}

// Extra rounds are for stamps that drifted where a moving obstacle is
// associated with the band: one 50 m away, or one with a zero velocity (a
// static obstacle), adds none, though the band's later stamps move by more
// than dt_hysteresis.
TEST(Obstacles, FarOrStillMovingObstacleAddsNoRounds) {
  for (const char* velocity : {"[0.3, 0.0]", "[0.0, 0.0]"}) {
    const Problem p = OneObstacle(
        std::string(
            R"({"type": "circle", "center": [2.0, 50.0], "radius": 0.3, "velocity": )") +
        velocity + "}");
    StatusOr<Result> r = Planner().Plan(p);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->stats.outer_iterations,
              p.config.optimization.no_outer_iterations)
        << velocity;
  }
  const Problem still = OneObstacle(
      R"({"type": "circle", "center": [2.0, 50.0], "radius": 0.3, "velocity": [0.0, 0.0]})");
  EXPECT_FALSE(CollisionScene::Build(still).value()->obstacle(0).dynamic);
}

TEST(Obstacles, PolygonRobotInACorridor) {
  const Problem p = Load(std::string(TEBVS_SOURCE_DIR) +
                         "/examples/corridor_polygon_robot.json");
  StatusOr<Result> r = Planner().Plan(p);
  ASSERT_TRUE(r.ok());
  ExpectClearOf(*r, p);
}

TEST(Obstacles, MapServerMap) {
  const Problem p =
      Load(std::string(TEBVS_SOURCE_DIR) + "/examples/map_room.json");
  StatusOr<Result> r = Planner().Plan(p);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ExpectClearOf(*r, p);
}

TEST(Obstacles, PlannerKeepsItsSceneWhileObstaclesAndMapStayTheSame) {
  Problem p = Load(std::string(TEBVS_SOURCE_DIR) + "/examples/map_room.json");
  Planner planner;
  ASSERT_TRUE(planner.Plan(p).ok());
  const auto first = planner.scene();
  ASSERT_NE(first, nullptr);
  EXPECT_GT(first->num_map_boxes(), 0);
  p.start.pose = Pose2(0.7, 1.5, 0.0);  // the robot moved: same world
  ASSERT_TRUE(planner.Plan(p).ok());
  EXPECT_EQ(planner.scene(), first);
  Obstacle o;
  o.position = {4.0, 1.0};
  p.obstacles.push_back(o);  // the world changed
  ASSERT_TRUE(planner.Plan(p).ok());
  EXPECT_NE(planner.scene(), first);
  EXPECT_EQ(planner.scene()->size(), first->size() + 1);
}

// A shared scene (the class planner's bands) is used as if the planner had
// built it: kept while the data stay, the same plan as with its own scene,
// and replaced by its own when the world changes.
TEST(Obstacles, PlannerUsesASharedScene) {
  Problem p = Load(std::string(TEBVS_SOURCE_DIR) + "/examples/map_room.json");
  StatusOr<std::shared_ptr<const CollisionScene>> shared =
      CollisionScene::BuildIfAny(p);
  ASSERT_TRUE(shared.ok());
  Planner planner;
  planner.ShareScene(p, *shared);
  StatusOr<Result> with_shared = planner.Plan(p);
  ASSERT_TRUE(with_shared.ok());
  EXPECT_EQ(planner.scene(), *shared);
  StatusOr<Result> own = Planner().Plan(p);
  ASSERT_TRUE(own.ok());
  ASSERT_EQ(with_shared->trajectory.size(), own->trajectory.size());
  for (size_t i = 0; i < own->trajectory.size(); ++i) {
    EXPECT_EQ(with_shared->trajectory[i].x, own->trajectory[i].x);
    EXPECT_EQ(with_shared->trajectory[i].y, own->trajectory[i].y);
  }
  Obstacle o;
  o.position = {4.0, 1.0};
  p.obstacles.push_back(o);  // the world changed
  ASSERT_TRUE(planner.Plan(p).ok());
  EXPECT_NE(planner.scene(), *shared);
}

// A plan reads no files: a map still named by its YAML file is refused with
// the way to load it, before anything is planned.
TEST(Obstacles, PlanRefusesAMapThatIsNotLoaded) {
  StatusOr<Problem> p = LoadProblemFile(std::string(TEBVS_SOURCE_DIR) +
                                        "/examples/map_room.json");
  ASSERT_TRUE(p.ok());
  ASSERT_FALSE(p->map->yaml_path.empty());
  Planner planner;
  StatusOr<Result> r = planner.Plan(*p);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("/map/yaml: the map file"),
            std::string::npos);
  EXPECT_NE(r.status().message().find("LoadMapFiles()"), std::string::npos);
  EXPECT_EQ(planner.band().num_poses(), 0);
  ASSERT_TRUE(LoadMapFiles(&*p).ok());
  EXPECT_TRUE(p->map->yaml_path.empty());
  EXPECT_TRUE(planner.Plan(*p).ok());
}

// With a scene version the caller stamps, the scene is kept while the version
// stays (no comparison: even a changed obstacle list is the caller's promise)
// and rebuilt when it changes; version 0 compares the data again.
TEST(Obstacles, SceneVersionTheCallerControls) {
  Problem p = Load(std::string(TEBVS_SOURCE_DIR) + "/examples/map_room.json");
  p.scene_version = 7;
  Planner planner;
  ASSERT_TRUE(planner.Plan(p).ok());
  const auto first = planner.scene();
  ASSERT_NE(first, nullptr);
  Obstacle o;
  o.position = {4.0, 1.0};
  p.obstacles.push_back(o);
  ASSERT_TRUE(planner.Plan(p).ok());
  EXPECT_EQ(planner.scene(), first);  // same version: kept as promised
  p.scene_version = 8;
  ASSERT_TRUE(planner.Plan(p).ok());
  const auto second = planner.scene();
  EXPECT_NE(second, first);
  EXPECT_EQ(second->size(), first->size() + 1);
  p.scene_version = 0;  // compared again: rebuilt once, then kept
  ASSERT_TRUE(planner.Plan(p).ok());
  const auto third = planner.scene();
  EXPECT_NE(third, second);
  ASSERT_TRUE(planner.Plan(p).ok());
  EXPECT_EQ(planner.scene(), third);
}

TEST(Obstacles, GridMapFromJson) {
  // 6 x 2 m at 0.1 m; a block of cells at x in [1.8, 2.2], y in [0.6, 1.0] next
  // to the line y = 0.4.
  nlohmann::json j =
      nlohmann::json::parse(R"({"start": {"x": 0.3, "y": 0.4, "theta": 0},
    "goal": {"x": 5.0, "y": 0.4, "theta": 0},
    "robot": {"footprint": {"type": "circle", "radius": 0.15}, "max_vel_x": 0.5, "max_vel_theta": 1.0,
              "acc_lim_x": 0.5, "acc_lim_theta": 1.0},
    "obstacle_options": {"min_obstacle_dist": 0.2, "inflation_dist": 0.3}})");
  std::vector<int> data(60 * 20, 0);
  for (int r = 6; r < 10; ++r)
    for (int c = 18; c < 22; ++c) data[r * 60 + c] = 100;
  j["map"] = {{"resolution", 0.1},
              {"origin", {0.0, 0.0}},
              {"width", 60},
              {"height", 20},
              {"data", data}};
  StatusOr<Problem> p = ParseProblem(j.dump());
  ASSERT_TRUE(p.ok()) << p.status().message();
  StatusOr<Result> r = Planner().Plan(*p);
  ASSERT_TRUE(r.ok());
  ExpectClearOf(*r, *p);
}

TEST(Obstacles, GapNarrowerThanTheRobotIsNotPassed) {
  const Problem p =
      Load(std::string(TEBVS_SOURCE_DIR) + "/examples/narrow_gap.json");
  StatusOr<Result> r = Planner().Plan(p);
  ASSERT_TRUE(r.ok());
  // Either reported infeasible, or a detour that never collides.
  if (r->feasible) {
    EXPECT_GE(RecomputedClearance(*r, p), 0.0);
  } else {
    EXPECT_EQ(r->status, PlanStatus::kInfeasible);
    EXPECT_LT(RecomputedClearance(*r, p), 0.0);
  }
  EXPECT_FALSE(r->trajectory.empty());
}

TEST(Obstacles, StartInsideAnObstacleIsInfeasibleButTriesToLeave) {
  const Problem p =
      Load(std::string(TEBVS_SOURCE_DIR) + "/examples/start_in_obstacle.json");
  StatusOr<Result> r = Planner().Plan(p);
  ASSERT_TRUE(r.ok());  // not an input error
  EXPECT_EQ(r->status, PlanStatus::kInfeasible);
  EXPECT_FALSE(r->feasible);
  ASSERT_GE(r->trajectory.size(), 3u);
  auto scene = CollisionScene::Build(p);
  const Footprint fp = Footprint::From(p.config.robot.footprint);
  auto clearance = [&](const TrajectoryPoint& q) {
    return (*scene)->Clearance(fp, Pose2(q.x, q.y, q.theta), q.t).distance;
  };
  EXPECT_LT(clearance(r->trajectory[0]), 0.0);
  EXPECT_GT(clearance(r->trajectory[2]),
            clearance(r->trajectory[0]));  // on its way out
  EXPECT_GT(clearance(r->trajectory.back()), 0.0);
  // The band's command comes back with the status; the command to send stops.
  EXPECT_GT(r->band_command.v, 0.0);
  EXPECT_FALSE(r->command.safe);
  EXPECT_EQ(r->command.v, 0.0);
  EXPECT_EQ(r->command.omega, 0.0);
  EXPECT_NE(r->command.reason.find("infeasible"), std::string::npos);
}

TEST(Obstacles, BarnWorldsWithTheirGlobalPath) {
  int solved = 0;
  for (int k = 0; k <= 27; k += 3) {
    const std::string path = std::string(TEBVS_SHARED_DIR) +
                             "/datasets/barn/barn_" + std::to_string(k) +
                             ".json";
    std::ifstream in(path);
    if (!in) GTEST_SKIP() << "no " << path;
    std::stringstream s;
    s << in.rdbuf();
    nlohmann::json scenario = nlohmann::json::parse(s.str());
    nlohmann::json problem = scenario["problem"];
    problem["initial_path"] = scenario["global_path"];
    problem["method"] = "teb";
    StatusOr<Problem> p = ParseProblem(problem.dump());
    ASSERT_TRUE(p.ok()) << path << ": " << p.status().message();
    StatusOr<Result> r = Planner().Plan(*p);
    ASSERT_TRUE(r.ok()) << path;
    SCOPED_TRACE(path);
    ExpectClearOf(*r, *p);
    solved += r->feasible ? 1 : 0;
  }
  EXPECT_EQ(solved, 10);
}

// The same ten worlds without their global path: the detour search finds the
// way through the field (over all 100 worlds, classic TEB comes back feasible
// in 16 without it and 99 with it; docs/design.md).
TEST(Obstacles, BarnWorldsWithoutAGlobalPath) {
  int solved = 0;
  for (int k = 0; k <= 27; k += 3) {
    const std::string path = std::string(TEBVS_SHARED_DIR) +
                             "/datasets/barn/barn_" + std::to_string(k) +
                             ".json";
    std::ifstream in(path);
    if (!in) GTEST_SKIP() << "no " << path;
    std::stringstream s;
    s << in.rdbuf();
    nlohmann::json problem = nlohmann::json::parse(s.str())["problem"];
    problem["method"] = "teb";
    StatusOr<Problem> p = ParseProblem(problem.dump());
    ASSERT_TRUE(p.ok()) << path << ": " << p.status().message();
    ASSERT_TRUE(p->initial_path.empty());
    StatusOr<Result> r = Planner().Plan(*p);
    ASSERT_TRUE(r.ok()) << path;
    SCOPED_TRACE(path);
    ExpectClearOf(*r, *p);
    solved += r->feasible ? 1 : 0;
  }
  EXPECT_EQ(solved, 10);
}

}  // namespace
}  // namespace tebvs

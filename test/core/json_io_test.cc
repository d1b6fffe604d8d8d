#include "core/json_io.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

namespace tebvs {
namespace {

const char* kMinimal = R"({"start": {"x": 0, "y": 0, "theta": 0},
                           "goal": {"x": 1, "y": 0, "theta": 0}, "robot": {}})";

TEST(ParseProblem, MinimalProblemTakesDefaults) {
  StatusOr<Problem> p = ParseProblem(kMinimal);
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_EQ(p->config.robot.max_vel_x, 0.4);
  EXPECT_EQ(p->config.robot.kinematics, Kinematics::kDiffDrive);
  EXPECT_EQ(p->method, Method::kTeb);
  EXPECT_EQ(p->goal.v, 0.0);
  EXPECT_TRUE(p->obstacles.empty());
}

TEST(ParseProblem, TheSpecExampleParses) {
  // The example of ../shared/spec/problem-format.md, verbatim.
  const char* spec = R"({
  "start": {"x": 2.0, "y": 5.0, "theta": 3.14159, "v": 0.0, "omega": 0.0},
  "goal":  {"x": 9.0, "y": 5.0, "theta": 0.0},
  "initial_path": [[2.0, 5.0], [5.5, 5.2], [9.0, 5.0]],
  "via_points": [[5.5, 6.0]],
  "robot": {
    "kinematics": "diff_drive",
    "footprint": {"type": "circle", "radius": 0.18},
    "max_vel_x": 0.4, "max_vel_x_backwards": 0.2, "max_vel_y": 0.0, "max_vel_theta": 0.3,
    "acc_lim_x": 0.5, "acc_lim_y": 0.5, "acc_lim_theta": 0.5,
    "min_turning_radius": 0.0, "wheelbase": 1.0
  },
  "obstacles": [
    {"type": "point", "position": [5.0, 5.3]},
    {"type": "circle", "center": [6.0, 4.0], "radius": 0.3, "velocity": [0.0, 0.1]},
    {"type": "segment", "start": [3.0, 6.0], "end": [4.0, 6.0]},
    {"type": "polygon", "vertices": [[7, 6], [8, 6], [8, 7], [7, 7]]}
  ],
  "map": {"resolution": 0.05, "origin": [0.0, 0.0], "width": 4, "height": 2,
          "data": [0, 0, 100, 0,  0, 0, 100, 0]},
  "method": "teb_vs",
  "trajectory": {"dt_ref": 0.3, "dt_hysteresis": 0.1, "min_samples": 3, "max_samples": 500},
  "obstacle_options": {"min_obstacle_dist": 0.5, "inflation_dist": 0.6},
  "optimization": {"no_inner_iterations": 5, "no_outer_iterations": 4, "penalty_epsilon": 0.05,
                   "weight_max_vel_x": 2, "weight_kinematics_nh": 1000, "weight_optimaltime": 1},
  "admm": {"rho": 10.0, "gamma": 10.0, "max_iterations": 30, "primal_tolerance": 1e-4,
           "dual_tolerance": 1e-4, "adaptive_rho": true, "split": ["velocity", "acceleration"]}
})";
  StatusOr<Problem> p = ParseProblem(spec);
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_EQ(p->start.pose.theta(), 3.14159);
  EXPECT_EQ(p->initial_path.size(), 3u);
  EXPECT_EQ(p->via_points[0].y, 6.0);
  EXPECT_EQ(p->config.robot.footprint.type, FootprintSpec::Type::kCircle);
  EXPECT_EQ(p->config.robot.footprint.radius, 0.18);
  ASSERT_EQ(p->obstacles.size(), 4u);
  EXPECT_TRUE(p->obstacles[1].dynamic);
  EXPECT_EQ(p->obstacles[1].velocity.y, 0.1);
  EXPECT_EQ(p->obstacles[3].vertices.size(), 4u);
  ASSERT_TRUE(p->map.has_value());
  EXPECT_EQ(p->map->data[2], 100);
  EXPECT_EQ(p->method, Method::kTebVs);
  EXPECT_EQ(p->config.admm.split.size(), 2u);
  EXPECT_EQ(p->config.obstacles.inflation_dist, 0.6);
}

TEST(ParseProblem, ErrorsNameTheJsonPath) {
  auto msg = [](const std::string& text) {
    return ParseProblem(text).status().message();
  };
  EXPECT_EQ(msg(R"({"goal": {"x": 1, "y": 0, "theta": 0}, "robot": {}})"),
            "/start: missing required field");
  EXPECT_EQ(msg(R"({"start": {"x": "a", "y": 0, "theta": 0},
                    "goal": {"x": 1, "y": 0, "theta": 0}, "robot": {}})"),
            "/start/x: expected a number, got string \"a\"");
  EXPECT_EQ(
      msg(R"({"start": {"x": 0, "y": 0, "theta": 0}, "goal": {"x": 1, "y": 0, "theta": 0},
                    "robot": {}, "obstacles": [{"type": "circle", "center": [0, 0], "radius": -1}]})"),
      "/obstacles/0/radius: must be > 0 and <= 1000000, got -1");
  EXPECT_EQ(
      msg(R"({"start": {"x": 0, "y": 0, "theta": 0}, "goal": {"x": 1, "y": 0, "theta": 0},
                    "robot": {"max_vel_xx": 1}})")
          .substr(0, 45),
      "/robot/max_vel_xx: unknown key (expected one ");
  EXPECT_EQ(msg(""),
            "invalid JSON: parse error at line 1, column 1: syntax error while "
            "parsing value - unexpected end of input; expected '[', '{', or a "
            "literal");
}

TEST(LoadProblemFile, PrefixesTheFileName) {
  EXPECT_EQ(LoadProblemFile("/nonexistent/p.json").status().message(),
            "/nonexistent/p.json: cannot open file");
}

TEST(ResultToJson, WritesTheSpecFields) {
  Result r;
  r.status = PlanStatus::kConverged;
  r.trajectory.push_back({0.0, 1, 2, 0.5, 0.3, 0, 0.1});
  r.duration = 2.5;
  r.violations.velocity = 0.01;
  r.stats.poses = 1;
  r.stats.cost["velocity"] = 0.5;
  const nlohmann::json j = nlohmann::json::parse(ResultToJson(r));
  EXPECT_EQ(j["status"], "converged");
  EXPECT_EQ(j["method"], "teb");
  EXPECT_EQ(j["trajectory"][0]["y"], 2.0);
  EXPECT_EQ(j["duration"], 2.5);
  EXPECT_TRUE(j["min_clearance"].is_null());
  EXPECT_EQ(j["violations"]["velocity"], 0.01);
  for (const char* k :
       {"angular_velocity", "acceleration", "angular_acceleration",
        "kinematics", "clearance", "turning_radius"}) {
    EXPECT_TRUE(j["violations"].contains(k)) << k;
  }
  for (const char* k : {"poses", "solve_time_ms", "outer_iterations",
                        "ceres_iterations", "admm_iterations"}) {
    EXPECT_TRUE(j["stats"].contains(k)) << k;
  }
  EXPECT_EQ(j["stats"]["cost"]["velocity"], 0.5);
  EXPECT_TRUE(j["admm_history"].is_array());
}

// solver_history: one object per LM step, every field written back as set;
// admm_iteration only for TEB-VS's x-steps.
TEST(ResultToJson, SolverHistoryRoundTrips) {
  Result r;
  r.stats.ceres_iterations = 3;
  r.stats.successful_steps = 2;
  r.solver_history = {{0, 1, 12.5, 2.5, 0.75, 1.0, true, 0},
                      {0, 2, 12.5, 0.0, 0.125, 3.0, false, 0},
                      {1, 1, 9.25, 3.25, 0.5, 1.5, true, 4}};
  const nlohmann::json j = nlohmann::json::parse(ResultToJson(r));
  EXPECT_EQ(j["stats"]["ceres_iterations"], 3);
  EXPECT_EQ(j["stats"]["successful_steps"], 2);
  const nlohmann::json& h = j["solver_history"];
  ASSERT_TRUE(h.is_array());
  ASSERT_EQ(h.size(), r.solver_history.size());
  for (size_t k = 0; k < h.size(); ++k) {
    const SolverIteration& s = r.solver_history[k];
    EXPECT_EQ(h[k]["round"], s.round);
    EXPECT_EQ(h[k]["iteration"], s.iteration);
    EXPECT_EQ(h[k].value("admm_iteration", 0), s.admm_iteration);
    EXPECT_EQ(h[k]["cost"], s.cost);
    EXPECT_EQ(h[k]["cost_change"], s.cost_change);
    EXPECT_EQ(h[k]["step_norm"], s.step_norm);
    EXPECT_EQ(h[k]["trust_region_radius"], s.trust_region_radius);
    EXPECT_EQ(h[k]["step_is_successful"], s.step_is_successful);
  }
  EXPECT_FALSE(h[0].contains("admm_iteration"));
  EXPECT_EQ(h[2]["admm_iteration"], 4);
  EXPECT_TRUE(
      nlohmann::json::parse(ResultToJson(Result()))["solver_history"].empty());
}

TEST(WriteFileAtomically, WritesWholeFileOrNothing) {
  const std::string path = ::testing::TempDir() + "/tebvs_atomic.json";
  ASSERT_TRUE(WriteFileAtomically(path, "{}\n").ok());
  std::ifstream in(path);
  std::string s((std::istreambuf_iterator<char>(in)),
                std::istreambuf_iterator<char>());
  EXPECT_EQ(s, "{}\n");
  EXPECT_FALSE(WriteFileAtomically("/nonexistent/dir/x.json", "{}").ok());
}

}  // namespace
}  // namespace tebvs

// teb_local_planner parameter files (core/ros_params.h) read with problems and
// scenarios: the files of test/data/ros_params/ (written after the documented
// keys of the teb_local_planner tutorials and of TurtleBot3 / Jackal
// navigation setups) mapped to their values, the precedence defaults <
// parameter file < JSON fields, the report of keys not applied, and the errors.
#include "core/ros_params.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "core/problem_json.h"
#include "sim/scenario_json.h"

namespace tebvs {
namespace {

const std::string kData =
    std::string(TEBVS_SOURCE_DIR) + "/test/data/ros_params";

// A problem of this test's folder naming a parameter file.
std::string ProblemText(const std::string& ros_params,
                        const std::string& robot = "{}") {
  return std::string(R"({"start": {"x": 0, "y": 0, "theta": 0},
    "goal": {"x": 2, "y": 0, "theta": 0}, "robot": )") +
         robot +
         (ros_params.empty() ? ""
                             : ", \"ros_params\": \"" + ros_params + "\"") +
         "}";
}

bool Has(const std::vector<std::pair<std::string, std::string>>& v,
         const std::string& key, const std::string& kind) {
  return std::find(v.begin(), v.end(), std::make_pair(key, kind)) != v.end();
}

TEST(RosParams, TutorialFileMapsItsValues) {
  std::vector<std::string> warnings, files;
  RosParamsOptions ros;
  ros.warnings = &warnings;
  ros.files_read = &files;
  StatusOr<Problem> p =
      ParseProblem(ProblemText("tutorial_diff_drive.yaml"), kData, ros);
  ASSERT_TRUE(p.ok()) << p.status().message();
  const PlannerConfig& c = p->config;
  EXPECT_DOUBLE_EQ(c.robot.max_vel_x, 0.45);
  EXPECT_DOUBLE_EQ(c.robot.max_vel_x_backwards, 0.25);
  EXPECT_DOUBLE_EQ(c.robot.max_vel_theta, 0.35);
  EXPECT_DOUBLE_EQ(c.robot.acc_lim_x, 0.55);
  EXPECT_DOUBLE_EQ(c.robot.acc_lim_theta, 0.6);
  EXPECT_EQ(c.robot.kinematics, Kinematics::kDiffDrive);
  EXPECT_DOUBLE_EQ(c.trajectory.dt_ref, 0.35);
  EXPECT_DOUBLE_EQ(c.trajectory.dt_hysteresis, 0.08);
  EXPECT_EQ(c.trajectory.max_samples, 450);
  EXPECT_EQ(c.trajectory.feasibility_check_no_poses, 4);
  EXPECT_TRUE(c.trajectory.teb_autosize);
  EXPECT_DOUBLE_EQ(c.obstacles.min_obstacle_dist, 0.27);
  EXPECT_DOUBLE_EQ(c.obstacles.inflation_dist, 0.4);
  EXPECT_DOUBLE_EQ(c.obstacles.dynamic_obstacle_inflation_dist, 0.65);
  EXPECT_EQ(c.optimization.no_inner_iterations, 6);
  EXPECT_EQ(c.optimization.no_outer_iterations, 3);
  EXPECT_DOUBLE_EQ(c.optimization.penalty_epsilon, 0.1);
  EXPECT_DOUBLE_EQ(c.optimization.weight_obstacle, 100.0);
  EXPECT_DOUBLE_EQ(c.optimization.weight_dynamic_obstacle, 10.0);
  EXPECT_DOUBLE_EQ(c.optimization.weight_inflation, 0.2);
  // The line footprint; the other types' keys are ignored, as teb does.
  EXPECT_EQ(c.robot.footprint.type, FootprintSpec::Type::kLine);
  EXPECT_DOUBLE_EQ(c.robot.footprint.line_start.x, -0.3);
  EXPECT_DOUBLE_EQ(c.robot.footprint.line_end.x, 0.3);
  // Untouched: the default.
  EXPECT_DOUBLE_EQ(c.robot.acc_lim_y, 0.5);
  // One warning naming what was not applied, by kind.
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0], kData + "/tutorial_diff_drive.yaml");
  ASSERT_EQ(warnings.size(), 1u);
  const std::string& w = warnings[0];
  EXPECT_NE(w.find("tutorial_diff_drive.yaml: not applied"), std::string::npos);
  EXPECT_NE(w.find("not applicable: odom_topic, map_frame, publish_feedback"),
            std::string::npos)
      << w;
  // Built: the global-plan handling, the goal test and the recovery group
  // are applied.
  for (const char* built :
       {"complete_global_plan", "global_plan_overwrite_orientation",
        "global_plan_viapoint_sep", "global_plan_prune_distance",
        "shrink_horizon_backup", "oscillation_recovery",
        "oscillation_filter_duration"})
    EXPECT_EQ(w.find(built), std::string::npos) << built << ": " << w;
  EXPECT_TRUE(c.trajectory.global_plan_overwrite_orientation);
  EXPECT_DOUBLE_EQ(c.trajectory.global_plan_viapoint_sep, -1.0);
  EXPECT_DOUBLE_EQ(c.trajectory.global_plan_prune_distance, 1.0);
  EXPECT_TRUE(c.recovery.shrink_horizon_backup);
  EXPECT_DOUBLE_EQ(c.recovery.shrink_horizon_min_duration, 10.0);
  EXPECT_DOUBLE_EQ(c.recovery.oscillation_filter_duration, 10.0);
  EXPECT_EQ(w.find("free_goal_vel"), std::string::npos) << "applied: " << w;
  EXPECT_FALSE(c.trajectory.free_goal_vel);
  EXPECT_TRUE(c.simulation.complete_global_plan);
  // Built (issue 20's cost-side options): applied, not reported.
  EXPECT_EQ(w.find("obstacle_cost_exponent"), std::string::npos) << w;
  EXPECT_DOUBLE_EQ(c.optimization.obstacle_cost_exponent, 4.0);
  EXPECT_EQ(w.find("exact_arc_length"), std::string::npos) << w;
  // The homotopy-class parameters are read (homotopy section).
  EXPECT_EQ(w.find("enable_homotopy_class_planning"), std::string::npos) << w;
  EXPECT_TRUE(c.homotopy.enable_homotopy_class_planning);
  EXPECT_EQ(c.homotopy.max_number_classes, 4);
  EXPECT_NE(w.find("replaced: include_costmap_obstacles"), std::string::npos)
      << w;
  EXPECT_EQ(w.find("max_vel_x"), std::string::npos) << "applied keys: " << w;
}

TEST(RosParams, ReportListsEveryKeyNotAppliedAndTheUnknownOnes) {
  StatusOr<RosParamsOverlay> o =
      LoadRosParams(kData + "/turtlebot3_burger.yaml");
  ASSERT_TRUE(o.ok()) << o.status().message();
  EXPECT_TRUE(Has(o->not_applied, "odom_topic", "not applicable"));
  EXPECT_TRUE(Has(o->not_applied, "costmap_converter_rate", "not applicable"));
  // tebvs simulate's perception reads it (a scenario's simulation section).
  EXPECT_FALSE(Has(o->not_applied, "costmap_obstacles_behind_robot_dist",
                   "not yet built (issue 20)"));
  EXPECT_EQ(o->simulation["perception"]["costmap_obstacles_behind_robot_dist"],
            1.0);
  EXPECT_FALSE(
      Has(o->not_applied, "free_goal_vel", "not yet built (issue 20)"));
  EXPECT_EQ(o->problem["trajectory"]["free_goal_vel"], false);
  EXPECT_FALSE(
      Has(o->not_applied, "max_number_classes", "homotopy classes (issue 19)"));
  EXPECT_EQ(o->problem["homotopy"]["max_number_classes"], 2);
  EXPECT_EQ(o->problem["homotopy"]["enable_homotopy_class_planning"], false);
  EXPECT_EQ(o->unknown, std::vector<std::string>{"controller_frequency"});
  // global_plan_overwrite_orientation is applied since it is built.
  EXPECT_EQ(o->problem["trajectory"]["global_plan_overwrite_orientation"],
            true);
  // Applied since issue 20's cost-side options: obstacle_poses_affected.
  EXPECT_FALSE(Has(o->not_applied, "obstacle_poses_affected",
                   "not yet built (issue 20)"));
  EXPECT_EQ(o->problem["obstacle_options"]["obstacle_poses_affected"], 30);
  // Ros-only keys (topics, frames, visualization) and what is not built.
  EXPECT_EQ(o->not_applied.size(), 8u);
  EXPECT_NE(RosParamsReport(*o).find("unknown: controller_frequency"),
            std::string::npos);
}

TEST(RosParams, FlatTurtleBot3FileInAScenarioSetsTheGoalTestAndLookahead) {
  const std::string text = R"({"ros_params": "turtlebot3_burger.yaml",
    "problem": {"start": {"x": 0, "y": 0, "theta": 0},
                "goal": {"x": 2, "y": 0, "theta": 0}, "robot": {}},
    "simulation": {"yaw_goal_tolerance": 0.3}})";
  StatusOr<Scenario> sc = ParseScenario(text, kData, RosParamsOptions());
  ASSERT_TRUE(sc.ok()) << sc.status().message();
  const PlannerConfig& c = sc->problem.config;
  EXPECT_DOUBLE_EQ(c.robot.max_vel_x, 0.22);
  EXPECT_DOUBLE_EQ(c.robot.max_vel_theta, 2.75);
  EXPECT_DOUBLE_EQ(c.robot.acc_lim_theta, 3.2);
  EXPECT_EQ(c.robot.footprint.type, FootprintSpec::Type::kCircle);
  EXPECT_DOUBLE_EQ(c.robot.footprint.radius, 0.105);
  EXPECT_DOUBLE_EQ(c.obstacles.min_obstacle_dist, 0.1);
  EXPECT_DOUBLE_EQ(c.simulation.xy_goal_tolerance, 0.05);
  EXPECT_DOUBLE_EQ(c.simulation.lookahead,
                   1.5);  // max_global_plan_lookahead_dist
  // The scenario's own field wins over the file's 0.17.
  EXPECT_DOUBLE_EQ(c.simulation.yaw_goal_tolerance, 0.3);
}

TEST(RosParams, JackalPolygonGivenAsAString) {
  StatusOr<Problem> p = ParseProblem(ProblemText("jackal.yaml"), kData);
  ASSERT_TRUE(p.ok()) << p.status().message();
  const FootprintSpec& f = p->config.robot.footprint;
  ASSERT_EQ(f.type, FootprintSpec::Type::kPolygon);
  ASSERT_EQ(f.vertices.size(), 4u);
  EXPECT_DOUBLE_EQ(f.vertices[0].x, -0.254);
  EXPECT_DOUBLE_EQ(f.vertices[2].y, 0.215);
  EXPECT_DOUBLE_EQ(p->config.robot.max_vel_x, 1.5);
  EXPECT_DOUBLE_EQ(p->config.optimization.weight_kinematics_forward_drive,
                   100.0);
}

TEST(RosParams, TurningRadiusMakesTheRobotCarLike) {
  StatusOr<Problem> p =
      ParseProblem(ProblemText("tutorial_carlike.yaml"), kData);
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_EQ(p->config.robot.kinematics, Kinematics::kCarLike);
  EXPECT_DOUBLE_EQ(p->config.robot.min_turning_radius, 0.5);
  EXPECT_DOUBLE_EQ(p->config.robot.wheelbase, 0.4);
  EXPECT_EQ(p->config.robot.footprint.type, FootprintSpec::Type::kTwoCircles);
  EXPECT_DOUBLE_EQ(p->config.robot.footprint.rear_radius, 0.2);
  // The JSON's kinematics wins.
  StatusOr<Problem> q = ParseProblem(
      ProblemText("tutorial_carlike.yaml",
                  R"({"kinematics": "diff_drive", "min_turning_radius": 0})"),
      kData);
  ASSERT_TRUE(q.ok()) << q.status().message();
  EXPECT_EQ(q->config.robot.kinematics, Kinematics::kDiffDrive);
}

TEST(RosParams, JsonFieldsOverrideTheFile) {
  StatusOr<Problem> p = ParseProblem(
      ProblemText(
          "tutorial_diff_drive.yaml",
          R"({"max_vel_x": 0.3, "footprint": {"type": "circle", "radius": 0.2}})"),
      kData);
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_DOUBLE_EQ(p->config.robot.max_vel_x, 0.3);       // JSON
  EXPECT_DOUBLE_EQ(p->config.robot.max_vel_theta, 0.35);  // file
  EXPECT_EQ(p->config.robot.footprint.type, FootprintSpec::Type::kCircle);
}

TEST(RosParams, FlagFileReplacesTheDocumentsOwn) {
  RosParamsOptions ros;
  ros.file = kData + "/jackal.yaml";
  StatusOr<Problem> p =
      ParseProblem(ProblemText("tutorial_diff_drive.yaml"), kData, ros);
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_DOUBLE_EQ(p->config.robot.max_vel_x, 1.5);
  EXPECT_DOUBLE_EQ(p->config.robot.max_vel_theta, 2.0);
}

TEST(RosParams, StrictRefusesKeysNotApplied) {
  RosParamsOptions ros;
  ros.strict = true;
  StatusOr<Problem> p = ParseProblem(ProblemText("jackal.yaml"), kData, ros);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.status().message().find("/ros_params: strict: " + kData +
                                      "/jackal.yaml: not applied"),
            std::string::npos)
      << p.status().message();
  ros.file = kData + "/tutorial_carlike.yaml";
  p = ParseProblem(ProblemText(""), kData, ros);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(
      p.status().message().rfind("strict: " + ros.file +
                                     ": not applied (docs/parameters.md, "
                                     "teb_local_planner mapping): replaced: "
                                     "cmd_angle_instead_rotvel",
                                 0),
      0u)
      << p.status().message();
}

struct BadCase {
  const char* yaml;
  const char* message;  // after "FILE: "
};

class RosParamsBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(RosParamsBad, NamesTheFileTheKeyAndWhatWasExpected) {
  StatusOr<RosParamsOverlay> o = ParseRosParams(GetParam().yaml, "t.yaml");
  ASSERT_FALSE(o.ok());
  EXPECT_EQ(o.status().message(), std::string("t.yaml: ") + GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, RosParamsBad,
    ::testing::Values(
        BadCase{"TebLocalPlannerROS:\n  max_vel_x: -1\n",
                "TebLocalPlannerROS/max_vel_x: must be > 0, got -1"},
        BadCase{"max_samples: 3.5\n",
                "max_samples: expected an integer, got 3.5"},
        BadCase{"max_vel_x: \"0.4\"\n",
                "max_vel_x: expected a number, got string \"0.4\""},
        BadCase{"teb_autosize: 1\n",
                "teb_autosize: expected true or false, got 1"},
        BadCase{"max_vel_x: .nan\n", "max_vel_x: expected a number, got .nan"},
        BadCase{"max_vel_x: 0.4\nmax_vel_x: 0.5\n", "max_vel_x: given twice"},
        BadCase{"- 1\n- 2\n",
                "expected a mapping of teb_local_planner parameters, got a "
                "list"},
        BadCase{"TebLocalPlannerROS: 3\n",
                "TebLocalPlannerROS: expected a mapping of parameters, got 3"},
        BadCase{
            "footprint_model:\n  type: \"square\"\n",
            "footprint_model/type: expected \"point\", \"circular\", "
            "\"line\", \"two_circles\" or \"polygon\", got string \"square\""},
        BadCase{"footprint_model:\n  type: circular\n",
                "footprint_model/radius: missing (needed by type "
                "\"circular\")"},
        BadCase{"footprint_model:\n  type: line\n  line_start: [1]\n  "
                "line_end: [0, 0]\n",
                "footprint_model/line_start: expected [x, y], got a list"}));

TEST(RosParams, InvalidYamlNamesTheFile) {
  StatusOr<RosParamsOverlay> o = ParseRosParams("a: [1, 2\n", "t.yaml");
  ASSERT_FALSE(o.ok());
  EXPECT_EQ(o.status().message().rfind("t.yaml: invalid YAML: ", 0), 0u)
      << o.status().message();
}

TEST(RosParams, LookaheadDisabledInTebIsNotApplied) {
  StatusOr<RosParamsOverlay> o =
      ParseRosParams("max_global_plan_lookahead_dist: 0\n", "t.yaml");
  ASSERT_TRUE(o.ok()) << o.status().message();
  EXPECT_TRUE(o->simulation.empty());
  EXPECT_TRUE(
      Has(o->not_applied, "max_global_plan_lookahead_dist", "disabled (<= 0)"));
}

TEST(RosParams, ErrorsInTheDocumentsFileNameBothFiles) {
  const std::string dir =
      ::testing::TempDir() + "/tebvs_ros_params_" + std::to_string(::getpid());
  ASSERT_EQ(std::system(("mkdir -p " + dir).c_str()), 0);
  std::ofstream(dir + "/bad.yaml") << "max_vel_x: -2\n";
  std::ofstream(dir + "/concave.yaml")
      << "footprint_model:\n  type: polygon\n  vertices: [[0, 0], [1, 0], "
         "[0.2, 0.2], [0, 1]]\n";
  std::ofstream(dir + "/p.json") << ProblemText("bad.yaml");
  StatusOr<Problem> p = LoadProblemFile(dir + "/p.json");
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().message(),
            dir + "/p.json: /ros_params: " + dir +
                "/bad.yaml: max_vel_x: must be > 0, got -2");
  // A value the reader checks later says where it came from.
  p = ParseProblem(ProblemText("concave.yaml"), dir);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.status().message().find("(from " + dir +
                                      "/concave.yaml: footprint_model)"),
            std::string::npos)
      << p.status().message();
  // A missing file.
  p = ParseProblem(ProblemText("missing.yaml"), dir);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(
      p.status().message().rfind("/ros_params: " + dir + "/missing.yaml", 0),
      0u)
      << p.status().message();
  std::remove((dir + "/bad.yaml").c_str());
  std::remove((dir + "/concave.yaml").c_str());
  std::remove((dir + "/p.json").c_str());
  ::rmdir(dir.c_str());
}

TEST(RosParams, AScenariosProblemHasNoFileOfItsOwn) {
  const std::string text =
      R"({"problem": {"start": {"x": 0, "y": 0, "theta": 0},
    "goal": {"x": 2, "y": 0, "theta": 0}, "robot": {},
    "ros_params": "jackal.yaml"}})";
  StatusOr<Scenario> sc = ParseScenario(text, kData);
  ASSERT_FALSE(sc.ok());
  EXPECT_EQ(sc.status().message().rfind("/problem/ros_params: ", 0), 0u)
      << sc.status().message();
}

TEST(RosParams, MergeMissingKeepsTheDocumentsValues) {
  nlohmann::json to = {
      {"robot", {{"max_vel_x", 1}, {"footprint", {{"type", "point"}}}}},
      {"goal", 3}};
  MergeMissing({{"robot",
                 {{"max_vel_x", 2},
                  {"acc_lim_x", 4},
                  {"footprint", {{"type", "circle"}, {"radius", 1}}}}},
                {"trajectory", {{"dt_ref", 0.2}}}},
               &to);
  EXPECT_EQ(to["robot"]["max_vel_x"], 1);
  // A footprint is taken whole or not at all.
  EXPECT_EQ(to["robot"]["footprint"], nlohmann::json({{"type", "point"}}));
  EXPECT_EQ(to["robot"]["acc_lim_x"], 4);
  EXPECT_EQ(to["trajectory"]["dt_ref"], 0.2);
  EXPECT_EQ(to["goal"], 3);
}

}  // namespace
}  // namespace tebvs

namespace tebvs {
namespace {

// The YAML's kinematics guess follows the merged values: a car-like YAML
// (min_turning_radius 0.5) under a JSON robot with min_turning_radius 0 stays
// diff-drive (it was made car-like and then refused for its zero radius); a
// kinematics the JSON names is kept.
TEST(RosParams, JsonValuesWinOverTheYamlsKinematicsGuess) {
  StatusOr<Problem> p = ParseProblem(
      ProblemText("tutorial_carlike.yaml", R"({"min_turning_radius": 0})"),
      kData);
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_EQ(p->config.robot.kinematics, Kinematics::kDiffDrive);
  EXPECT_EQ(p->config.robot.min_turning_radius, 0.0);
  p = ParseProblem(ProblemText("tutorial_carlike.yaml"), kData);
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_EQ(p->config.robot.kinematics, Kinematics::kCarLike);
  p = ParseProblem(ProblemText("tutorial_carlike.yaml",
                               R"({"kinematics": "omni", "max_vel_y": 0.2})"),
                   kData);
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_EQ(p->config.robot.kinematics, Kinematics::kOmni);
}

}  // namespace
}  // namespace tebvs

// `--ros_params`, `--strict`, a scenario's "ros_params" and `tebvs params
// --teb_local_planner`, run as the program: the precedence defaults < the
// teb_local_planner YAML < JSON fields < flags (read back from the problem a
// simulation cycle dumps), the warning, and exit 2 with nothing written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "test/apps/program_run.h"

namespace {

using tebvs_test::Exists;
using tebvs_test::Slurp;
using tebvs_test::Tebvs;

const std::string kData =
    std::string(TEBVS_SOURCE_DIR) + "/test/data/ros_params";

// A fresh folder of this test's own.
std::string TestDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir = ::testing::TempDir() + "/tebvs_ros_cli_" +
                          info->name() + "_" + std::to_string(::getpid());
  EXPECT_EQ(std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str()), 0);
  return dir;
}

TEST(RosParamsCli, PrecedenceDefaultsFileJsonFlags) {
  const std::string dir = TestDir();
  std::ofstream(dir + "/sc.json")
      << R"({"ros_params": ")" << kData << R"(/turtlebot3_burger.yaml",
    "problem": {"start": {"x": 0, "y": 0, "theta": 0},
                "goal": {"x": 1, "y": 0, "theta": 0},
                "robot": {"max_vel_x": 0.3}},
    "global_path": [[0, 0], [1, 0]],
    "simulation": {"max_time": 0.3}})";
  const tebvs_test::ProgramRun r =
      Tebvs("simulate " + dir + "/sc.json --out_dir " + dir +
            "/out --planners=teb --dump_problems=" + dir +
            "/dump --dump_cycles=0 --max_vel_theta=1.5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("tebvs: warning: " + kData +
                       "/turtlebot3_burger.yaml: not applied"),
            std::string::npos)
      << r.err;
  const nlohmann::json p =
      nlohmann::json::parse(Slurp(dir + "/dump/teb_seed1_cycle0.json"));
  EXPECT_DOUBLE_EQ(p["robot"]["max_vel_x"].get<double>(), 0.3);      // JSON
  EXPECT_DOUBLE_EQ(p["robot"]["max_vel_theta"].get<double>(), 1.5);  // flag
  EXPECT_DOUBLE_EQ(p["robot"]["acc_lim_theta"].get<double>(), 3.2);  // file
  EXPECT_DOUBLE_EQ(p["robot"]["acc_lim_y"].get<double>(), 0.5);      // default
  EXPECT_EQ(p["robot"]["footprint"]["type"], "circle");
  EXPECT_DOUBLE_EQ(p["robot"]["footprint"]["radius"].get<double>(), 0.105);
  EXPECT_DOUBLE_EQ(p["obstacle_options"]["min_obstacle_dist"].get<double>(),
                   0.1);
  EXPECT_EQ(std::system(("rm -rf " + dir).c_str()), 0);
}

TEST(RosParamsCli, SolveWithTheFlagsFile) {
  const std::string dir = TestDir();
  const tebvs_test::ProgramRun r =
      Tebvs("solve examples/straight.json --ros_params=" + kData +
            "/jackal.yaml --out " + dir + "/o.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Exists(dir + "/o.json"));
  EXPECT_NE(r.err.find("warning: " + kData + "/jackal.yaml: not applied"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::system(("rm -rf " + dir).c_str()), 0);
}

TEST(RosParamsCli, BadValueIsExit2NamingTheFileAndKeyNothingWritten) {
  const std::string dir = TestDir();
  std::ofstream(dir + "/bad.yaml") << "TebLocalPlannerROS:\n  max_vel_x: -1\n";
  const tebvs_test::ProgramRun r =
      Tebvs("solve examples/straight.json --ros_params=" + dir +
            "/bad.yaml --out " + dir + "/o.json --svg " + dir + "/o.svg");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "tebvs: " + dir +
                       "/bad.yaml: TebLocalPlannerROS/max_vel_x: must be > 0, "
                       "got -1\n");
  EXPECT_FALSE(Exists(dir + "/o.json"));
  EXPECT_FALSE(Exists(dir + "/o.svg"));
  // Bad YAML.
  std::ofstream(dir + "/bad.yaml") << "max_vel_x: [1, 2\n";
  const tebvs_test::ProgramRun y =
      Tebvs("solve examples/straight.json --ros_params=" + dir +
            "/bad.yaml --out " + dir + "/o.json");
  EXPECT_EQ(y.exit_code, 2);
  EXPECT_EQ(y.err.rfind("tebvs: " + dir + "/bad.yaml: invalid YAML: ", 0), 0u)
      << y.err;
  EXPECT_FALSE(Exists(dir + "/o.json"));
  EXPECT_EQ(std::system(("rm -rf " + dir).c_str()), 0);
}

TEST(RosParamsCli, StrictIsExit2) {
  const std::string dir = TestDir();
  const tebvs_test::ProgramRun r =
      Tebvs("solve examples/straight.json --strict --ros_params=" + kData +
            "/jackal.yaml --out " + dir + "/o.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(
      r.err.rfind("tebvs: strict: " + kData + "/jackal.yaml: not applied", 0),
      0u)
      << r.err;
  EXPECT_NE(r.err.find("odom_topic"), std::string::npos);
  EXPECT_FALSE(Exists(dir + "/o.json"));
  // Every key applied: strict passes.
  std::ofstream(dir + "/ok.yaml") << "max_vel_x: 0.3\nacc_lim_x: 0.4\n";
  const tebvs_test::ProgramRun ok =
      Tebvs("solve examples/straight.json --strict --ros_params=" + dir +
            "/ok.yaml --out " + dir + "/o.json");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ok.err.find("warning"), std::string::npos) << ok.err;
  EXPECT_EQ(std::system(("rm -rf " + dir).c_str()), 0);
}

TEST(RosParamsCli, OutputMayNotReplaceTheYaml) {
  const std::string dir = TestDir();
  std::ofstream(dir + "/ok.yaml") << "max_vel_x: 0.3\n";
  const tebvs_test::ProgramRun r =
      Tebvs("solve examples/straight.json --ros_params=" + dir +
            "/ok.yaml --out " + dir + "/ok.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(Slurp(dir + "/ok.yaml"), "max_vel_x: 0.3\n");
  EXPECT_EQ(std::system(("rm -rf " + dir).c_str()), 0);
}

TEST(RosParamsCli, SweepReadsTheFlagsFile) {
  const std::string dir = TestDir();
  const tebvs_test::ProgramRun r =
      Tebvs("sweep examples/straight.json --methods=teb --ros_params=" + kData +
            "/turtlebot3_burger.yaml --out " + dir + "/s.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("not applied"), std::string::npos) << r.err;
  EXPECT_TRUE(Exists(dir + "/s.csv"));
  EXPECT_EQ(std::system(("rm -rf " + dir).c_str()), 0);
}

TEST(RosParamsCli, ParamsPrintsTheMappingTable) {
  const tebvs_test::ProgramRun r = Tebvs("params --teb_local_planner");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("field\tgroup\tkind\ttebvs\tnote\n", 0), 0u);
  EXPECT_NE(r.out.find("max_vel_x\trobot\tsame\tmax_vel_x\t"),
            std::string::npos);
  EXPECT_NE(r.out.find("complete_global_plan\tgoal_tolerance\tsame\t"
                       "complete_global_plan\t"),
            std::string::npos);
  EXPECT_EQ(r.out.find("not yet built"), std::string::npos);
  EXPECT_NE(r.out.find("oscillation_recovery\trecovery\tsame\t"
                       "oscillation_recovery\t"),
            std::string::npos);
  size_t lines = 0;
  for (char c : r.out) lines += c == '\n';
  EXPECT_EQ(lines, 1u + 119u);
  const tebvs_test::ProgramRun j = Tebvs("params --teb_local_planner --json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const nlohmann::json rows = nlohmann::json::parse(j.out);
  ASSERT_EQ(rows.size(), 119u);
  EXPECT_EQ(rows[0]["field"], "odom_topic");
  EXPECT_EQ(rows[0]["kind"], "not applicable");
}

}  // namespace

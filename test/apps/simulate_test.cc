// `tebvs simulate` and `tebvs solve --svg` end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "apps/demo_scenario.h"
#include "sim/scenario_json.h"
#include "test/apps/program_run.h"

namespace {

using tebvs_test::Exists;
using tebvs_test::Slurp;
using tebvs_test::Tebvs;

std::string FreshDir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/tebvs_sim_" + name;
  std::filesystem::remove_all(d);
  return d;
}

TEST(Simulate, WritesReportsTracesAndPlots) {
  const std::string d = FreshDir("writes");
  const auto r = Tebvs("simulate test/data/scenarios/short.json --out_dir " +
                       d + " --seeds=2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f :
       {"report.json", "report.md", "paths.svg", "velocities.svg",
        "trace_teb_seed3.csv", "trace_teb_seed4.csv", "trace_dwa_seed3.csv",
        "trace_dwa_seed4.csv"}) {
    EXPECT_TRUE(Exists(d + "/" + f)) << f;
  }
  const nlohmann::json j = nlohmann::json::parse(Slurp(d + "/report.json"));
  EXPECT_EQ(j["scenario"], "short");
  EXPECT_EQ(j["seeds"], nlohmann::json::array({3, 4}));
  for (const char* p : {"teb", "dwa"}) {
    const auto& s = j["planners"][p]["summary"];
    EXPECT_EQ(s["runs"], 2) << p;
    EXPECT_EQ(s["success_rate"], 1.0) << p;
    EXPECT_EQ(s["collisions"], 0) << p;
    EXPECT_LE(s["mean_end_position_error"].get<double>(), 0.1) << p;
    EXPECT_GT(s["variation"]["domega_linear"]["count"].get<int>(), 10) << p;
  }
  EXPECT_FALSE(j["planners"].contains("teb_vs"));
  // Every field of the spec, in every run and in the summary.
  for (const char* p : {"teb", "dwa"}) {
    for (const auto& run : j["planners"][p]["runs"]) {
      for (const char* f :
           {"seed", "outcome", "reached", "time_to_goal", "end_position_error",
            "end_heading_error", "path_length", "min_clearance", "collisions",
            "failed_plans", "cycles"}) {
        EXPECT_TRUE(run.contains(f)) << p << " " << f;
      }
      for (const char* q : {"mean", "p50", "p95", "max"})
        EXPECT_TRUE(run["planning_ms"][q].is_number()) << q;
      for (const char* v :
           {"dv_rotation", "domega_rotation", "dv_linear", "domega_linear"}) {
        for (const char* q : {"count", "mean", "std", "variance"})
          EXPECT_TRUE(run["variation"][v][q].is_number()) << v << " " << q;
      }
      EXPECT_TRUE(run["time_to_goal"].is_number());
      EXPECT_TRUE(run["min_clearance"].is_number());
    }
    for (const char* f :
         {"runs", "success_rate", "collision_rate", "timeout_rate",
          "mean_time_to_goal", "mean_end_position_error",
          "mean_end_heading_error", "mean_path_length", "min_clearance",
          "collisions", "planning_ms", "variation"}) {
      EXPECT_TRUE(j["planners"][p]["summary"].contains(f)) << p << " " << f;
    }
  }
  const std::string md = Slurp(d + "/report.md");
  EXPECT_NE(md.find("| angular velocity, linear motion | teb |"),
            std::string::npos);
  for (const char* svg : {"paths.svg", "velocities.svg"}) {
    const std::string text = Slurp(d + "/" + svg);
    EXPECT_EQ(text.rfind("<svg", 0), 0u) << svg;
    EXPECT_NE(text.find("</svg>"), std::string::npos) << svg;
  }
  // stdout is report.md; stderr has the progress lines.
  EXPECT_EQ(r.out, Slurp(d + "/report.md"));
  EXPECT_NE(r.err.find("simulate: 4/4 "), std::string::npos) << r.err;
  // One CSV row per cycle plus the header and the final state.
  const std::string csv = Slurp(d + "/trace_teb_seed3.csv");
  EXPECT_EQ(csv.rfind("t,x,y,theta,v,vy,omega,v_cmd,vy_cmd,omega_cmd,"
                      "planning_ms,phase,",
                      0),
            0u);
  const int rows = static_cast<int>(std::count(csv.begin(), csv.end(), '\n'));
  EXPECT_EQ(rows, j["planners"]["teb"]["runs"][0]["cycles"].get<int>() + 2);
}

TEST(Simulate, SameRunsOnTwoThreads) {
  const std::string a = FreshDir("one"), b = FreshDir("two");
  const std::string args =
      "simulate test/data/scenarios/short.json --planners=dwa,teb_vs "
      "--seeds=2 --max_time=5 --out_dir ";
  ASSERT_EQ(Tebvs(args + a).exit_code, 0);
  ASSERT_EQ(Tebvs(args + b + " --threads=2").exit_code, 0);
  const nlohmann::json ja = nlohmann::json::parse(Slurp(a + "/report.json"));
  const nlohmann::json jb = nlohmann::json::parse(Slurp(b + "/report.json"));
  for (const char* p : {"dwa", "teb_vs"}) {
    for (int k = 0; k < 2; ++k) {
      const auto& ra = ja["planners"][p]["runs"][k];
      const auto& rb = jb["planners"][p]["runs"][k];
      for (const char* m : {"seed", "outcome", "time", "end_position_error",
                            "path_length", "variation"}) {
        EXPECT_EQ(ra[m], rb[m]) << p << " " << k << " " << m;
      }
    }
  }
  // --max_time reached the simulation options.
  EXPECT_LE(ja["planners"]["dwa"]["runs"][0]["time"].get<double>(), 5.0);
}

TEST(Simulate, EmbeddedScenarioIsTheExampleFile) {
  EXPECT_EQ(
      std::string(tebvs::app::kDemoScenario),
      Slurp(std::string(TEBVS_SOURCE_DIR) + "/examples/paper_experiment.json"));
  const tebvs::Scenario sc =
      tebvs::ParseScenario(tebvs::app::kDemoScenario).value();
  EXPECT_EQ(sc.name, "paper_experiment");
  EXPECT_EQ(sc.planners.size(), 3u);
  EXPECT_DOUBLE_EQ(sc.problem.config.simulation.v_std, 0.01);
  EXPECT_DOUBLE_EQ(sc.problem.config.simulation.actuator_time_constant, 0.1);
}

struct BadCase {
  const char* name;
  const char* args;     // after "simulate"
  const char* message;  // the whole stderr line
};

class SimulateBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(SimulateBad, ExitCode2AndNothingWritten) {
  const std::string d = FreshDir(GetParam().name);
  const auto r =
      Tebvs(std::string("simulate ") + GetParam().args + " --out_dir " + d);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, std::string("tebvs: ") + GetParam().message + "\n");
  EXPECT_FALSE(std::filesystem::exists(d));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SimulateBad,
    ::testing::Values(
        BadCase{"planner", "test/data/bad_scenarios/unknown_planner.json",
                "test/data/bad_scenarios/unknown_planner.json: /planners/1: "
                "expected \"dwa\", \"teb\" or \"teb_vs\", got string \"mpc\""},
        BadCase{"noise", "test/data/bad_scenarios/negative_noise.json",
                "test/data/bad_scenarios/negative_noise.json: "
                "/simulation/noise/v_std: must be >= 0 and <= 10, got -0.1"},
        BadCase{"problem", "test/data/bad_scenarios/bad_robot.json",
                "test/data/bad_scenarios/bad_robot.json: /problem/robot/"
                "max_vel_x: must be > 0, got -1"},
        BadCase{"key", "test/data/bad_scenarios/unknown_key.json",
                "test/data/bad_scenarios/unknown_key.json: /simulation/"
                "control_rate: unknown key (expected one of: control_period, "
                "max_time, xy_goal_tolerance, yaw_goal_tolerance, lookahead, "
                "trans_stopped_vel, theta_stopped_vel, complete_global_plan, "
                "actuator_time_constant, phase_radius, stop_on_collision, "
                "command_latency, measured_latency, latency_scale, seed, "
                "noise, perception)"},
        BadCase{"seed", "test/data/bad_scenarios/fractional_seed.json",
                "test/data/bad_scenarios/fractional_seed.json: "
                "/simulation/seed: expected a whole number >= 0, got 1.5"},
        BadCase{"path", "test/data/bad_scenarios/global_path_one_point.json",
                "test/data/bad_scenarios/global_path_one_point.json: "
                "/global_path: expected at least 2 points, got 1"},
        BadCase{"flag_planner",
                "test/data/scenarios/short.json --planners=teb,mpc",
                "--planners: expected dwa, teb or teb_vs, got 'mpc'"},
        BadCase{"flag_seeds", "test/data/scenarios/short.json --seeds=0",
                "--seeds: expected 1 to 100000, got 0"},
        BadCase{"flag_param", "test/data/scenarios/short.json --v_std=-1",
                "--v_std: must be >= 0 and <= 10, got -1"},
        BadCase{"samples",
                "test/data/scenarios/short.json --vx_samples=1000 "
                "--vth_samples=1000",
                "test/data/scenarios/short.json: /problem/dwa/vth_samples: "
                "must be such that vx_samples x vth_samples (x vy_samples, "
                "omni) <= 10^5, got 1000"},
        BadCase{"endless", "test/data/scenarios/short.json --max_time=1e9",
                "test/data/scenarios/short.json: /simulation/max_time: must "
                "be <= 10^7 control periods (1000000 s), got 1000000000"},
        BadCase{"plot_cycles",
                "test/data/scenarios/short.json --plot_cycles=1,x",
                "--plot_cycles: expected cycle indices >= 0 separated by "
                "commas, got 'x'"},
        BadCase{"plot_candidates_cycles",
                "test/data/scenarios/short.json "
                "--enable_homotopy_class_planning=true "
                "--plot_candidates_cycles=-1",
                "--plot_candidates_cycles: expected cycle indices >= 0 "
                "separated by commas, got '-1'"},
        BadCase{"plot_candidates_one_band",
                "test/data/scenarios/short.json --plot_candidates_cycles=3",
                "--plot_candidates_cycles: needs homotopy.enable_homotopy_"
                "class_planning (--enable_homotopy_class_planning=true): one "
                "band has no candidates"},
        BadCase{"latency",
                "test/data/scenarios/short.json --command_latency=-0.1",
                "--command_latency: must be >= 0, got -0.1"},
        BadCase{"missing", "test/data/scenarios/nonexistent.json",
                "test/data/scenarios/nonexistent.json: cannot open file"}),
    [](const ::testing::TestParamInfo<BadCase>& i) { return i.param.name; });

TEST(Simulate, NeedsAnOutputFolder) {
  const auto r = Tebvs("simulate test/data/scenarios/short.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "tebvs: simulate needs --out_dir DIR\n");
}

TEST(Solve, SvgDrawsTheSolution) {
  const std::string svg = ::testing::TempDir() + "/tebvs_solve.svg";
  std::filesystem::remove(svg);
  const auto r =
      Tebvs("solve examples/obstacles.json --out /dev/null --svg " + svg);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string s = Slurp(svg);
  EXPECT_EQ(s.rfind("<svg", 0), 0u);
  EXPECT_NE(s.find("x [m]"), std::string::npos);
  EXPECT_NE(s.find(">trajectory (poses)<"), std::string::npos);
  EXPECT_NE(s.find("</svg>"), std::string::npos);
}

}  // namespace

namespace {

// --dump_problems writes the exact problem of each TEB cycle; tebvs solve
// replays one; --dump_cycles picks cycles.
TEST(Simulate, DumpsProblemsForReplay) {
  const std::string d = FreshDir("dump"), dumps = d + "_problems";
  std::filesystem::remove_all(dumps);
  auto r = Tebvs(
      "simulate test/data/scenarios/short.json --planners=dwa,teb "
      "--out_dir " +
      d + " --dump_problems=" + dumps + " --dump_cycles=0,3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dumps))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  ASSERT_EQ(names, (std::vector<std::string>{"teb_seed3_cycle0.json",
                                             "teb_seed3_cycle3.json"}));
  // Cycle 0 starts where the scenario starts.
  const nlohmann::json p0 =
      nlohmann::json::parse(Slurp(dumps + "/teb_seed3_cycle0.json"));
  EXPECT_EQ(p0["method"], "teb");
  const auto s = Tebvs("solve " + dumps + "/teb_seed3_cycle3.json");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_TRUE(nlohmann::json::parse(s.out).contains("trajectory"));
  // All cycles by default: one file per TEB cycle of the run.
  std::filesystem::remove_all(dumps);
  r = Tebvs(
      "simulate test/data/scenarios/short.json --planners=teb --out_dir " + d +
      " --dump_problems=" + dumps);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report =
      nlohmann::json::parse(Slurp(d + "/report.json"));
  const int cycles = report["planners"]["teb"]["runs"][0]["cycles"].get<int>();
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dumps)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, cycles);
  std::filesystem::remove_all(dumps);
  EXPECT_EQ(Tebvs("simulate test/data/scenarios/short.json --out_dir " + d +
                  " --dump_cycles=x --dump_problems=" + dumps)
                .exit_code,
            2);
  EXPECT_EQ(Tebvs("simulate test/data/scenarios/short.json --out_dir " + d +
                  " --dump_cycles=0")
                .exit_code,
            2);
}

// --plot_cycles draws what the first seed of each planner saw at those
// cycles in paths.svg (here with perception: scan, costmap, obstacle list);
// without it, nothing of the kind. With --command_latency the trace records
// the latency.
TEST(Simulate, PlotCyclesDrawTheScanInPathsSvg) {
  const std::string d = FreshDir("plot_cycles");
  auto r = Tebvs(
      "simulate test/data/scenarios/short.json --planners=teb --seeds=2 "
      "--perception=true --command_latency=0.05 --plot_cycles=2,4 --out_dir " +
      d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string svg = Slurp(d + "/paths.svg");
  EXPECT_NE(svg.find("What teb saw at cycle 2"), std::string::npos);
  EXPECT_NE(svg.find("What teb saw at cycle 4"), std::string::npos);
  EXPECT_EQ(svg.find("seed 4)"), std::string::npos);  // the first seed only
  EXPECT_NE(svg.find("class=\"scan-hit\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"costmap-cell\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"perceived-obstacle\""), std::string::npos);
  const std::string trace = Slurp(d + "/trace_teb_seed3.csv");
  EXPECT_NE(trace.find(",latency,perception_ms,recovery\n"), std::string::npos);
  EXPECT_NE(trace.find(",0.050000,"), std::string::npos);
  const std::string plain = FreshDir("plot_cycles_none");
  r = Tebvs(
      "simulate test/data/scenarios/short.json --planners=teb "
      "--perception=true --out_dir " +
      plain);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string none = Slurp(plain + "/paths.svg");
  EXPECT_EQ(none.find("What teb saw"), std::string::npos);
  EXPECT_EQ(none.find("scan-hit"), std::string::npos);
}

// --plot_candidates_cycles writes, inside --out_dir only, one SVG per TEB
// planner and chosen cycle of the first seed with every candidate band (DWA
// has none; a cycle the run does not reach gives no file).
TEST(Simulate, PlotCandidatesCyclesWritesOneSvgPerPlannerAndCycle) {
  const std::string d = FreshDir("plot_candidates");
  const auto r = Tebvs(
      "simulate examples/homotopy_side_scenario.json --planners=teb,teb_vs,dwa "
      "--seeds=2 --max_time=0.8 --enable_homotopy_class_planning=true "
      "--plot_candidates_cycles=2,5,100000 --out_dir " +
      d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> svgs;
  for (const auto& e : std::filesystem::directory_iterator(d)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("candidates_", 0) == 0) svgs.push_back(name);
  }
  std::sort(svgs.begin(), svgs.end());
  EXPECT_EQ(svgs,
            (std::vector<std::string>{"candidates_teb_seed1_cycle2.svg",
                                      "candidates_teb_seed1_cycle5.svg",
                                      "candidates_teb_vs_seed1_cycle2.svg",
                                      "candidates_teb_vs_seed1_cycle5.svg"}));
  const std::string svg = Slurp(d + "/candidates_teb_seed1_cycle5.svg");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("teb, cycle 5 (t = 0.50 s)"), std::string::npos);
  EXPECT_NE(svg.find("class=\"candidate\""), std::string::npos);
  EXPECT_NE(svg.find(">trajectory (poses)<"), std::string::npos);
}

}  // namespace

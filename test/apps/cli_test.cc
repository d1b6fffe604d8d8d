// End-to-end tests of the tebvs program: exit codes, exact error messages,
// outputs, flags.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "test/apps/program_run.h"

namespace {

using tebvs_test::Exists;
using tebvs_test::ProgramRun;
using tebvs_test::Slurp;
using tebvs_test::Tebvs;

struct BadFile {
  const char* file;
  const char* message;  // after "tebvs: test/data/bad/<file>: "
};

const BadFile kBadFiles[] = {
    {"admm_unknown_family.json",
     "/admm/split/0: expected a constraint family (velocity, angular_velocity, "
     "acceleration, angular_acceleration, clearance, dynamic_clearance, "
     "turning_radius, forward_drive, kinematics), got string \"speed\""},
    {"bool_given_as_number.json",
     "/trajectory/teb_autosize: expected true or false, got 1"},
    {"car_like_without_turning_radius.json",
     "/robot/min_turning_radius: must be > 0 for kinematics car_like, got 0"},
    {"dt_hysteresis_not_below_dt_ref.json",
     "/trajectory/dt_hysteresis: must be < /trajectory/dt_ref (0.3), got 0.3"},
    {"empty.json",
     "invalid JSON: parse error at line 1, column 1: syntax error while "
     "parsing value - unexpected end of input; expected '[', '{', or a "
     "literal"},
    {"footprint_polygon_zero_area.json",
     "/robot/footprint/vertices: polygon has zero area"},
    {"footprint_unknown_key.json",
     "/robot/footprint/radious: unknown key (expected one of: type, radius)"},
    {"huge_number.json", "invalid JSON: number overflow parsing '1e400'"},
    {"initial_path_one_point.json",
     "/initial_path: expected at least 2 points, got 1"},
    {"integer_given_as_fraction.json",
     "/optimization/no_inner_iterations: must be an integer >= 1 and <= 1000, "
     "got 2.5"},
    {"map_bad_cell_value.json",
     "/map/data/1: expected an integer -1 (unknown) or 0..100, got 101"},
    {"map_data_size_mismatch.json",
     "/map/data: expected width * height = 6 cells, got 4"},
    // Found by test/fuzz/fuzz_ros_map: PGM headers that claim more pixels than
    // the file holds (the loader allocated for them first: up to 20 GB).
    {"map_pgm_fuzz_header.json",
     "test/data/bad/maps/fuzz_header.pgm: bad PGM size or maxval"},
    {"map_pgm_huge_claim.json",
     "test/data/bad/maps/huge_claim.pgm: 60000 x 60000 pixels, more than the "
     "16777216 map cells allowed (docs/formats.md, Limits)"},
    {"max_samples_absurd.json",
     "/trajectory/max_samples: must be an integer >= 2 and <= 10000, got "
     "100000000"},
    {"min_samples_above_max_samples.json",
     "/trajectory/min_samples: must be <= /trajectory/max_samples (10), got "
     "20"},
    {"missing_goal.json", "/goal: missing required field"},
    {"nan_as_string.json",
     "/robot/max_vel_theta: expected a number, got string \"NaN\""},
    {"nan_literal.json",
     "invalid JSON: parse error at line 1, column 17: syntax error while "
     "parsing value - invalid literal; last read: '\"x\": N'"},
    {"negative_max_vel_x.json", "/robot/max_vel_x: must be > 0, got -1"},
    {"negative_weight.json",
     "/optimization/weight_kinematics_nh: must be >= 0, got -5"},
    {"obstacle_negative_radius.json",
     "/obstacles/0/radius: must be > 0 and <= 1000000, got -0.5"},
    {"obstacle_polygon_two_vertices.json",
     "/obstacles/0/vertices: expected at least 3 vertices, got 2"},
    {"obstacle_segment_zero_length.json",
     "/obstacles/0/end: must differ from start"},
    {"omni_without_max_vel_y.json",
     "/robot/max_vel_y: must be > 0 for kinematics omni, got 0"},
    {"penalty_epsilon_not_below_max_vel_x.json",
     "/optimization/penalty_epsilon: must be < /robot/max_vel_x (0.5), got "
     "0.5"},
    {"start_not_an_object.json", "/start: expected an object, got 5"},
    {"top_level_array.json", "/: expected an object, got an array"},
    {"truncated.json",
     "invalid JSON: parse error at line 9, column 9: syntax error while "
     "parsing object - unexpected end of input; expected '}'"},
    {"unknown_kinematics.json",
     "/robot/kinematics: expected one of \"diff_drive\", \"car_like\", "
     "\"omni\", got string \"tank\""},
    {"unknown_method.json",
     "/method: expected \"teb\" or \"teb_vs\", got string \"dwa\""},
    {"unknown_obstacle_type.json",
     "/obstacles/0/type: expected one of \"point\", \"circle\", \"segment\", "
     "\"polygon\", got string \"cone\""},
    {"unknown_robot_key.json",
     "/robot/max_vel_xx: unknown key (expected one of: max_vel_x, "
     "max_vel_x_backwards, max_vel_y, max_vel_trans, max_vel_theta, acc_lim_x, "
     "acc_lim_y, acc_lim_theta, min_turning_radius, wheelbase, "
     "use_proportional_saturation, kinematics, footprint)"},
    {"unknown_top_level_key.json",
     "/planer: unknown key (expected one of: start, goal, initial_path, "
     "via_points, robot, obstacles, map, method, trajectory, obstacle_options, "
     "optimization, admm, homotopy, dwa, recovery, solver)"},
    {"via_point_three_coordinates.json",
     "/via_points/0: expected [x, y], got an array"},
    {"x_is_a_string.json", "/start/x: expected a number, got string \"a\""},
    {"zero_acc_lim_x.json", "/robot/acc_lim_x: must be > 0, got 0"},
};

class BadInputTest : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadInputTest, ExitCode2ExactMessageAndNoOutputFile) {
  const std::string out = ::testing::TempDir() + "/tebvs_bad_" +
                          std::string(GetParam().file) + ".result";
  std::remove(out.c_str());
  const std::string file = std::string("test/data/bad/") + GetParam().file;
  const ProgramRun r = Tebvs("solve " + file + " --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "tebvs: " + file + ": " + GetParam().message + "\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(Exists(out));
  EXPECT_FALSE(Exists(out + ".tmp"));
}

INSTANTIATE_TEST_SUITE_P(AllBadFiles, BadInputTest,
                         ::testing::ValuesIn(kBadFiles), [](const auto& info) {
                           std::string n = info.param.file;
                           return n.substr(0, n.find('.'));
                         });

TEST(BadInput, AtLeastTwentyDistinctFiles) {
  EXPECT_GE(std::size(kBadFiles), 20u);
}

TEST(Cli, SolveWritesTheResultFile) {
  const std::string out = ::testing::TempDir() + "/tebvs_good_out.json";
  std::remove(out.c_str());
  const ProgramRun r = Tebvs("solve examples/straight.json --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const nlohmann::json j = nlohmann::json::parse(Slurp(out));
  EXPECT_EQ(j["method"], "teb");
  EXPECT_EQ(j["trajectory"].back()["x"], 4.0);
  EXPECT_GT(j["stats"]["poses"].get<int>(), 10);
  EXPECT_NE(r.err.find("tebvs: examples/straight.json: "), std::string::npos);
}

TEST(Cli, EmbeddedDemoPrintsAResult) {
  const ProgramRun r = Tebvs("solve");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["trajectory"][0]["x"], 2.0);
  EXPECT_EQ(j["trajectory"].back()["x"], 9.0);
}

TEST(Cli, FlagsOverrideTheFile) {
  const ProgramRun base = Tebvs("solve examples/straight.json");
  const ProgramRun slow = Tebvs(
      "solve examples/straight.json --max_vel_x=0.25 --no_outer_iterations 6");
  ASSERT_EQ(base.exit_code, 0);
  ASSERT_EQ(slow.exit_code, 0) << slow.err;
  const auto jb = nlohmann::json::parse(base.out),
             js = nlohmann::json::parse(slow.out);
  EXPECT_GT(js["duration"].get<double>(), 1.5 * jb["duration"].get<double>());
  EXPECT_EQ(js["stats"]["outer_iterations"], 6);
  const ProgramRun noauto =
      Tebvs("solve examples/straight.json --noteb_autosize");
  EXPECT_EQ(noauto.exit_code, 0) << noauto.err;
}

TEST(Cli, BadFlagsAreUsageErrors) {
  ProgramRun r = Tebvs("solve examples/straight.json --max_vel_x=-1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "tebvs: --max_vel_x: must be > 0, got -1\n");
  r = Tebvs("solve examples/straight.json --max_vel_x=abc");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "tebvs: --max_vel_x: expected a value of type double, got 'abc'\n");
  r = Tebvs("solve examples/straight.json --no_such_flag=1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "tebvs: unknown flag --no_such_flag (see tebvs --help)\n");
  r = Tebvs("solve examples/straight.json --dt_hysteresis=0.5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(
      r.err,
      "tebvs: examples/straight.json: /trajectory/dt_hysteresis: must be < "
      "/trajectory/dt_ref (0.3), got 0.5\n");
  r = Tebvs("solve examples/straight.json --method=rrt");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "tebvs: --method: expected teb or teb_vs, got 'rrt'\n");
  r = Tebvs("fly");
  EXPECT_EQ(r.exit_code, 2);
  r = Tebvs("");
  EXPECT_EQ(r.exit_code, 2);
  r = Tebvs("solve no/such/file.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "tebvs: no/such/file.json: cannot open file\n");
}

TEST(Cli, TebVsRunsTheAdmmCoordinator) {
  const ProgramRun r = Tebvs(
      "solve examples/straight.json --method=teb_vs --max_iterations=5 "
      "--max_extra_iterations=0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["method"], "teb_vs");
  EXPECT_EQ(j["admm_history"].size(), 5u);
  EXPECT_EQ(j["stats"]["admm_iterations"], 5);
  EXPECT_EQ(j["admm_history"][0]["iteration"], 1);
}

// tebvs solve --admm_svg: the ADMM history of a TEB-VS plan, checked with
// the other outputs (one file under two names is refused before planning).
TEST(Cli, AdmmSvgDrawsTheHistory) {
  const std::string svg = ::testing::TempDir() + "/tebvs_cli_admm.svg";
  std::remove(svg.c_str());
  ProgramRun r = Tebvs(
      "solve examples/paper_case.json --method=teb_vs "
      "--admm_svg " +
      svg + " --out " + svg + ".json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = Slurp(svg);
  EXPECT_NE(text.find(">primal residual<"), std::string::npos);
  EXPECT_NE(text.find(">rho<"), std::string::npos);
  r = Tebvs("solve examples/paper_case.json --admm_svg " + svg + " --out " +
            svg);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("name the same file"), std::string::npos);
  std::remove(svg.c_str());
  std::remove((svg + ".json").c_str());
}

TEST(Cli, UnwritableOutputIsExitCode1) {
  const ProgramRun r =
      Tebvs("solve examples/straight.json --out /nonexistent/dir/out.json");
  EXPECT_EQ(r.exit_code, 1);
}

TEST(Cli, HelpListsEveryParameterWithItsDefault) {
  for (const char* args : {"--help", "solve --help"}) {
    const ProgramRun r = Tebvs(args);
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find("--max_vel_x (double) default 0.4, > 0"),
              std::string::npos);
    EXPECT_NE(r.out.find("--weight_kinematics_nh (double) default 1000, >= 0"),
              std::string::npos);
    EXPECT_NE(r.out.find("--no_inner_iterations (int) default 5"),
              std::string::npos);
    EXPECT_NE(r.out.find("--adaptive_rho (bool) default false"),
              std::string::npos);
  }
}

// Each command's --help lists the flags it reads, and only those.
TEST(Cli, HelpListsTheCommandsOwnFlags) {
  const ProgramRun summary = Tebvs("sweep-summary --help");
  ASSERT_EQ(summary.exit_code, 0);
  EXPECT_NE(summary.out.find("  --by (string)"), std::string::npos);
  EXPECT_NE(summary.out.find("  --metric (string) default solve_time_ms"),
            std::string::npos);
  EXPECT_EQ(summary.out.find("  --method (string)"), std::string::npos);
  const ProgramRun solve = Tebvs("solve --help");
  // --method is the method row of the name options (core/option_table.h).
  EXPECT_NE(solve.out.find("  [problem]\n  --method (enum) default teb, teb "
                           "or teb_vs: "),
            std::string::npos);
  EXPECT_EQ(solve.out.find("  --by (string)"), std::string::npos);
  const ProgramRun all = Tebvs("--help");
  for (const char* f : {"  --by (", "  --grid (", "  --dump_problems (",
                        "  --json (", "  --admm_svg ("})
    EXPECT_NE(all.out.find(f), std::string::npos) << f;
}

// `tebvs params`: every parameter once, with the defaults and ranges the help
// shows; `--json` the same as an array scripts can read.
TEST(Cli, ParamsListsEveryParameterAsTextAndJson) {
  const ProgramRun text = Tebvs("params");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  std::istringstream lines(text.out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "name\ttype\tdefault\trange\tpath\tdoc");
  int rows = 0;
  bool saw_vel = false, saw_gamma = false;
  while (std::getline(lines, line)) {
    ++rows;
    saw_vel =
        saw_vel ||
        line.rfind("max_vel_x\tdouble\t0.4\t> 0\t/robot/max_vel_x\t", 0) == 0;
    saw_gamma = saw_gamma ||
                line.rfind("gamma\tdouble\t4000\t> 0\t/admm/gamma\t", 0) == 0;
  }
  EXPECT_TRUE(saw_vel);
  EXPECT_TRUE(saw_gamma);

  const ProgramRun json = Tebvs("params --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json all = nlohmann::json::parse(json.out);
  ASSERT_TRUE(all.is_array());
  EXPECT_EQ(static_cast<int>(all.size()), rows);
  bool found = false;
  for (const auto& p : all) {
    if (p["name"] != "no_inner_iterations") continue;
    found = true;
    EXPECT_EQ(p["type"], "int");
    EXPECT_EQ(p["default"], 5);
    EXPECT_EQ(p["min"], 1.0);
    EXPECT_EQ(p["max"], 1000.0);
    EXPECT_EQ(p["path"], "/optimization/no_inner_iterations");
  }
  EXPECT_TRUE(found);
  EXPECT_TRUE(all[0]["max"].is_null());  // max_vel_x has no upper bound

  const ProgramRun bad = Tebvs("params extra");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err,
            "tebvs: params takes no arguments besides --json and "
            "--teb_local_planner\n");
}

// The result JSON of `tebvs ARGS` without the wall-clock figure.
nlohmann::json SolveJson(const std::string& args) {
  const ProgramRun r = Tebvs(args);
  EXPECT_EQ(r.exit_code, 0) << args << ": " << r.err;
  if (r.exit_code != 0) return nlohmann::json();
  nlohmann::json j = nlohmann::json::parse(r.out);
  j["stats"].erase("solve_time_ms");
  return j;
}

// `example` with `edit` applied, written to a file of its own; its path.
std::string EditedExample(const std::string& example, const std::string& tag,
                          void (*edit)(nlohmann::json*)) {
  nlohmann::json j = nlohmann::json::parse(
      Slurp(std::string(TEBVS_SOURCE_DIR) + "/" + example));
  edit(&j);
  const std::string path = ::testing::TempDir() + "/tebvs_cli_" + tag + ".json";
  std::ofstream(path) << j.dump();
  return path;
}

// A name option's flag overrides the file: the plan equals the one of a file
// that says the same, and differs from the file's own.
TEST(Cli, NameOptionFlagsOverrideTheFile) {
  const std::string split_acc = EditedExample(
      "examples/obstacles.json", "split_acc", [](nlohmann::json* j) {
        (*j)["method"] = "teb_vs";
        (*j)["admm"]["split"] = {"acceleration"};
      });
  const std::string split_vel = EditedExample(
      "examples/obstacles.json", "split_vel", [](nlohmann::json* j) {
        (*j)["method"] = "teb_vs";
        (*j)["admm"]["split"] = {"velocity", "kinematics"};
      });
  const nlohmann::json by_flag =
      SolveJson("solve " + split_acc + " --admm_split=velocity,kinematics");
  EXPECT_EQ(by_flag, SolveJson("solve " + split_vel));
  EXPECT_NE(by_flag, SolveJson("solve " + split_acc));
  EXPECT_EQ(by_flag["method"], "teb_vs");

  const std::string diff = EditedExample(
      "examples/car_like_turn.json", "diff",
      [](nlohmann::json* j) { (*j)["robot"]["kinematics"] = "diff_drive"; });
  const nlohmann::json diff_by_flag =
      SolveJson("solve examples/car_like_turn.json --kinematics=diff_drive");
  EXPECT_EQ(diff_by_flag, SolveJson("solve " + diff));
  EXPECT_NE(diff_by_flag, SolveJson("solve examples/car_like_turn.json"));

  const std::string paper =
      EditedExample("examples/obstacles.json", "paper", [](nlohmann::json* j) {
        (*j)["method"] = "teb_vs";
        (*j)["admm"]["preset"] = "paper";
      });
  EXPECT_EQ(SolveJson("solve examples/obstacles.json --method=teb_vs "
                      "--admm_preset=paper"),
            SolveJson("solve " + paper));
  EXPECT_EQ(SolveJson("solve " + paper + " --method=teb")["method"], "teb");
}

TEST(Cli, BadNameOptionFlagsNameTheAllowedValues) {
  const std::pair<const char*, const char*> cases[] = {
      {"--kinematics=tank",
       "tebvs: --kinematics: expected one of diff_drive, car_like, omni, got "
       "'tank'\n"},
      {"--admm_preset=fast",
       "tebvs: --admm_preset: expected paper, got 'fast'\n"},
      {"--admm_split=velocity,speed",
       "tebvs: --admm_split: expected a constraint family (velocity, "
       "angular_velocity, acceleration, angular_acceleration, clearance, "
       "dynamic_clearance, turning_radius, forward_drive, kinematics), got "
       "'speed'\n"},
      // The footprint is an object: set in the file only.
      {"--footprint_type=circle",
       "tebvs: unknown flag --footprint_type (see tebvs --help)\n"},
  };
  for (const auto& [flag, message] : cases) {
    const ProgramRun r =
        Tebvs(std::string("solve examples/straight.json ") + flag);
    EXPECT_EQ(r.exit_code, 2) << flag;
    EXPECT_EQ(r.err, message);
  }
  const ProgramRun sim = Tebvs("simulate --out_dir /nonexistent --method=teb");
  EXPECT_EQ(sim.exit_code, 2);
  EXPECT_EQ(sim.err,
            "tebvs: --method: tebvs simulate runs the planners of --planners "
            "(or the scenario's list)\n");
}

// `tebvs params` and --help list the name options: text rows, JSON with the
// allowed values, help lines (a row without a flag has no "--").
TEST(Cli, ParamsListsTheNameOptions) {
  const ProgramRun text = Tebvs("params");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  for (const char* row :
       {"\nmethod\tenum\tteb\tteb or teb_vs\t/method\t",
        "\nkinematics\tenum\tdiff_drive\tone of diff_drive, car_like, "
        "omni\t/robot/kinematics\t",
        "\nfootprint_type\tenum\tpoint\tone of point, circle, two_circles, "
        "line, polygon\t/robot/footprint/type\t",
        "\nadmm_preset\tenum\tnone\tpaper\t/admm/preset\t",
        "\nadmm_split\tlist\tnone\tany of velocity, angular_velocity, "
        "acceleration, angular_acceleration, clearance, dynamic_clearance, "
        "turning_radius, forward_drive, kinematics\t/admm/split\t"})
    EXPECT_NE(text.out.find(row), std::string::npos) << row;
  const ProgramRun json = Tebvs("params --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json all = nlohmann::json::parse(json.out);
  int seen = 0;
  for (const auto& p : all) {
    if (p["name"] == "kinematics") {
      ++seen;
      EXPECT_EQ(p["type"], "enum");
      EXPECT_EQ(p["default"], "diff_drive");
      EXPECT_EQ(p["values"],
                nlohmann::json::array({"diff_drive", "car_like", "omni"}));
      EXPECT_EQ(p["flag"], true);
      EXPECT_EQ(p["path"], "/robot/kinematics");
    }
    if (p["name"] == "admm_split") {
      ++seen;
      EXPECT_EQ(p["type"], "list");
      EXPECT_EQ(p["default"], nlohmann::json::array());
      EXPECT_EQ(p["values"].size(), 9u);
    }
    if (p["name"] == "admm_preset") {
      ++seen;
      EXPECT_TRUE(p["default"].is_null());
    }
    if (p["name"] == "footprint_type") {
      ++seen;
      EXPECT_EQ(p["flag"], false);
    }
  }
  EXPECT_EQ(seen, 4);
  const ProgramRun help = Tebvs("--help");
  EXPECT_NE(help.out.find("\n  --kinematics (enum) default diff_drive, one of "
                          "diff_drive, car_like, omni: "),
            std::string::npos);
  EXPECT_NE(help.out.find("\n  footprint_type (enum) default point, one of "),
            std::string::npos);
  EXPECT_NE(help.out.find("\n  --admm_split (list) default none, any of "
                          "velocity, "),
            std::string::npos);
}

// `tebvs solve` writes every LM step: as many as stats.ceres_iterations, the
// accepted ones stats.successful_steps, TEB-VS's marked with their ADMM
// iteration.
TEST(Cli, SolveWritesTheSolverHistory) {
  for (const char* method : {"teb", "teb_vs"}) {
    const nlohmann::json j = SolveJson(
        std::string("solve examples/paper_case.json --method=") + method);
    const nlohmann::json& h = j["solver_history"];
    ASSERT_TRUE(h.is_array()) << method;
    EXPECT_GT(h.size(), 0u);
    EXPECT_EQ(h.size(), j["stats"]["ceres_iterations"].get<size_t>());
    size_t accepted = 0, marked = 0;
    for (const auto& s : h) {
      accepted += s["step_is_successful"].get<bool>() ? 1 : 0;
      marked += s.contains("admm_iteration") ? 1 : 0;
    }
    EXPECT_EQ(accepted, j["stats"]["successful_steps"].get<size_t>());
    // TEB-VS's classic first round has no ADMM iteration.
    if (std::string(method) == "teb") {
      EXPECT_EQ(marked, 0u);
    } else {
      EXPECT_GT(marked, 0u);
      EXPECT_EQ(h.back()["admm_iteration"], j["stats"]["admm_iterations"]);
    }
  }
}

}  // namespace

// `tebvs bench`: the rows BenchProblem times, the CSV's shape (that of
// ../shared/bench/teb_local_planner_bench's summary.csv), and the command's
// flags, errors and output.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "admm/admm.h"
#include "apps/bench_command.h"
#include "core/problem_json.h"
#include "test/apps/program_run.h"

namespace {

using tebvs_test::Exists;
using tebvs_test::ProgramRun;
using tebvs_test::Slurp;
using tebvs_test::Tebvs;

constexpr const char* kHeader =
    "scenario,stage,reps,t_min_ms,t_median_ms,t_max_ms,poses,duration_s,max_"
    "vel_viol,max_vel_back_viol,max_theta_viol,max_acc_viol,max_theta_acc_"
    "viol,method";

// A folder of this test's own under the test temp folder.
std::string OwnDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string tag = std::string(info->test_suite_name()) + "_" + info->name();
  for (char& c : tag) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  const std::string dir = ::testing::TempDir() + "/tebvs_bench_" + tag;
  ::mkdir(dir.c_str(), 0755);
  return dir;
}

std::vector<std::vector<std::string>> CsvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    std::string cell;
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

tebvs::Problem Load(const std::string& file) {
  tebvs::StatusOr<tebvs::Problem> p =
      tebvs::LoadProblemFile(std::string(TEBVS_SOURCE_DIR) + "/" + file);
  EXPECT_TRUE(p.ok()) << p.status().message();
  return std::move(p).value();
}

TEST(BenchProblem, ColdAndWarmRowsWithThePlansFigures) {
  for (tebvs::Method method : {tebvs::Method::kTeb, tebvs::Method::kTebVs}) {
    tebvs::Problem problem = Load("examples/paper_case.json");
    problem.method = method;
    tebvs::StatusOr<tebvs::Result> cold = tebvs::MakePlanner().Plan(problem);
    ASSERT_TRUE(cold.ok());
    tebvs::Planner warm_planner = tebvs::MakePlanner();
    tebvs::StatusOr<tebvs::Result> warm = warm_planner.Plan(problem);
    for (int k = 1; k < 3; ++k) warm = warm_planner.Plan(problem);
    ASSERT_TRUE(warm.ok());

    tebvs::StatusOr<std::vector<tebvs::app::BenchRow>> rows =
        tebvs::app::BenchProblem(problem, "paper_case", 4, 3);
    ASSERT_TRUE(rows.ok()) << rows.status().message();
    ASSERT_EQ(rows->size(), 2u);
    const tebvs::app::BenchRow& c = (*rows)[0];
    const tebvs::app::BenchRow& w = (*rows)[1];
    EXPECT_EQ(c.scenario, "paper_case");
    EXPECT_EQ(c.stage, "cold");
    EXPECT_EQ(w.stage, "warm");
    EXPECT_EQ(c.method, tebvs::MethodName(method));
    EXPECT_EQ(c.reps, 4);
    EXPECT_EQ(w.reps, 4);
    // Plans are deterministic: each row is the plan a caller gets.
    EXPECT_EQ(c.poses, cold->stats.poses);
    EXPECT_EQ(c.duration_s, cold->duration);
    EXPECT_EQ(c.max_acc_viol, cold->violations.acceleration);
    EXPECT_EQ(c.max_theta_viol, cold->violations.angular_velocity);
    EXPECT_EQ(c.max_theta_acc_viol, cold->violations.angular_acceleration);
    EXPECT_EQ(w.poses, warm->stats.poses);
    EXPECT_EQ(w.duration_s, warm->duration);
    EXPECT_EQ(w.max_acc_viol, warm->violations.acceleration);
    // Forward and backward split the velocity excess.
    EXPECT_DOUBLE_EQ(std::max(c.max_vel_viol, c.max_vel_back_viol),
                     cold->violations.velocity);
    for (const auto* r : {&c, &w}) {
      EXPECT_GT(r->t_min_ms, 0.0);
      EXPECT_LE(r->t_min_ms, r->t_median_ms);
      EXPECT_LE(r->t_median_ms, r->t_max_ms);
    }
  }
}

TEST(BenchProblem, WarmZeroIsColdOnlyAndBadCountsAreRefused) {
  const tebvs::Problem problem = Load("examples/straight.json");
  auto rows = tebvs::app::BenchProblem(problem, "straight", 1, 0);
  ASSERT_TRUE(rows.ok());
  ASSERT_EQ(rows->size(), 1u);
  EXPECT_EQ((*rows)[0].stage, "cold");
  EXPECT_EQ((*rows)[0].t_min_ms, (*rows)[0].t_max_ms);
  EXPECT_FALSE(tebvs::app::BenchProblem(problem, "straight", 0, 1).ok());
  EXPECT_FALSE(tebvs::app::BenchProblem(problem, "straight", 1, -1).ok());
}

TEST(BenchCsv, HeaderIsTebLocalPlannerBenchsThenMethod) {
  tebvs::app::BenchRow r;
  r.scenario = "A";
  r.stage = "warm";
  r.reps = 7;
  r.t_min_ms = 1.5;
  r.t_median_ms = 2.25;
  r.t_max_ms = 3;
  r.poses = 56;
  r.duration_s = 17.5;
  r.max_vel_viol = 0.125;
  r.max_acc_viol = 0.5;
  r.method = "teb_vs";
  EXPECT_EQ(tebvs::app::BenchCsv({r}),
            std::string(kHeader) +
                "\nA,warm,7,1.5000,2.2500,3.0000,56,17.5000,0.1250,0.0000,0."
                "0000,0.5000,0.0000,teb_vs\n");
}

TEST(BenchCli, WritesTheCsvWithARowPerProblemAndStage) {
  const std::string out = OwnDir() + "/bench.csv";
  std::remove(out.c_str());
  const ProgramRun r = Tebvs(
      "bench examples/straight.json examples/paper_case.json --reps=3 "
      "--warm=2 --method=teb_vs --out=" +
      out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = CsvRows(Slurp(out));
  ASSERT_EQ(rows.size(), 5u);
  std::string header;
  for (const std::string& c : rows[0])
    header += (header.empty() ? "" : ",") + c;
  EXPECT_EQ(header, kHeader);
  const char* expect[4][2] = {{"straight", "cold"},
                              {"straight", "warm"},
                              {"paper_case", "cold"},
                              {"paper_case", "warm"}};
  for (int i = 0; i < 4; ++i) {
    const auto& row = rows[i + 1];
    ASSERT_EQ(row.size(), 14u);
    EXPECT_EQ(row[0], expect[i][0]);
    EXPECT_EQ(row[1], expect[i][1]);
    EXPECT_EQ(row[2], "3");
    EXPECT_EQ(row[13], "teb_vs");
  }
  // The table on stdout has the same rows.
  EXPECT_NE(r.out.find("| paper_case | teb_vs | warm | 3 | "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.err.find("tebvs: bench: first plan of the process "),
            std::string::npos);

  // poses and duration are those of `tebvs solve`.
  const std::string json = OwnDir() + "/solve.json";
  ASSERT_EQ(
      Tebvs("solve examples/paper_case.json --method=teb_vs --out=" + json)
          .exit_code,
      0);
  const nlohmann::json j = nlohmann::json::parse(Slurp(json));
  EXPECT_EQ(std::stoi(rows[3][6]), j["stats"]["poses"].get<int>());
  EXPECT_NEAR(std::stod(rows[3][7]), j["duration"].get<double>(), 1e-4);
}

TEST(BenchCli, ParameterFlagsApplyToEveryProblem) {
  const std::string out = OwnDir() + "/bench.csv";
  const ProgramRun fine = Tebvs(
      "bench examples/straight.json --reps=1 --warm=0 --dt_ref=0.2 --out=" +
      out);
  ASSERT_EQ(fine.exit_code, 0) << fine.err;
  const int fine_poses = std::stoi(CsvRows(Slurp(out))[1][6]);
  const ProgramRun coarse = Tebvs(
      "bench examples/straight.json --reps=1 --warm=0 --dt_ref=0.6 --out=" +
      out);
  ASSERT_EQ(coarse.exit_code, 0) << coarse.err;
  const auto rows = CsvRows(Slurp(out));
  ASSERT_EQ(rows.size(), 2u);  // replaced, not appended to
  EXPECT_GT(fine_poses, 2 * std::stoi(rows[1][6]));
}

TEST(BenchCli, BadInputIsExitCode2WithOneLineAndNoOutput) {
  const std::string out = OwnDir() + "/bench.csv";
  std::remove(out.c_str());
  const struct {
    const char* args;
    const char* err;
  } cases[] = {
      {"bench", "tebvs: bench needs PROBLEM.json files\n"},
      {"bench examples/straight.json --reps=0",
       "tebvs: --reps: expected 1 to 1000000, got 0\n"},
      {"bench examples/straight.json --warm=-1",
       "tebvs: --warm: expected 0 to 100000, got -1\n"},
      {"bench examples/straight.json --reps=many",
       "tebvs: --reps: expected a value of type int32, got 'many'\n"},
      {"bench examples/straight.json --method=fast",
       "tebvs: --method: expected teb or teb_vs, got 'fast'\n"},
      {"bench examples/straight.json test/data/bad/zero_acc_lim_x.json",
       "tebvs: test/data/bad/zero_acc_lim_x.json: /robot/acc_lim_x: must be > "
       "0, got 0\n"},
      {"bench examples/straight.json --max_vel_x=-1",
       "tebvs: --max_vel_x: must be > 0, got -1\n"},
      {"bench examples/straight.json --out=examples",
       "tebvs: --out: examples: is a directory; expected a file\n"},
  };
  for (const auto& c : cases) {
    const std::string args = c.args;
    const ProgramRun r =
        Tebvs(args.find("--out=") == std::string::npos ? args + " --out=" + out
                                                       : args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_EQ(r.err, c.err) << c.args;
    EXPECT_EQ(r.out, "") << c.args;
    EXPECT_FALSE(Exists(out)) << c.args;
  }
  const ProgramRun missing = Tebvs("bench no/such.json");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("no/such.json"), std::string::npos);
}

TEST(BenchCli, OutputThatIsAnInputIsRefusedAndLeftAlone) {
  const std::string dir = OwnDir();
  const std::string problem = dir + "/p.json";
  {
    const std::string text =
        Slurp(std::string(TEBVS_SOURCE_DIR) + "/examples/straight.json");
    FILE* f = std::fopen(problem.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(text.c_str(), f);
    std::fclose(f);
  }
  const std::string before = Slurp(problem);
  const ProgramRun r =
      Tebvs("bench " + problem + " --reps=1 --warm=0 --out=" + problem);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  EXPECT_EQ(Slurp(problem), before);
  const ProgramRun unwritable =
      Tebvs("bench " + problem + " --reps=1 --warm=0 --out=" + dir +
            "/missing/b.csv");
  EXPECT_EQ(unwritable.exit_code, 1);
}

// --ros_params reads a teb_local_planner YAML as solve does (the band's
// duration is solve's with the same file, not the plain problem's), and the
// YAML is an input --out must not replace.
TEST(BenchCli, RosParamsApplyAndTheYamlIsAnInput) {
  const std::string dir = OwnDir();
  const std::string out = dir + "/bench_ros.csv";
  const std::string yaml = dir + "/teb.yaml";
  {
    const std::string text =
        Slurp(std::string(TEBVS_SOURCE_DIR) +
              "/test/data/ros_params/turtlebot3_burger.yaml");
    FILE* f = std::fopen(yaml.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(text.c_str(), f);
    std::fclose(f);
  }
  ProgramRun r =
      Tebvs("bench examples/straight.json --reps=1 --warm=0 --out=" + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double plain = std::stod(CsvRows(Slurp(out))[1][7]);
  r = Tebvs("bench examples/straight.json --reps=1 --warm=0 --ros_params=" +
            yaml + " --out=" + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("not applied"), std::string::npos) << r.err;
  const double with_yaml = std::stod(CsvRows(Slurp(out))[1][7]);
  EXPECT_GT(std::abs(with_yaml - plain), 0.1);
  const std::string json = dir + "/solve_ros.json";
  ASSERT_EQ(Tebvs("solve examples/straight.json --ros_params=" + yaml +
                  " --out=" + json)
                .exit_code,
            0);
  EXPECT_NEAR(with_yaml,
              nlohmann::json::parse(Slurp(json))["duration"].get<double>(),
              1e-4);
  const std::string before = Slurp(yaml);
  r = Tebvs("bench examples/straight.json --reps=1 --warm=0 --ros_params=" +
            yaml + " --out=" + yaml);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(Slurp(yaml), before);
}

TEST(BenchCli, HelpListsTheBenchFlags) {
  const ProgramRun r = Tebvs("bench --help");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("  --reps (int) default 100"), std::string::npos);
  EXPECT_NE(r.out.find("  --warm (int) default 10"), std::string::npos);
  EXPECT_NE(r.out.find("  tebvs bench PROBLEM.json..."), std::string::npos);
  EXPECT_EQ(r.out.find("  --grid ("), std::string::npos);
}

}  // namespace

// tebvs sweep and sweep-summary: the parameter space, validation before any
// job, shards, determinism across thread counts, resume, and the summary's
// statistics.
#include "apps/sweep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "apps/sweep_summary.h"
#include "test/apps/program_run.h"
#include "test/svg_elements.h"

namespace tebvs::app {
namespace {

using tebvs_test::Exists;
using tebvs_test::ProgramRun;
using tebvs_test::Slurp;
using tebvs_test::Tebvs;

TEST(SweepGrid, ListsAndRangesExpandToTheirCartesianProduct) {
  StatusOr<std::vector<SweepAxis>> axes =
      ParseGrid("weight_kinematics_nh=100,1000; dt_ref=0.1:0.1:0.5", false);
  ASSERT_TRUE(axes.ok()) << axes.status().message();
  ASSERT_EQ(axes->size(), 2u);
  EXPECT_STREQ((*axes)[0].param->name, "weight_kinematics_nh");
  EXPECT_EQ((*axes)[1].values, (std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5}));
  const auto points = SweepPoints(*axes, 0, 1);
  ASSERT_EQ(points.size(), 10u);
  EXPECT_EQ(points[0], (std::vector<double>{100, 0.1}));  // first axis slowest
  EXPECT_EQ(points[4], (std::vector<double>{100, 0.5}));
  EXPECT_EQ(points[5], (std::vector<double>{1000, 0.1}));
  EXPECT_EQ(points[9], (std::vector<double>{1000, 0.5}));
  // Ranges and lists mix; a bool takes true / false.
  axes =
      ParseGrid("no_inner_iterations=1:2:7,10;teb_autosize=true,false", false);
  ASSERT_TRUE(axes.ok()) << axes.status().message();
  EXPECT_EQ((*axes)[0].values, (std::vector<double>{1, 3, 5, 7, 10}));
  EXPECT_EQ((*axes)[1].values, (std::vector<double>{1, 0}));
  EXPECT_EQ(SweepPoints(*axes, 0, 1).size(), 10u);
  // No grid: one point, no values.
  EXPECT_EQ(SweepPoints({}, 0, 1), (std::vector<std::vector<double>>{{}}));
}

TEST(SweepGrid, RandomSamplesStayInTheirRangesAndFollowTheSeed) {
  StatusOr<std::vector<SweepAxis>> axes = ParseGrid(
      "dt_ref=0.1:0.5;no_inner_iterations=2:6;weight_adapt_factor", true);
  ASSERT_FALSE(axes.ok());  // weight_adapt_factor's declared range is unbounded
  EXPECT_EQ(axes.status().message(),
            "--grid: weight_adapt_factor: its declared range (>= 1) is "
            "unbounded; give one as weight_adapt_factor=lo:hi");
  axes = ParseGrid("dt_ref=0.1:0.5;no_inner_iterations=2:6", true);
  ASSERT_TRUE(axes.ok()) << axes.status().message();
  const auto a = SweepPoints(*axes, 64, 7), b = SweepPoints(*axes, 64, 7),
             c = SweepPoints(*axes, 64, 8);
  ASSERT_EQ(a.size(), 64u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  std::set<double> ints;
  for (const auto& p : a) {
    EXPECT_GE(p[0], 0.1);
    EXPECT_LE(p[0], 0.5);
    EXPECT_EQ(p[1], std::floor(p[1]));
    EXPECT_GE(p[1], 2);
    EXPECT_LE(p[1], 6);
    ints.insert(p[1]);
  }
  EXPECT_EQ(ints.size(), 5u);  // 64 samples hit every integer of 2..6
}

TEST(SweepGrid, BadSpacesAreRejectedWithTheirReason) {
  const std::pair<const char*, const char*> cases[] = {
      {"speed=1,2", "--grid: unknown parameter 'speed' (see tebvs params)"},
      {"max_vel_x=0.5,-1", "--grid: max_vel_x: must be > 0, got -1"},
      {"dt_ref",
       "--grid: dt_ref: expected name=v1,v2,... or name=start:step:end"},
      {"dt_ref=0.1:0:0.5",
       "--grid: dt_ref: expected start:step:end with step > 0 and end >= "
       "start, "
       "got '0.1:0:0.5'"},
      {"dt_ref=abc", "--grid: dt_ref: expected a number, got 'abc'"},
      {"no_inner_iterations=2.5",
       "--grid: no_inner_iterations: expected an integer, got '2.5'"},
      {"dt_ref=0.2;dt_ref=0.3", "--grid: 'dt_ref' given twice"},
      {"dt_ref=1:2",
       "--grid: dt_ref: expected a value or start:step:end, got '1:2'"},
      // Name options are not axes (docs/sweeps.md).
      {"kinematics=diff_drive,omni",
       "--grid: 'kinematics' is a name option (one of diff_drive, car_like, "
       "omni), not a sweep axis: set it in the problem files, one sweep per "
       "value (docs/sweeps.md)"},
      {"method=teb",
       "--grid: 'method' is a name option (teb or teb_vs), not a sweep axis: "
       "use --methods"},
      {"admm_split",
       "--grid: 'admm_split' is a name option (any of velocity, "
       "angular_velocity, acceleration, angular_acceleration, clearance, "
       "dynamic_clearance, turning_radius, forward_drive, kinematics), not a "
       "sweep axis: set it in the problem files, one sweep per value "
       "(docs/sweeps.md)"},
  };
  for (const auto& [grid, message] : cases) {
    StatusOr<std::vector<SweepAxis>> axes = ParseGrid(grid, false);
    ASSERT_FALSE(axes.ok()) << grid;
    EXPECT_EQ(axes.status().message(), message) << grid;
  }
}

TEST(SweepGrid, SpacesBeyondAMillionPointsAreRefused) {
  StatusOr<std::vector<SweepAxis>> axes = ParseGrid(
      "dt_ref=0.1:0.00001:0.5;weight_obstacle=1:1:100;weight_inflation=0,1",
      false);
  ASSERT_TRUE(axes.ok()) << axes.status().message();
  EXPECT_EQ(CheckSpaceSize(*axes, 0).message(),
            "--grid: 8000200 points; at most 1000000 per sweep");
  axes = ParseGrid("dt_ref=0.1:0.01:0.5;weight_obstacle=1:1:100", false);
  EXPECT_TRUE(CheckSpaceSize(*axes, 0).ok());
  axes = ParseGrid("dt_ref=0.1:0.5", true);
  EXPECT_FALSE(CheckSpaceSize(*axes, 2000000).ok());
  EXPECT_TRUE(CheckSpaceSize(*axes, 64).ok());
}

TEST(SweepShards, PartitionTheJobListExactly) {
  const auto jobs = MakeJobs({"a.json", "b.json", "c.json"}, {"teb", "teb_vs"},
                             {{1.0}, {2.0}, {3.0}, {4.0}, {5.0}});
  ASSERT_EQ(jobs.size(), 30u);
  for (int n : {1, 2, 3, 7, 30, 31}) {
    std::vector<int> seen(jobs.size(), 0);
    for (int i = 0; i < n; ++i) {
      for (const SweepJob& j : SelectShard(jobs, {i, n})) ++seen[j.index];
    }
    for (size_t k = 0; k < seen.size(); ++k)
      EXPECT_EQ(seen[k], 1) << "n " << n << " job " << k;
  }
  EXPECT_TRUE(ParseShard("2/3").ok());
  EXPECT_EQ(ParseShard("3/3").status().message(),
            "--shard: expected i/n with 0 <= i < n, got '3/3'");
  EXPECT_FALSE(ParseShard("1").ok());
  EXPECT_FALSE(ParseShard("a/2").ok());
}

TEST(SweepRows, CsvQuotingRoundTrips) {
  const std::vector<std::string> f = {"plain", "a,b", "say \"hi\"", ""};
  StatusOr<std::vector<std::string>> back = ParseCsvLine(CsvLine(f));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, f);
  EXPECT_EQ(CsvLine(f), "plain,\"a,b\",\"say \"\"hi\"\"\",");
}

// Each {column name, value} of `expected` stands in `row` under that name.
void ExpectColumns(const std::vector<std::string>& columns,
                   const std::vector<std::string>& row,
                   const std::map<std::string, std::string>& expected) {
  ASSERT_EQ(row.size(), columns.size());
  for (const auto& [name, value] : expected) {
    const auto it = std::find(columns.begin(), columns.end(), name);
    ASSERT_NE(it, columns.end()) << name;
    EXPECT_EQ(row[it - columns.begin()], value) << name;
  }
}

TEST(SweepRows, ValuesStandInTheColumnsOfTheirNames) {
  StatusOr<std::vector<SweepAxis>> axes =
      ParseGrid("max_vel_x=0.4;dt_ref=0.3", false);
  ASSERT_TRUE(axes.ok());
  SweepJob job;
  job.index = 7;
  job.problem = "p.json";
  job.method = "teb";
  job.values = {0.4, 0.3};
  Result r;
  r.status = PlanStatus::kConverged;
  r.duration = 2.5;
  r.min_clearance = 0.3;
  r.violations.velocity = 0.01;
  const std::vector<std::string> cols = RowColumns(*axes);
  ExpectColumns(cols, RowValues(job, *axes, r),
                {{"job", "7"},
                 {"dt_ref", "0.3"},
                 {"status", "converged"},
                 {"duration_s", "2.5"},
                 {"min_clearance_m", "0.3"},
                 {"violation_velocity", "0.01"}});
  ExpectColumns(cols, ErrorRowValues(job, *axes, false),
                {{"max_vel_x", "0.4"}, {"status", "error"}});

  job.seed = 3;
  RunMetrics m;
  m.outcome = Outcome::kReached;
  m.reached = true;
  m.time = 4;
  m.variation[kDomegaRotation].mean = 0.2;
  m.variation[kDvLinear].stddev = 0.05;
  const std::vector<std::string> sc_cols = RowColumns(*axes, true);
  ExpectColumns(sc_cols, ScenarioRowValues(job, *axes, m),
                {{"seed", "3"},
                 {"status", "reached"},
                 {"time_s", "4"},
                 {"domega_rotation_mean", "0.2"},
                 {"dv_rotation_mean", "0"},
                 {"dv_linear_std", "0.05"},
                 {"min_clearance_m", ""}});
  ExpectColumns(sc_cols, ErrorRowValues(job, *axes, true),
                {{"status", "error"}, {"time_s", ""}});
}

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// Two shards of a fixture: means and sample standard deviations by hand.
TEST(SweepSummary, MeansAndSpreadsAgainstHandValues) {
  const std::string head =
      "job,key,problem,method,dt_ref,status,duration_s,solve_time_ms\n";
  const std::string a =
      Write("summary_a.csv", head +
                                 "0,k0,p1,teb,0.2,converged,10,1\n"
                                 "1,k1,p2,teb,0.2,converged,14,3\n"
                                 "2,k2,p1,teb,0.3,converged,9,2\n");
  const std::string b = Write("summary_b.csv",
                              head +
                                  "3,k3,p2,teb,0.3,converged,7,6\n"
                                  "4,k4,p1,teb_vs,0.2,converged,12,5\n"
                                  "1,k1,p2,teb,0.2,converged,14,3\n");  // dup
  RowTable t;
  for (const std::string& f : {a, b}) {
    StatusOr<RowTable> r = ReadRows(f);
    ASSERT_TRUE(r.ok()) << r.status().message();
    t.columns = r->columns;
    for (auto& row : r->rows) t.rows.push_back(row);
  }
  t.rows.pop_back();  // the duplicate (the command drops it by key)
  SummaryOptions options;
  options.by = {"dt_ref"};
  options.objectives = {{"duration_s", false}};
  StatusOr<std::vector<SummaryGroup>> g = Summarize(t, options);
  ASSERT_TRUE(g.ok()) << g.status().message();
  ASSERT_EQ(g->size(), 3u);
  EXPECT_EQ((*g)[0].method, "teb");
  EXPECT_EQ((*g)[0].by_values, std::vector<std::string>{"0.2"});
  EXPECT_EQ((*g)[0].count, 2);
  EXPECT_DOUBLE_EQ((*g)[0].mean.at("duration_s"), 12.0);
  EXPECT_DOUBLE_EQ((*g)[0].stddev.at("duration_s"), std::sqrt(8.0));
  EXPECT_DOUBLE_EQ((*g)[1].mean.at("duration_s"), 8.0);
  EXPECT_DOUBLE_EQ((*g)[1].mean.at("solve_time_ms"), 4.0);
  EXPECT_DOUBLE_EQ((*g)[1].stddev.at("solve_time_ms"), std::sqrt(8.0));
  EXPECT_EQ((*g)[2].method, "teb_vs");
  EXPECT_DOUBLE_EQ((*g)[2].stddev.at("duration_s"), 0.0);
  const std::string title = SummaryTitle(t, options, *g);
  EXPECT_EQ(title,
            "duration_s (min) by dt_ref: 2 problems, 2 methods, 5 rows (0 "
            "failed)");
  const std::string table = SummaryTable(*g, options, title);
  EXPECT_EQ(table.rfind("## " + title + "\n", 0), 0u) << table;
  EXPECT_NE(table.find("| teb * | 0.3 | 2 | 0 | 8 (1.4) |"), std::string::npos)
      << table;

  // The command merges the shards (the duplicate once) and writes the plot.
  const std::string svg = ::testing::TempDir() + "/summary.svg";
  std::remove(svg.c_str());
  const ProgramRun r = Tebvs("sweep-summary " + a + " " + b +
                             " --by=dt_ref --metric=duration_s --svg=" + svg);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, table);
  const std::string plot = Slurp(svg);
  EXPECT_NE(plot.find("<svg"), std::string::npos);
  EXPECT_NE(plot.find(">teb</text>"), std::string::npos);  // legend
  EXPECT_NE(plot.find(">teb_vs</text>"), std::string::npos);
  EXPECT_NE(plot.find(">dt_ref</text>"), std::string::npos);  // x axis label
  EXPECT_NE(plot.find("mean duration_s (min)"), std::string::npos);
}

// The "*" rows of a summary table: "method by-values..." of each.
std::vector<std::string> BestRows(const std::string& table) {
  std::vector<std::string> out;
  std::istringstream in(table);
  for (std::string line; std::getline(in, line);) {
    const size_t star = line.find(" * |");
    if (line.rfind("| ", 0) != 0 || star == std::string::npos) continue;
    // "| teb * | 0.4 | ..." -> "teb 0.4"
    const size_t next = line.find(" |", star + 5);
    out.push_back(line.substr(2, star - 2) + " " +
                  line.substr(star + 5, next - star - 5));
  }
  return out;
}

const char* kFeasibilityRows =
    "job,key,problem,method,dt_ref,status,feasible,duration_s,solve_time_ms,"
    "min_clearance_m\n"
    "0,k0,p1,teb,0.2,converged,1,5,5,0.3\n"
    "1,k1,p1,teb,0.3,converged,0,4,1,0.5\n"  // fastest, widest, infeasible
    "2,k2,p1,teb,0.4,converged,1,6,3,0.2\n"
    "3,k3,p1,teb,0.5,error,0,,,\n";

// The best is chosen among the feasible rows, in each objective's direction;
// the failed rows are counted.
TEST(SweepSummary, BestIsFeasibleAndFollowsTheDirection) {
  const std::string f = Write("summary_feasible.csv", kFeasibilityRows);
  const std::pair<std::string, std::string> cases[] = {
      {"solve_time_ms", "teb 0.4"},  // 0.3 is faster but infeasible
      {"solve_time_ms:max", "teb 0.2"},
      {"min_clearance_m", "teb 0.2"},  // larger is better by default
      {"min_clearance_m:min", "teb 0.4"},
      {"duration_s:max,solve_time_ms", "teb 0.4"},
  };
  for (const auto& [metric, best] : cases) {
    const ProgramRun r =
        Tebvs("sweep-summary " + f + " --by=dt_ref --metric=" + metric);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(BestRows(r.out), std::vector<std::string>{best}) << metric << "\n"
                                                               << r.out;
    EXPECT_NE(r.out.find("4 rows (2 failed)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("| teb | 0.3 | 1 | 1 | - |"), std::string::npos)
        << r.out;  // no objective value from an infeasible row
  }
  const ProgramRun r = Tebvs("sweep-summary " + f + " --by=dt_ref");
  EXPECT_NE(r.out.find("min_clearance_m min |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| 0.2 |\n"), std::string::npos) << r.out;  // 0.4's
}

// --baseline: each problem's rows as ratios to its own baseline row, so that
// a slow problem does not dominate the means.
TEST(SweepSummary, BaselineNormalisesPerProblem) {
  const std::string f =
      Write("summary_baseline.csv",
            "job,key,problem,method,dt_ref,status,feasible,solve_time_ms\n"
            "0,k0,p1,teb,0.2,converged,1,100\n"
            "1,k1,p2,teb,0.2,converged,1,1\n"
            "2,k2,p1,teb,0.30,converged,1,200\n"
            "3,k3,p2,teb,0.30,converged,1,4\n");
  StatusOr<RowTable> t = ReadRows(f);
  ASSERT_TRUE(t.ok());
  SummaryOptions o;
  o.by = {"dt_ref"};
  o.objectives = {{"solve_time_ms", false}};
  StatusOr<std::vector<SummaryGroup>> raw = Summarize(*t, o);
  ASSERT_TRUE(raw.ok());
  EXPECT_DOUBLE_EQ((*raw)[1].objective_mean.at("solve_time_ms"), 102.0);
  o.baseline = {{"dt_ref", "0.2"}};
  StatusOr<std::vector<SummaryGroup>> g = Summarize(*t, o);
  ASSERT_TRUE(g.ok()) << g.status().message();
  EXPECT_DOUBLE_EQ((*g)[0].objective_mean.at("solve_time_ms"), 1.0);
  EXPECT_DOUBLE_EQ((*g)[1].objective_mean.at("solve_time_ms"), 3.0);
  EXPECT_DOUBLE_EQ((*g)[1].objective_stddev.at("solve_time_ms"),
                   std::sqrt(2.0));
  // method=teb: each method against TEB on the same problem and setting.
  RowTable two = *t;
  for (auto row : t->rows) {
    row[1] += "vs", row[3] = "teb_vs", row[7] = row[2] == "p1" ? "50" : "3";
    two.rows.push_back(row);
  }
  o.baseline = {{"method", "teb"}};
  g = Summarize(two, o);
  ASSERT_TRUE(g.ok()) << g.status().message();
  ASSERT_EQ(g->size(), 4u);
  EXPECT_EQ((*g)[2].method, "teb_vs");
  EXPECT_DOUBLE_EQ((*g)[2].objective_mean.at("solve_time_ms"), 1.75);  // .5, 3
  EXPECT_DOUBLE_EQ((*g)[3].objective_mean.at("solve_time_ms"),
                   0.5);  // .25, .75
  for (const auto& [flag, message] :
       std::vector<std::pair<std::string, std::string>>{
           {"--baseline=dt_ref=0.7",
            "tebvs: --baseline: no row has that setting\n"},
           {"--baseline=problem=p1",
            "tebvs: --baseline: 'problem' is not a swept parameter or "
            "method\n"},
           {"--baseline=dt_ref",
            "tebvs: --baseline: expected "
            "name=value[;name=value], got 'dt_ref'\n"},
           {"--metric=solve_time_ms:up",
            "tebvs: --metric: expected solve_time_ms:min or "
            "solve_time_ms:max, got 'solve_time_ms:up'\n"},
           {"--metric=solve_time_ms:",
            "tebvs: --metric: expected solve_time_ms:min or "
            "solve_time_ms:max, got 'solve_time_ms:'\n"},
           {"--metric=bogus", "tebvs: --metric: unknown metric 'bogus'\n"}}) {
    const std::string svg = ::testing::TempDir() + "/summary_bad.svg";
    std::remove(svg.c_str());
    const ProgramRun r =
        Tebvs("sweep-summary " + f + " --by=dt_ref " + flag + " --svg=" + svg);
    EXPECT_EQ(r.exit_code, 2) << flag;
    EXPECT_EQ(r.err, message) << flag;
    EXPECT_FALSE(Exists(svg)) << flag;
  }
}

TEST(SweepSummary, GeometricValuesGetALogAxis) {
  EXPECT_TRUE(GeometricValues({10, 50, 200}));
  EXPECT_TRUE(GeometricValues({1000, 1, 10, 100}));
  EXPECT_TRUE(GeometricValues({100, 1000}));
  EXPECT_FALSE(GeometricValues({0.1, 0.2, 0.3}));
  EXPECT_FALSE(GeometricValues({1, 5, 10, 15, 20}));
  EXPECT_FALSE(GeometricValues({0, 10, 100}));
}

using tebvs_test::SvgElements;
using tebvs_test::SvgLegendEntries;

// Two objectives: the Pareto front among the groups with the fewest failed
// rows, in the table and drawn below the plot.
TEST(SweepSummary, TwoObjectivesGiveTheParetoFront) {
  const std::string f = Write(
      "summary_pareto.csv",
      "job,key,problem,method,dt_ref,status,feasible,solve_time_ms,"
      "min_clearance_m\n"
      "0,k0,p1,teb,0.1,converged,1,1,0.1\n"    // fastest
      "1,k1,p1,teb,0.2,converged,1,2,0.3\n"    // on the front
      "2,k2,p1,teb,0.3,converged,1,3,0.2\n"    // dominated by 0.2
      "3,k3,p1,teb,0.4,converged,1,4,0.5\n"    // widest feasible
      "4,k4,p1,teb,0.5,converged,0,0.5,0.9\n"  // dominates all, infeasible
  );
  StatusOr<RowTable> t = ReadRows(f);
  ASSERT_TRUE(t.ok());
  SummaryOptions o;
  o.by = {"dt_ref"};
  o.objectives = {{"solve_time_ms", false}, {"min_clearance_m", true}};
  StatusOr<std::vector<SummaryGroup>> g = Summarize(*t, o);
  ASSERT_TRUE(g.ok());
  EXPECT_EQ(ParetoFront(*g, o.objectives), (std::vector<int>{0, 1, 3}));
  o.objectives[1].maximize = false;  // both smaller: 0.1 dominates
  EXPECT_EQ(ParetoFront(*g, o.objectives), (std::vector<int>{0}));
  EXPECT_TRUE(ParetoFront(*g, {{"solve_time_ms", false}}).empty());

  const std::string svg = ::testing::TempDir() + "/summary_pareto.svg";
  std::remove(svg.c_str());
  const ProgramRun r =
      Tebvs("sweep-summary " + f +
            " --by=dt_ref --metric=solve_time_ms,min_clearance_m --svg=" + svg);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> on_front;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);)
    if (line.size() > 7 && line.substr(line.size() - 7) == "| yes |")
      on_front.push_back(line.substr(0, line.find(" |", 8)));
  EXPECT_EQ(on_front, (std::vector<std::string>{"| teb * | 0.1", "| teb | 0.2",
                                                "| teb | 0.4"}))
      << r.out;
  const std::string plot = Slurp(svg);
  EXPECT_EQ(SvgElements(plot, "circle", "pareto").size(), 3u);
  // dt_ref 0.5 has no feasible row: crossed on the line plot.
  EXPECT_EQ(SvgElements(plot, "text", "no-success").size(), 1u);
  EXPECT_NE(plot.find(">teb 0.2</text>"), std::string::npos);
  EXPECT_NE(plot.find("Pareto front: solve_time_ms (min) against "
                      "min_clearance_m (max)"),
            std::string::npos);
  const std::vector<std::string> legend = SvgLegendEntries(plot);
  EXPECT_EQ(std::count(legend.begin(), legend.end(), "ringed: Pareto front"),
            1);
  EXPECT_EQ(std::count(legend.begin(), legend.end(), "x: no successful row"),
            1);
}

// Two parameters: a heatmap per method, one cell per setting holding its
// mean over the feasible rows, the best (feasible first) outlined.
TEST(SweepSummary, TwoParametersMakeHeatmapsWithTheBestMarked) {
  std::string text =
      "job,key,problem,method,dt_ref,weight_kinematics_nh,status,feasible,"
      "solve_time_ms\n";
  int job = 0;
  for (const char* method : {"teb", "teb_vs"})
    for (const char* dt : {"0.2", "0.3"})
      for (const char* w : {"10", "50", "200"})
        for (const char* p : {"p1", "p2"}) {
          const std::string k = std::to_string(job);
          // The time: 10 * dt + w / 10, p2 twice p1; teb at 0.2 / 10 is
          // fastest but infeasible on p2.
          double ms = (10 * std::atof(dt) + std::atof(w) / 10) *
                      (std::string(p) == "p2" ? 2 : 1);
          const bool infeasible =
              std::string(method) == "teb" && std::string(dt) == "0.2" &&
              std::string(w) == "10" && std::string(p) == "p2";
          if (std::string(method) == "teb_vs") ms += 3;
          text += k + ",k" + k + "," + p + "," + method + "," + dt + "," + w +
                  ",converged," + (infeasible ? "0" : "1") + "," +
                  FormatNumber(ms) + "\n";
          ++job;
        }
  const std::string f = Write("summary_heat.csv", text);
  const std::string svg = ::testing::TempDir() + "/summary_heat.svg";
  std::remove(svg.c_str());
  const ProgramRun r = Tebvs("sweep-summary " + f +
                             " --by=dt_ref,weight_kinematics_nh --svg=" + svg);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string plot = Slurp(svg);
  const auto cells = SvgElements(plot, "rect", "cell");
  ASSERT_EQ(cells.size(), 12u) << plot;  // 2 methods x 2 x 3 settings
  std::map<std::string, std::string> mean, failed;
  std::vector<std::string> best;
  for (const auto& c : cells) {
    const std::string at = c.at("data-x") + "/" + c.at("data-y");
    if (c.at("class") == "cell best") best.push_back(at);
    // Cells are drawn method by method: the first six are teb's.
    if (mean.size() < 6 && !mean.count(at)) {
      mean[at] = c.at("data-mean");
      failed[at] = c.at("data-failed");
    }
  }
  EXPECT_EQ(mean.at("0.2/10"), "3");  // p1 only: 2 + 1
  EXPECT_EQ(failed.at("0.2/10"), "1");
  EXPECT_EQ(mean.at("0.3/10"), "6");  // (4 + 8) / 2
  EXPECT_EQ(mean.at("0.3/200"), "34.5");
  // teb at 0.3 / 10 (teb_vs is 3 ms slower, 0.2 / 10 has an infeasible row).
  EXPECT_EQ(best, std::vector<std::string>{"0.3/10"});
  EXPECT_EQ(BestRows(r.out), std::vector<std::string>{"teb 0.3"});
  EXPECT_EQ(
      SvgLegendEntries(plot),
      (std::vector<std::string>{"3 (better)", "37.5 (worse)",
                                "no successful row", "outlined, *: best"}));
  EXPECT_NE(plot.find("solve_time_ms (min) by dt_ref x weight_kinematics_nh"),
            std::string::npos);

  // One parameter: lines with error bars, a log axis for 10 / 50 / 200.
  std::remove(svg.c_str());
  const ProgramRun one =
      Tebvs("sweep-summary " + f + " --by=weight_kinematics_nh --svg=" + svg);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const std::string lines = Slurp(svg);
  EXPECT_EQ(SvgElements(lines, "path", "error-bar").size(), 6u);
  EXPECT_EQ(SvgElements(lines, "circle", "best").size(), 1u);
  EXPECT_NE(lines.find(">weight_kinematics_nh (log scale)</text>"),
            std::string::npos);
  EXPECT_EQ(SvgLegendEntries(lines),
            (std::vector<std::string>{"teb", "teb_vs", "error bars: +-1 sd",
                                      "ringed: best"}));
  // Three parameters cannot be drawn: refused before anything is written.
  std::remove(svg.c_str());
  const ProgramRun three = Tebvs("sweep-summary " + f +
                                 " --by=dt_ref,weight_kinematics_nh,problem "
                                 "--svg=" +
                                 svg);
  EXPECT_EQ(three.exit_code, 2);
  EXPECT_FALSE(Exists(svg));
}

// Every column but the wall-clock solve time.
std::vector<std::vector<std::string>> StableRows(const std::string& path) {
  StatusOr<RowTable> t = ReadRows(path);
  EXPECT_TRUE(t.ok()) << t.status().message();
  if (!t.ok()) return {};
  size_t skip = 0;
  while (skip < t->columns.size() && t->columns[skip] != "solve_time_ms")
    ++skip;
  std::vector<std::vector<std::string>> rows = t->rows;
  for (auto& row : rows) row.erase(row.begin() + skip);
  return rows;
}

const char* kSweep =
    "sweep examples/straight.json examples/omni.json "
    "--grid=\"dt_ref=0.25,0.35;weight_kinematics_nh=500,1000\" --out ";

TEST(SweepCommand, SameRowsForOneAndTwoThreadsAndResumeSkipsDoneJobs) {
  const std::string one = ::testing::TempDir() + "/sweep_1.csv";
  const std::string two = ::testing::TempDir() + "/sweep_2.csv";
  std::remove(one.c_str());
  std::remove(two.c_str());
  ProgramRun r = Tebvs(std::string(kSweep) + one + " --threads=1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = Tebvs(std::string(kSweep) + two + " --threads=2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = StableRows(one);
  ASSERT_EQ(rows.size(), 16u);  // 4 points x 2 problems x 2 methods
  EXPECT_EQ(StableRows(two), rows);
  EXPECT_EQ(rows[0][3], "teb");
  EXPECT_EQ(rows[1][3], "teb_vs");

  // Interrupted after 5 rows, the 6th half written: resuming runs only the
  // other 11 jobs and leaves the same rows.
  std::string text = Slurp(one);
  size_t cut = 0;
  for (int line = 0; line < 6; ++line) cut = text.find('\n', cut) + 1;
  const std::string partial = ::testing::TempDir() + "/sweep_partial.csv";
  std::ofstream(partial) << text.substr(0, cut) << "5,examples/omni.json|te";
  r = Tebvs(std::string(kSweep) + partial + " --threads=2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("16 jobs in all, 16 in this shard, 5 already in"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(StableRows(partial), rows);

  // Shards of the same sweep hold every job once, with its global index.
  std::set<std::string> jobs;
  for (int i = 0; i < 3; ++i) {
    const std::string part =
        ::testing::TempDir() + "/sweep_shard" + std::to_string(i) + ".jsonl";
    std::remove(part.c_str());
    r = Tebvs(std::string(kSweep) + part + " --shard=" + std::to_string(i) +
              "/3");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    StatusOr<RowTable> t = ReadRows(part);
    ASSERT_TRUE(t.ok());
    for (const auto& row : t->rows) EXPECT_TRUE(jobs.insert(row[0]).second);
  }
  EXPECT_EQ(jobs.size(), 16u);
}

// Registry flags apply to every input under the grid (they were ignored): a
// lower max_vel_x makes straight.json's band last longer, exactly as the same
// value in the grid does. A flag that the grid also sweeps, and --method, are
// refused.
TEST(SweepCommand, RegistryFlagsApplyToEveryInput) {
  const std::string dir = ::testing::TempDir();
  auto duration = [&](const std::string& extra, const std::string& name) {
    const std::string out = dir + "/sweep_flags_" + name + ".csv";
    std::remove(out.c_str());
    const ProgramRun r = Tebvs(
        "sweep examples/straight.json --methods=teb --out " + out + extra);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    StatusOr<RowTable> t = ReadRows(out);
    EXPECT_TRUE(t.ok());
    if (!t.ok() || t->rows.size() != 1u) return -1.0;
    const size_t col =
        std::find(t->columns.begin(), t->columns.end(), "duration_s") -
        t->columns.begin();
    return std::stod(t->rows[0].at(col));
  };
  const double plain = duration("", "plain");
  const double flagged = duration(" --max_vel_x=0.25", "flagged");
  const double gridded = duration(" --grid=max_vel_x=0.25", "gridded");
  EXPECT_GT(flagged, 1.3 * plain);
  EXPECT_EQ(flagged, gridded);
  const std::string out = dir + "/sweep_flags_bad.csv";
  std::remove(out.c_str());
  ProgramRun r = Tebvs(
      "sweep examples/straight.json --grid=max_vel_x=0.3,0.4 "
      "--max_vel_x=0.2 --out " +
      out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "tebvs: --max_vel_x: also swept by --grid; give it in one place\n");
  r = Tebvs("sweep examples/straight.json --method=teb_vs --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "tebvs: --method: tebvs sweep runs the methods of --methods\n");
  r = Tebvs("sweep examples/straight.json --max_vel_x=-1 --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "tebvs: --max_vel_x: must be > 0, got -1\n");
  EXPECT_FALSE(Exists(out));
}

TEST(SweepShards, ScenarioJobsRunEverySeed) {
  const std::vector<SweepJob> jobs = MakeJobs(
      {"a.json", "b.json"}, {"dwa", "teb"}, {{1.0}, {2.0}}, {5, 10}, 3);
  ASSERT_EQ(jobs.size(), 24u);  // 2 points x 2 scenarios x 2 planners x 3
  EXPECT_EQ(jobs[0].seed, 5);
  EXPECT_EQ(jobs[2].seed, 7);
  EXPECT_EQ(jobs[3].method, "teb");
  EXPECT_EQ(jobs[6].problem, "b.json");
  EXPECT_EQ(jobs[6].seed, 10);
  EXPECT_EQ(jobs[12].values, std::vector<double>{2.0});
  std::vector<SweepAxis> axes(1);
  axes[0].param = FindParameter("v_std");
  EXPECT_EQ(jobs[7].Key(axes), "b.json|dwa|seed=11|v_std=1");
  // Problems keep the key they always had (resume of old files).
  EXPECT_EQ(MakeJobs({"a.json"}, {"teb"}, {{1.0}})[0].Key(axes),
            "a.json|teb|v_std=1");
  EXPECT_EQ(MakeJobs({"a.json"}, {"teb"}, {{1.0}})[0].seed, -1);
}

// Closed-loop runs over scenarios: the same rows (but the planning times) on
// one and two threads, a seed column, the outcome as status, the summary.
TEST(SweepCommand, ScenarioSweepsRunTheSimulation) {
  const std::string one = ::testing::TempDir() + "/sweep_sc1.csv";
  const std::string two = ::testing::TempDir() + "/sweep_sc2.csv";
  std::remove(one.c_str());
  std::remove(two.c_str());
  const std::string args =
      "sweep test/data/scenarios/short.json --grid=max_vel_x=0.3,0.5 "
      "--seeds=2 --max_time=20 --out ";
  ProgramRun r = Tebvs(args + one + " --threads=1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = Tebvs(args + two + " --threads=2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  StatusOr<RowTable> a = ReadRows(one), b = ReadRows(two);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->rows.size(), 12u);  // 2 points x 3 planners x 2 seeds
  const auto& cols = a->columns;
  auto col = [&](const std::string& n) {
    return std::find(cols.begin(), cols.end(), n) - cols.begin();
  };
  EXPECT_EQ(cols[4], "seed");
  EXPECT_EQ(cols[5], "max_vel_x");
  EXPECT_EQ(cols[6], "status");
  const auto stable_end = col("plan_ms_mean");
  for (size_t i = 0; i < a->rows.size(); ++i) {
    for (long c = 0; c < stable_end; ++c)
      EXPECT_EQ(a->rows[i][c], b->rows[i][c]) << i << " " << cols[c];
    for (size_t c = col("domega_rotation_mean"); c < cols.size(); ++c)
      EXPECT_EQ(a->rows[i][c], b->rows[i][c]) << i << " " << cols[c];
    EXPECT_EQ(a->rows[i][6], "reached") << i;
  }
  EXPECT_EQ(a->rows[0][3], "dwa");
  EXPECT_EQ(a->rows[0][4], "3");
  EXPECT_EQ(a->rows[1][4], "4");
  EXPECT_EQ(a->rows[2][3], "teb");
  // The same run as tebvs simulate: teb, seed 3, max_vel_x 0.5.
  const std::string d = ::testing::TempDir() + "/sweep_sc_sim";
  r = Tebvs(
      "simulate test/data/scenarios/short.json --planners=teb "
      "--max_vel_x=0.5 --max_time=20 --out_dir " +
      d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string report = Slurp(d + "/report.json");
  const std::string time = a->rows[8][col("time_s")];
  EXPECT_EQ(a->rows[8][3], "teb");
  EXPECT_EQ(a->rows[8][5], "0.5");
  EXPECT_NE(report.find("\"time\": " + time), std::string::npos)
      << time << "\n"
      << report.substr(0, 600);

  r = Tebvs("sweep-summary " + one + " --by=max_vel_x");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(
      r.out.find("| method | max_vel_x | rows | failed | time_s (min) mean "
                 "(sd) | reached mean (sd) |"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("| dwa | 0.3 | 2 |"), std::string::npos) << r.out;
}

// Bad spaces and bad problems fail with exit code 2 before any job runs: no
// output file appears.
TEST(SweepCommand, InvalidSweepsStopBeforeAnyJob) {
  const std::string out = ::testing::TempDir() + "/sweep_bad.csv";
  const std::pair<std::string, std::string> cases[] = {
      {"sweep examples/straight.json --grid=max_vel_x=-1 --out " + out,
       "tebvs: --grid: max_vel_x: must be > 0, got -1\n"},
      {"sweep examples/straight.json --grid=bogus=1 --out " + out,
       "tebvs: --grid: unknown parameter 'bogus' (see tebvs params)\n"},
      {"sweep examples/straight.json --grid=\"dt_ref=0.3,0.1\" --out " + out,
       "tebvs: examples/straight.json: /trajectory/dt_hysteresis: must be < "
       "/trajectory/dt_ref (0.1), got 0.1\n"},
      {"sweep examples/nothing*.json --out " + out,
       "tebvs: examples/nothing*.json: no such file\n"},
      {"sweep examples/straight.json test/data/bad/x_is_a_string.json --out " +
           out,
       ""},
      {"sweep examples/straight.json --methods=dwa --out " + out,
       "tebvs: --methods: dwa runs on scenarios (tebvs simulate files) "
       "only\n"},
      {"sweep examples/straight.json --methods=mpc --out " + out,
       "tebvs: --methods: expected teb and/or teb_vs, got 'mpc'\n"},
      {"sweep examples/straight.json --seeds=2 --out " + out,
       "tebvs: --seeds: problems have no seed (scenarios only)\n"},
      {"sweep test/data/scenarios/short.json examples/straight.json --out " +
           out,
       "tebvs: examples/straight.json: is a problem and "
       "test/data/scenarios/short.json a scenario: sweep one kind at a "
       "time\n"},
      {"sweep test/data/scenarios/short.json --methods=teb,mpc --out " + out,
       "tebvs: --methods: expected dwa, teb and/or teb_vs, got 'mpc'\n"},
      {"sweep test/data/scenarios/short.json --grid=v_std=-1 --out " + out,
       "tebvs: --grid: v_std: must be >= 0 and <= 10, got -1\n"},
      {"sweep test/data/bad_scenarios/negative_noise.json --out " + out,
       "tebvs: test/data/bad_scenarios/negative_noise.json: "
       "/simulation/noise/v_std: must be >= 0 and <= 10, got -0.1\n"},
      {"sweep examples/straight.json",
       "tebvs: sweep needs --out FILE (.csv or .jsonl)\n"},
  };
  for (const auto& [args, message] : cases) {
    std::remove(out.c_str());
    const ProgramRun r = Tebvs(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    if (!message.empty()) {
      EXPECT_EQ(r.err, message) << args;
    }
    EXPECT_FALSE(Exists(out)) << args;
  }
}

}  // namespace
}  // namespace tebvs::app

namespace tebvs::app {
namespace {

// Found by test/fuzz/fuzz_sweep_rows: a JSON Lines row `{}` gave rows without
// columns, which sweep-summary and a resumed sweep indexed (SIGSEGV).
TEST(ParseRows, EveryRowHasOneValuePerColumn) {
  for (const char* text :
       {"{}\n", "{}\n{\"method\":\"teb\",\"dt_ref\":\"0.2\"}\n",
        "{\"method\":\"teb\"}\n{}\n"}) {
    StatusOr<RowTable> t = ParseRows(text, true);
    ASSERT_FALSE(t.ok()) << text;
    EXPECT_NE(t.status().message().find("expected a JSON object of the row's"),
              std::string::npos);
  }
  StatusOr<RowTable> ok = ParseRows(
      "{\"method\":\"teb\",\"k\":\"1\"}\n{\"method\":\"teb_vs\",\"k\":\"2\"}\n",
      true);
  ASSERT_TRUE(ok.ok());
  ASSERT_EQ(ok->rows.size(), 2u);
  for (const auto& row : ok->rows) EXPECT_EQ(row.size(), ok->columns.size());
  StatusOr<RowTable> dup =
      ParseRows("{\"method\":\"teb\",\"method\":\"x\"}\n", true);
  EXPECT_FALSE(dup.ok());
}

}  // namespace
}  // namespace tebvs::app
